#pragma once
// Support-region sums: for every occupied voxel, the moments of the k x k x k cube of voxels
// centred on it (k = 2 ceil(r / v) + 1), by any of the four methods. All methods return the same
// FixedMoments bit for bit (integer sums), which the tests check.

#include <array>
#include <cstdint>
#include <utility>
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
  int k = 0;                     ///< cube edge in voxels
  std::uint64_t voxels = 0;      ///< occupied voxels processed
  std::uint64_t reads = 0;       ///< cell reads (hash probes, or prefix-sum loads for Fast)
  std::uint64_t reused = 0;      ///< voxels whose sum came from a previous result
  double seconds = 0.0;          ///< wall time of the support sums
  /// Scans: histogram of the gap d (voxels) to the previous result, per axis; index d, the last
  /// bin collects d >= k and "no previous result in the row".
  std::vector<std::uint64_t> gapHistogram[3];
  /// OptimizedScan: how often each axis supplied the reused result.
  std::uint64_t reusedAlong[3] = {0, 0, 0};

  double readsPerVoxel() const { return voxels ? double(reads) / double(voxels) : 0.0; }
  double reuseFraction() const { return voxels ? double(reused) / double(voxels) : 0.0; }
  double secondsPerVoxel() const { return voxels ? seconds / double(voxels) : 0.0; }
};

/// A row of voxels along x for the fast method's sweep: its (k, j) biased by 2^31 so that unsigned
/// comparison orders them, its run [begin, end) in sorted voxel order, and the x of its first and
/// last voxel, so a sweep skips rows out of reach without touching their voxels.
struct SweepRow {
  std::uint32_t k;
  std::uint32_t j;
  std::uint32_t begin;
  std::uint32_t end;
  std::int32_t first;
  std::int32_t last;
};

/// Scratch the methods reuse between runs, so a warm run touches no fresh pages.
struct SupportWorkspace {
  std::vector<std::uint32_t> order;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sortItems;
  std::vector<std::int32_t> xs;
  std::vector<FixedMoments> sortedMoments;
  std::vector<SweepRow> rows;
};

struct SupportResult {
  std::vector<FixedMoments> sums;  ///< index = voxel index of the grid
  SupportStats stats;
  SupportWorkspace workspace;
};

/// Half-width h = ceil(radius / voxel) in voxels (k = 2h + 1); throws ParameterError for a
/// non-positive radius or h > 127 (the exactness limit of FixedMoments).
int supportHalfWidth(double radius, double voxelSize);

/// Computes the support sums of every voxel. `out` is reused (no allocation when warm).
/// Throws ParameterError for bad parameters, CancelledError when cancelled (out is then
/// unspecified; callers keep their previous result).
void computeSupportSums(const VoxelGrid& grid, const SupportParameters& parameters,
                        SupportResult& out, TaskContext& task = TaskContext::none());

namespace detail {
void directSums(const VoxelGrid& grid, int h, bool spherical, int threads, SupportResult& out,
                TaskContext& task);
void defaultScanSums(const VoxelGrid& grid, int h, ScanAxis axis, SupportResult& out,
                     TaskContext& task);
void optimizedScanSums(const VoxelGrid& grid, int h, SupportResult& out, TaskContext& task);
void fastSums(const VoxelGrid& grid, int h, int threads, SupportResult& out, TaskContext& task);
}  // namespace detail

}  // namespace lidarscope::core
