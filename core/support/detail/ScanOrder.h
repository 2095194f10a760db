#pragma once
// Voxel visiting orders for the scan methods: rows along one axis, the rows one after another.

#include <cstdint>
#include <utility>
#include <vector>

#include "core/grid/VoxelGrid.h"
#include "core/support/SupportMethod.h"

namespace lidarscope::core::detail {

/// Coordinate of key along axis (0 x, 1 y, 2 z).
inline std::int32_t along(const VoxelKey& key, int axis) {
  return axis == 0 ? key.i : axis == 1 ? key.j : key.k;
}

/// True when a and b lie in the same row along axis (their other two coordinates agree).
inline bool sameRow(const VoxelKey& a, const VoxelKey& b, int axis) {
  return (axis == 0 || a.i == b.i) && (axis == 1 || a.j == b.j) && (axis == 2 || a.k == b.k);
}

/// Voxel indices sorted so that rows along `axis` are contiguous and increasing along it.
/// Axis x gives (k, j, i) order, y gives (k, i, j), z gives (j, i, k).
/// `items` is scratch; returns true when the order is the identity (batch-built grid, axis x).
bool scanOrder(const VoxelGrid& grid, ScanAxis axis, std::vector<std::uint32_t>& order,
               std::vector<std::pair<std::uint64_t, std::uint32_t>>& items);

}  // namespace lidarscope::core::detail
