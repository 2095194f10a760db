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

/// A voxel of the fast method's sweep, in x order: its x, the first of its 2h + 1 running-sum
/// cells, the row of read cells its own sum gathers (kNotTarget for halo voxels of a band), and
/// its grid index.
struct SweepEvent {
  std::int32_t x;
  std::uint32_t cell;
  std::uint32_t readRow;
  std::uint32_t voxel;
};

/// The occupied j-intervals of one z layer after dilation by h, and their first running-sum cell.
struct CellInterval {
  std::uint32_t k;
  std::uint32_t jFirst;
  std::uint32_t jLast;
  std::uint32_t base;
};

/// The entries [first, last) of a column's cells: what a target row's sum gathers.
struct ReadWindow {
  std::uint32_t first;
  std::uint32_t last;
};

/// Scratch of one layer band of the fast method (see FastSupport.cpp).
struct SweepBand {
  std::vector<CellInterval> intervals;  ///< of the band's source rows, in (k, j) order
  std::vector<std::uint32_t> cellBase;  ///< per source row: running-sum cell of (j - h, k)
  /// The running-sum cells column by column (j), each column in layer (k) order, with their
  /// layers; a target row reads the window of its column with layers k - h..k + h.
  std::vector<std::uint32_t> columnCells;
  std::vector<std::uint32_t> columnLayer;
  std::vector<std::uint32_t> columnStart;  ///< per column (j - lowest j), its first entry
  std::vector<std::uint32_t> columnLow;    ///< per column, cursors over its entries
  std::vector<std::uint32_t> columnHigh;
  std::vector<ReadWindow> readWindows;   ///< per target row, [first, last) in columnCells
  std::vector<SweepEvent> events;        ///< the band's voxels sorted by x
  std::vector<std::uint32_t> histogram;  ///< counting sort by x
  /// Running sums; all zero between runs (every voxel added is subtracted again), so a warm run
  /// clears nothing, unless a cancelled run left them dirty.
  std::vector<FixedMoments> running;
  bool runningClean = true;
};

/// A row of voxels along x (its biased (k, j) and first voxel in sorted order).
struct SweepRow {
  std::uint32_t k;
  std::uint32_t j;
  std::uint32_t begin;
};

/// Scratch the methods reuse between runs, so a warm run touches no fresh pages.
struct SupportWorkspace {
  std::vector<std::uint32_t> order;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sortItems;
  std::vector<SweepRow> rows;
  std::vector<SweepBand> bands;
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
