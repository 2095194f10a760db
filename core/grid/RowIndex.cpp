#include "core/grid/RowIndex.h"

#include <algorithm>

namespace lidarscope::core {

void RowIndex::insert(const VoxelKey& key, std::uint32_t voxel) {
  const std::array<std::int32_t, 3> xyz = {key.i, key.j, key.k};
  for (std::size_t axis = 0; axis < 3; ++axis) {
    Row& row = m_rows[axis][pack(xyz[(axis + 1) % 3], xyz[(axis + 2) % 3])];
    const Entry entry{xyz[axis], voxel};
    row.insert(std::upper_bound(row.begin(), row.end(), entry.at,
                                [](std::int32_t at, const Entry& e) { return at < e.at; }),
               entry);
  }
}

const RowIndex::Row& RowIndex::row(int axis, std::int32_t first, std::int32_t second) const {
  static const Row empty;
  const auto& rows = m_rows[static_cast<std::size_t>(axis)];
  const auto it = rows.find(pack(first, second));
  return it == rows.end() ? empty : it->second;
}

}  // namespace lidarscope::core
