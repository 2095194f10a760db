#pragma once
// Hash-probing reads of cells around a voxel: the access pattern of Lalonde et al.'s methods.

#include <cstdint>

#include "core/grid/FixedMoments.h"
#include "core/grid/VoxelGrid.h"

namespace lidarscope::core::detail {

/// Adds (sign +1) or subtracts (sign -1) the moments of the occupied cells of a box
/// [lo, hi] (inclusive voxel coordinates) to sums; returns the number of cells probed.
inline std::uint64_t accumulateBox(const VoxelGrid& grid, const VoxelKey& lo, const VoxelKey& hi,
                                   bool subtract, FixedMoments& sums) {
  std::uint64_t reads = 0;
  for (std::int32_t k = lo.k; k <= hi.k; ++k) {
    for (std::int32_t j = lo.j; j <= hi.j; ++j) {
      for (std::int32_t i = lo.i; i <= hi.i; ++i) {
        ++reads;
        if (const auto voxel = grid.find({i, j, k})) {
          if (subtract) {
            sums -= grid.fixedMoments(*voxel);
          } else {
            sums += grid.fixedMoments(*voxel);
          }
        }
      }
    }
  }
  return reads;
}

/// The cube of half-width h around key.
inline std::uint64_t accumulateCube(const VoxelGrid& grid, const VoxelKey& key, int h,
                                    FixedMoments& sums) {
  return accumulateBox(grid, {key.i - h, key.j - h, key.k - h}, {key.i + h, key.j + h, key.k + h},
                       false, sums);
}

}  // namespace lidarscope::core::detail
