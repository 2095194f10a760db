#include "core/grid/RowIndex.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lidarscope::core {

void RowIndex::insert(const VoxelKey& key, std::uint32_t voxel) {
  const std::array<std::int32_t, 3> xyz = {key.i, key.j, key.k};
  for (std::size_t a = 0; a < 3; ++a) {
    if (!m_kept[a]) {
      continue;
    }
    Axis& axis = m_axes[a];
    const std::int32_t first = xyz[(a + 1) % 3];
    const std::int32_t second = xyz[(a + 2) % 3];
    // Voxels created one after the other mostly share a tile: the last one spares the hash.
    const std::uint64_t tileId = tileKey(first, second);
    if (axis.lastTile == kNoTile || tileId != axis.lastTileKey) {
      const auto [tile, newTile] =
          axis.tileOf.try_emplace(tileId, static_cast<std::uint32_t>(axis.tiles.size()));
      if (newTile) {
        axis.tiles.emplace_back();
        axis.tiles.back().fill(0);
      }
      axis.lastTileKey = tileId;
      axis.lastTile = tile->second;
    }
    std::uint32_t& number = axis.tiles[axis.lastTile][slot(first, second)];
    if (number == 0) {
      axis.rows.emplace_back();
      number = static_cast<std::uint32_t>(axis.rows.size());
    }
    Row& row = axis.rows[number - 1];
    const Entry entry{xyz[a], voxel};
    row.insert(std::upper_bound(row.begin(), row.end(), entry.at,
                                [](std::int32_t at, const Entry& e) { return at < e.at; }),
               entry);
  }
}

void RowIndex::reset() {
  for (Axis& axis : m_axes) {
    axis.tileOf.erase(axis.tileOf.begin(), axis.tileOf.end());  // clear() would free the table
    axis.tiles.clear();
    axis.rows.clear();
    axis.lastTile = kNoTile;
  }
}

void RowIndex::reserve(std::size_t rows) {
  for (std::size_t a = 0; a < 3; ++a) {
    if (m_kept[a]) {
      reserveHuge(m_axes[a].rows, rows);
    }
  }
}

const RowIndex::Axis& RowIndex::kept(int axis) const {
  if (axis < 0 || axis > 2 || !m_kept[static_cast<std::size_t>(axis)]) {
    throw std::logic_error("RowIndex: rows along axis " + std::to_string(axis) + " are not kept");
  }
  return m_axes[static_cast<std::size_t>(axis)];
}

const RowIndex::Tile* RowIndex::findTile(const Axis& axis, std::int32_t first,
                                         std::int32_t second) const {
  const auto it = axis.tileOf.find(tileKey(first, second));
  return it == axis.tileOf.end() ? nullptr : &axis.tiles[it->second];
}

const RowIndex::Row& RowIndex::row(int a, std::int32_t first, std::int32_t second) const {
  static const Row empty;
  const Axis& axis = kept(a);
  const Tile* tile = findTile(axis, first, second);
  const std::uint32_t number = tile == nullptr ? 0 : (*tile)[slot(first, second)];
  return number == 0 ? empty : axis.rows[number - 1];
}

void RowIndex::window(int a, std::int32_t first, std::int32_t second, int h,
                      std::vector<const Row*>& out) const {
  rectangle(a, first - h, first + h, second - h, second + h, out);
}

void RowIndex::rectangle(int a, std::int32_t first0, std::int32_t first1, std::int32_t second0,
                         std::int32_t second1, std::vector<const Row*>& out) const {
  const Axis& axis = kept(a);
  const std::size_t width =
      static_cast<std::size_t>(static_cast<std::int64_t>(first1) - first0 + 1);
  const std::size_t height =
      static_cast<std::size_t>(static_cast<std::int64_t>(second1) - second0 + 1);
  out.assign(width * height, nullptr);
  // Tile by tile over the rectangle: each tile's hash lookup serves all its rows inside.
  for (std::int64_t s0 = second0; s0 <= second1; s0 = ((s0 >> kTileBits) + 1) * kTileEdge) {
    const auto s1 = std::min<std::int64_t>(second1, s0 | kTileMask);
    for (std::int64_t f0 = first0; f0 <= first1; f0 = ((f0 >> kTileBits) + 1) * kTileEdge) {
      const auto f1 = std::min<std::int64_t>(first1, f0 | kTileMask);
      const Tile* tile =
          findTile(axis, static_cast<std::int32_t>(f0), static_cast<std::int32_t>(s0));
      if (tile == nullptr) {
        continue;
      }
      for (auto s = s0; s <= s1; ++s) {
        for (auto f = f0; f <= f1; ++f) {
          const auto fi = static_cast<std::int32_t>(f);
          const auto si = static_cast<std::int32_t>(s);
          if (const std::uint32_t number = (*tile)[slot(fi, si)]; number != 0) {
            out[static_cast<std::size_t>(s - second0) * width +
                static_cast<std::size_t>(f - first0)] = &axis.rows[number - 1];
          }
        }
      }
    }
  }
}

}  // namespace lidarscope::core
