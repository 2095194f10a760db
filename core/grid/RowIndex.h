#pragma once
// The occupied voxels of every row along each axis, sorted along it. A sweep over a support cube
// looks up its (2h+1)^2 rows and visits only the occupied cells in each, where probing every cell
// of the k^3 cube costs a hash probe each (most of them empty on a sparse lidar grid). The
// streaming engine keeps one beside its grid.

#include <absl/container/flat_hash_map.h>
#include <absl/container/inlined_vector.h>

#include <array>
#include <cstdint>
#include <functional>
#include <utility>

#include "core/common/HugePages.h"
#include "core/grid/VoxelKey.h"

namespace lidarscope::core {

class RowIndex {
 public:
  struct Entry {
    std::int32_t at;  ///< the coordinate along the row's axis
    std::uint32_t voxel;
  };
  using Row = absl::InlinedVector<Entry, 3>;  // most rows of a lidar grid hold one to three voxels

  /// Adds `voxel` at `key` to its row along each axis (a key must be inserted once).
  void insert(const VoxelKey& key, std::uint32_t voxel);
  /// The row along `axis` (0 x, 1 y, 2 z) whose other coordinates are `first` (axis + 1) and
  /// `second` (axis + 2), sorted by `at`; empty when no voxel lies on it.
  const Row& row(int axis, std::int32_t first, std::int32_t second) const;
  std::size_t rowCount(int axis) const { return m_rows[static_cast<std::size_t>(axis)].size(); }

 private:
  static std::uint64_t pack(std::int32_t first, std::int32_t second) noexcept {
    return (static_cast<std::uint64_t>(first + VoxelKey::kRange) << 21) |
           static_cast<std::uint64_t>(second + VoxelKey::kRange);
  }
  using Rows = absl::flat_hash_map<std::uint64_t, Row, absl::Hash<std::uint64_t>, std::equal_to<std::uint64_t>,
                                   HugePageAllocator<std::pair<const std::uint64_t, Row>>>;
  std::array<Rows, 3> m_rows;
};

}  // namespace lidarscope::core
