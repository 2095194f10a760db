#pragma once
// The support methods' own types: the fast sweep's scratch (see FastSupport.cpp), the order the
// scans visit voxels in, and the entry points computeSupportSums dispatches to. Not installed:
// no public header includes this one.

#include <cstdint>
#include <utility>
#include <vector>

#include "core/support/SupportSums.h"

namespace lidarscope::core::detail {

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

/// What SupportScratch holds.
struct SupportWorkspace {
  std::vector<std::uint32_t> order;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sortItems;
  std::vector<SweepRow> rows;
  std::vector<SweepBand> bands;
};

void directSums(const VoxelGrid& grid, int h, bool spherical, int threads, SupportResult& out,
                TaskContext& task);
void defaultScanSums(const VoxelGrid& grid, int h, ScanAxis axis, SupportResult& out,
                     TaskContext& task);
void optimizedScanSums(const VoxelGrid& grid, int h, SupportResult& out, TaskContext& task);
void fastSums(const VoxelGrid& grid, int h, int threads, SupportResult& out, TaskContext& task);

}  // namespace lidarscope::core::detail
