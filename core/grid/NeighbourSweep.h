#pragma once
// The occupied voxels at fixed offsets from each voxel of a grid numbered in (k, j, i) order,
// visited in increasing voxel order. key + offset keeps the grid's order, so one cursor per
// offset only moves forward through the keys: lookups read the keys in sequence and need no hash
// index (16 to 23 bytes a voxel on a 20M- to 100M-point cloud, and the time to build it).

#include <cstdint>
#include <optional>
#include <vector>

#include "core/grid/VoxelGrid.h"

namespace lidarscope::core {

class NeighbourSweep {
 public:
  /// Throws std::logic_error unless grid.keysSorted(). The grid must outlive the sweep.
  NeighbourSweep(const VoxelGrid& grid, std::vector<VoxelKey> offsets);

  std::size_t offsetCount() const noexcept { return m_offsets.size(); }
  const VoxelKey& offset(std::size_t o) const noexcept { return m_offsets[o]; }

  /// The voxel at key(voxel) + offset(o), if occupied. For each o, `voxel` must not decrease
  /// from one call to the next.
  std::optional<std::uint32_t> find(std::size_t voxel, std::size_t o) {
    const VoxelKey& from = m_keys[voxel];
    const VoxelKey& d = m_offsets[o];
    const VoxelKey target{from.i + d.i, from.j + d.j, from.k + d.k};
    std::size_t& cursor = m_cursors[o];
    while (cursor < m_keys.size() && inGridOrder(m_keys[cursor], target)) {
      ++cursor;
    }
    if (cursor < m_keys.size() && m_keys[cursor] == target) {
      return static_cast<std::uint32_t>(cursor);
    }
    return std::nullopt;
  }

  /// The offsets after (0, 0, 0) in grid order within `reach` voxels on each axis: each pair of
  /// voxels at most `reach` apart is met once, from the earlier of the two.
  static std::vector<VoxelKey> forwardHalf(int reach);

 private:
  const std::vector<VoxelKey>& m_keys;
  std::vector<VoxelKey> m_offsets;
  std::vector<std::size_t> m_cursors;
};

}  // namespace lidarscope::core
