#pragma once
// Support-region sums: for every occupied voxel, the moments of the k x k x k cube of voxels
// centred on it (k = 2 ceil(r / v) + 1), by any of the four methods. All methods return the same
// FixedMoments bit for bit (integer sums), which the tests check.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/common/TaskContext.h"
#include "core/grid/FixedMoments.h"
#include "core/grid/VoxelGrid.h"
#include "core/support/SupportMethod.h"

namespace lidarscope::core {

struct SupportParameters {
  double radius = 0.4;  ///< metres; the cube's half-width is ceil(radius / voxel) voxels
  SupportMethod method = SupportMethod::Fast;
  ScanAxis scanAxis = ScanAxis::X;  ///< DefaultScan only
  /// Direct only: keep the cells whose centre lies within radius of the voxel's centre (a ball
  /// instead of the cube). The other methods always use the cube.
  bool spherical = false;
  int threads = 0;  ///< 0: all cores; Fast and Direct use them, the scans are sequential
};

/// What the UI plots about a run.
struct SupportStats {
  int k = 0;                 ///< cube edge in voxels
  std::uint64_t voxels = 0;  ///< occupied voxels processed
  /// Cell reads: hash probes (direct, scans); for Fast, each voxel's moments twice (entering and
  /// leaving the sweep's window) plus the non-empty running-sum cells its own sum gathers.
  std::uint64_t reads = 0;
  std::uint64_t reused = 0;  ///< voxels whose sum came from a previous result
  double seconds = 0.0;      ///< wall time of the support sums
  /// Scans: histogram of the gap d (voxels) to the previous result, per axis; index d, the last
  /// bin collects d >= k and "no previous result in the row".
  std::vector<std::uint64_t> gapHistogram[3];
  /// OptimizedScan: how often each axis supplied the reused result.
  std::uint64_t reusedAlong[3] = {0, 0, 0};

  double readsPerVoxel() const { return voxels ? double(reads) / double(voxels) : 0.0; }
  double reuseFraction() const { return voxels ? double(reused) / double(voxels) : 0.0; }
  double secondsPerVoxel() const { return voxels ? seconds / double(voxels) : 0.0; }
};

namespace detail {
struct SupportWorkspace;
}

/// Scratch the methods reuse between runs, so a warm run touches no fresh pages. Opaque here (its
/// types are the methods' own, core/support/detail/SupportWorkspace.h, not installed); a copy
/// starts with empty scratch of its own, since scratch is no part of a result.
class SupportScratch {
 public:
  SupportScratch() noexcept;
  ~SupportScratch();
  SupportScratch(const SupportScratch&) noexcept;
  SupportScratch& operator=(const SupportScratch&) noexcept { return *this; }
  SupportScratch(SupportScratch&&) noexcept;
  SupportScratch& operator=(SupportScratch&&) noexcept;
  /// The scratch, made on first use.
  detail::SupportWorkspace& get();

 private:
  std::unique_ptr<detail::SupportWorkspace> m_workspace;
};

struct SupportResult {
  std::vector<FixedMoments> sums;  ///< index = voxel index of the grid
  SupportStats stats;
  SupportScratch workspace;
};

/// Half-width h = ceil(radius / voxel) in voxels (k = 2h + 1); throws ParameterError for a
/// non-positive radius or h > 127 (the exactness limit of FixedMoments).
int supportHalfWidth(double radius, double voxelSize);

/// Computes the support sums of every voxel. `out` is reused (no allocation when warm).
/// Throws ParameterError for bad parameters, CancelledError when cancelled (out is then
/// unspecified; callers keep their previous result).
void computeSupportSums(const VoxelGrid& grid, const SupportParameters& parameters,
                        SupportResult& out, TaskContext& task = TaskContext::none());

}  // namespace lidarscope::core
