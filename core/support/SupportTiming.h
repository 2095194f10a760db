#pragma once
// Times the support-region methods over a list of radii on one grid: Lalonde et al.'s figure of
// time per voxel against the radius, with reads, reuse and the gap histograms. Shared by
// `lidarscope-cli bench-support` and the window's timing plots, so both show the same numbers.

#include <vector>

#include "core/grid/VoxelGrid.h"
#include "core/support/SupportSums.h"

namespace lidarscope::core {

struct SupportTiming {
  SupportMethod method = SupportMethod::Fast;
  double radius = 0.0;
  double seconds = 0.0;  ///< median over the repeats
  SupportStats stats;    ///< of the last repeat (reads, reuse and gaps do not vary)
};

struct SupportTimingOptions {
  std::vector<double> radii = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  std::vector<SupportMethod> methods = {SupportMethod::Direct, SupportMethod::DefaultScan,
                                        SupportMethod::OptimizedScan, SupportMethod::Fast};
  ScanAxis scanAxis = ScanAxis::X;
  int repeat = 1;
  int threads = 0;
  /// Throws ParameterError for an empty list, a repeat below 1 or a radius the grid cannot take.
  void validate(double voxelSize) const;
};

/// Every method at every radius (radius-major order). Progress "support timing"; cancellable.
std::vector<SupportTiming> timeSupportMethods(const VoxelGrid& grid,
                                              const SupportTimingOptions& options,
                                              TaskContext& task = TaskContext::none());

}  // namespace lidarscope::core
