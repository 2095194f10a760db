#include "core/support/SupportSums.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/common/Error.h"
#include "core/common/HugePages.h"
#include "core/support/detail/SupportWorkspace.h"

namespace lidarscope::core {

SupportScratch::SupportScratch() noexcept = default;
SupportScratch::~SupportScratch() = default;
SupportScratch::SupportScratch(const SupportScratch&) noexcept {}
SupportScratch::SupportScratch(SupportScratch&&) noexcept = default;
SupportScratch& SupportScratch::operator=(SupportScratch&&) noexcept = default;

detail::SupportWorkspace& SupportScratch::get() {
  if (!m_workspace) {
    m_workspace = std::make_unique<detail::SupportWorkspace>();
  }
  return *m_workspace;
}

int supportHalfWidth(double radius, double voxelSize) {
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw ParameterError("support radius must be a positive number of metres (got " +
                         std::to_string(radius) + ")");
  }
  // A tiny tolerance so 0.4 / 0.1 = 4.000000000000001 counts as 4, not 5. The range is checked
  // on the double, before any conversion (3e9 voxels would wrap an int into a tiny support).
  const double ratio = radius / voxelSize;
  const double voxels = std::ceil(ratio - 1e-9);
  char text[96];
  if (!(voxels <= 127.0)) {
    std::snprintf(text, sizeof(text), "support radius %g m is %.4g voxels of %g m", radius, voxels,
                  voxelSize);
    throw ParameterError(std::string(text) +
                         ": at most 127 voxels are supported; use a larger voxel size");
  }
  if (ratio < 0.5) {
    std::snprintf(text, sizeof(text), "support radius %g m is under half a voxel of %g m", radius,
                  voxelSize);
    throw ParameterError(
        std::string(text) +
        ": the support cannot be smaller than one voxel; use a smaller voxel size");
  }
  return std::max(static_cast<int>(voxels), 1);
}

void computeSupportSums(const VoxelGrid& grid, const SupportParameters& parameters,
                        SupportResult& out, TaskContext& task) {
  const int h = supportHalfWidth(parameters.radius, grid.voxelSize());
  if (parameters.method == SupportMethod::Incremental) {
    throw ParameterError("support method 'incremental' updates a stream's sums: playback only (" +
                         supportMethodNames(false) + " compute a whole grid)");
  }
  if (parameters.spherical && parameters.method != SupportMethod::Direct) {
    throw ParameterError("a spherical support is available with the direct method only");
  }
  out.stats = SupportStats{};
  out.stats.k = 2 * h + 1;
  out.stats.voxels = grid.voxelCount();
  resizeHuge(out.sums, grid.voxelCount());
  task.reportProgress(0.0, "support");
  const auto start = std::chrono::steady_clock::now();
  switch (parameters.method) {
    case SupportMethod::Direct:
      detail::directSums(grid, h, parameters.spherical, parameters.threads, out, task);
      break;
    case SupportMethod::DefaultScan:
      detail::defaultScanSums(grid, h, parameters.scanAxis, out, task);
      break;
    case SupportMethod::OptimizedScan:
      detail::optimizedScanSums(grid, h, out, task);
      break;
    case SupportMethod::Fast:
      detail::fastSums(grid, h, parameters.threads, out, task);
      break;
    case SupportMethod::Incremental:
      break;  // refused above
  }
  out.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  task.reportProgress(1.0, "support");
}

}  // namespace lidarscope::core
