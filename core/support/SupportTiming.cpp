#include "core/support/SupportTiming.h"

#include <algorithm>

#include "core/common/Error.h"
#include "core/common/Quantiles.h"

namespace lidarscope::core {

void SupportTimingOptions::validate(double voxelSize) const {
  if (radii.empty() || methods.empty()) {
    throw ParameterError("support timing needs at least one radius and one method");
  }
  if (repeat < 1) {
    throw ParameterError("support timing: repeat must be at least 1");
  }
  for (const double radius : radii) {
    supportHalfWidth(radius, voxelSize);
  }
}

std::vector<SupportTiming> timeSupportMethods(const VoxelGrid& grid,
                                              const SupportTimingOptions& options,
                                              TaskContext& task) {
  options.validate(grid.voxelSize());
  grid.find({0, 0, 0});  // the hash index is built outside the timings
  std::vector<SupportTiming> timings;
  SupportResult result;
  const double runs = static_cast<double>(options.radii.size() * options.methods.size());
  task.reportProgress(0.0, "support timing");
  for (const double radius : options.radii) {
    for (const SupportMethod method : options.methods) {
      SupportParameters parameters;
      parameters.radius = radius;
      parameters.method = method;
      parameters.scanAxis = options.scanAxis;
      parameters.threads = options.threads;
      std::vector<double> seconds;
      for (int r = 0; r < options.repeat; ++r) {
        computeSupportSums(grid, parameters, result, task);
        seconds.push_back(result.stats.seconds);
      }
      timings.push_back({method, radius, quantiles(seconds).median, result.stats});
      task.reportProgress(static_cast<double>(timings.size()) / runs, "support timing");
    }
  }
  return timings;
}

}  // namespace lidarscope::core
