#pragma once
// The occupied voxels of every row along each axis, sorted along it. A sweep over a support cube
// reads its (2h+1)^2 rows and visits only the occupied cells in each, where probing every cell
// of the k^3 cube costs a hash probe each (most of them empty on a sparse lidar grid). The
// streaming support (core/support/StreamingSupport) keeps one beside its grid.
//
// Rows are grouped into tiles of 16 x 16 neighbouring rows, found by one hash lookup each: the
// (2h+1)^2 rows of a cube (81 at h = 4) come from two to four tile lookups instead of 81 row
// lookups, which were a fifth of a playback's time.

#include <absl/container/flat_hash_map.h>
#include <absl/container/inlined_vector.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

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

  /// Keeps rows along the axes marked (each costs an insert per voxel and its memory).
  explicit RowIndex(std::array<bool, 3> axes = {true, true, true}) : m_kept(axes) {}

  /// Adds `voxel` at `key` to its row along each kept axis (a key must be inserted once).
  /// Invalidates the rows handed out before.
  void insert(const VoxelKey& key, std::uint32_t voxel);
  /// Removes every voxel, keeping the memory of the rows, tiles and tile table (a replay touches
  /// no fresh pages for them).
  void reset();
  /// Address space for `rows` rows per axis, so that inserting does not move the rows (a stream
  /// reserves ahead; pages are touched only as rows are added).
  void reserve(std::size_t rows);
  /// The first cell of `row` at or after `at` along it (rows are sorted).
  static Row::const_iterator lowerBound(const Row& row, std::int32_t at) {
    return std::lower_bound(row.begin(), row.end(), at,
                            [](const Entry& e, std::int32_t value) { return e.at < value; });
  }
  /// The row along `axis` (0 x, 1 y, 2 z; a kept one, else std::logic_error) whose other
  /// coordinates are `first` (axis + 1) and `second` (axis + 2), sorted by `at`; empty when no
  /// voxel lies on it.
  const Row& row(int axis, std::int32_t first, std::int32_t second) const;
  /// The rows (first + d1, second + d2) along `axis` for d1, d2 in [-h, h], into
  /// out[(d2 + h) (2h + 1) + d1 + h]; nullptr where no voxel lies.
  void window(int axis, std::int32_t first, std::int32_t second, int h,
              std::vector<const Row*>& out) const;
  /// The rows (f, s) along `axis` for f in [first0, first1] and s in [second0, second1] (a
  /// non-empty rectangle), into out[(s - second0) (first1 - first0 + 1) + f - first0]; nullptr
  /// where no voxel lies. Each 16 x 16 tile it overlaps costs one hash lookup.
  void rectangle(int axis, std::int32_t first0, std::int32_t first1, std::int32_t second0,
                 std::int32_t second1, std::vector<const Row*>& out) const;
  std::size_t rowCount(int axis) const {
    return m_axes[static_cast<std::size_t>(axis)].rows.size();
  }

 private:
  static constexpr int kTileBits = 4;
  static constexpr std::int32_t kTileEdge = 1 << kTileBits;
  static constexpr std::int32_t kTileMask = kTileEdge - 1;
  /// Row number + 1 of each of the tile's rows (0: none), second coordinate major.
  using Tile = std::array<std::uint32_t, kTileEdge * kTileEdge>;
  static constexpr std::uint32_t kNoTile = UINT32_MAX;
  struct Axis {
    absl::flat_hash_map<std::uint64_t, std::uint32_t, absl::Hash<std::uint64_t>,
                        std::equal_to<std::uint64_t>,
                        HugePageAllocator<std::pair<const std::uint64_t, std::uint32_t>>>
        tileOf;
    std::vector<Tile> tiles;
    std::vector<Row> rows;
    std::uint64_t lastTileKey = 0;  ///< the tile of the last insert, and its number
    std::uint32_t lastTile = kNoTile;
  };
  static std::uint64_t tileKey(std::int32_t first, std::int32_t second) noexcept {
    // Arithmetic shifts: floor division, so negative coordinates tile the same way.
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(first >> kTileBits)) << 32) |
           static_cast<std::uint32_t>(second >> kTileBits);
  }
  static std::size_t slot(std::int32_t first, std::int32_t second) noexcept {
    return static_cast<std::size_t>((second & kTileMask) * kTileEdge + (first & kTileMask));
  }
  const Tile* findTile(const Axis& axis, std::int32_t first, std::int32_t second) const;
  const Axis& kept(int axis) const;

  std::array<bool, 3> m_kept;
  std::array<Axis, 3> m_axes;
};

}  // namespace lidarscope::core
