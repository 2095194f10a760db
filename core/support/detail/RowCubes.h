#pragma once
// Reading support cubes through a RowIndex: the (2h+1)^2 rows along x around a voxel, and only
// their occupied cells. The streaming methods read cubes this way (a growing grid keeps a row
// index; probing every cell of the cube through the hash would mostly find empty cells).

#include <algorithm>
#include <cstdint>
#include <tuple>
#include <vector>

#include "core/grid/FixedMoments.h"
#include "core/grid/RowIndex.h"
#include "core/grid/VoxelGrid.h"

namespace lidarscope::core::detail {

/// A worker's scratch for cube reads, and the reads it counted (row lookups plus cells visited).
struct RowScratch {
  std::vector<const RowIndex::Row*> window;
  std::vector<FixedMoments> cellPrefix;
  std::vector<FixedMoments> own;
  std::uint64_t reads = 0;
};

/// onCells(cells, n) for the occupied cells with x in [lo, hi] of each of the (2h+1)^2 rows along
/// x around `centre` that holds any.
template <typename OnCells>
void forCellsInReach(const RowIndex& rows, const VoxelKey& centre, int h, std::int32_t lo,
                     std::int32_t hi, RowScratch& scratch, OnCells&& onCells) {
  rows.window(0, centre.j, centre.k, h, scratch.window);
  for (const RowIndex::Row* row : scratch.window) {
    ++scratch.reads;
    if (row == nullptr) {
      continue;
    }
    const auto begin = RowIndex::lowerBound(*row, lo);
    auto end = begin;
    while (end != row->end() && end->at <= hi) {
      ++end;
    }
    if (end != begin) {
      const auto n = static_cast<std::size_t>(end - begin);
      scratch.reads += n;
      onCells(&*begin, n);
    }
  }
}

/// The moments of the cube of half-width h around `centre`.
inline FixedMoments cubeSumThroughRows(const VoxelGrid& grid, const RowIndex& rows,
                                       const VoxelKey& centre, int h, RowScratch& scratch) {
  FixedMoments sums;
  forCellsInReach(rows, centre, h, centre.i - h, centre.i + h, scratch,
                  [&](const RowIndex::Entry* cells, std::size_t n) {
                    for (std::size_t q = 0; q < n; ++q) {
                      sums += grid.fixedMoments(cells[q].voxel);
                    }
                  });
  return sums;
}

/// `voxels` in (k, j, i) order, into `order`: runs along x rows.
inline void sortRowMajor(const VoxelGrid& grid, const std::vector<std::uint32_t>& voxels,
                         std::vector<std::uint32_t>& order) {
  order = voxels;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const VoxelKey& p = grid.key(a);
    const VoxelKey& q = grid.key(b);
    return std::tie(p.k, p.j, p.i) < std::tie(q.k, q.j, q.i);
  });
}

/// One past the run that starts at order[r0] (sorted row-major): one x row, with gaps small
/// enough (at most 2h + 1) that the cubes' reaches touch, so the run reads each neighbouring row
/// once.
inline std::size_t runEnd(const VoxelGrid& grid, const std::vector<std::uint32_t>& order,
                          std::size_t r0, int h) {
  const VoxelKey& first = grid.key(order[r0]);
  std::size_t r1 = r0 + 1;
  while (r1 < order.size()) {
    const VoxelKey& key = grid.key(order[r1]);
    if (key.k != first.k || key.j != first.j || key.i - grid.key(order[r1 - 1]).i > 2 * h + 1) {
      break;
    }
    ++r1;
  }
  return r1;
}

}  // namespace lidarscope::core::detail
