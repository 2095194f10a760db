#pragma once
// Integer voxel coordinates and their packing into one 64-bit hash key.

#include <cstdint>

namespace lidarscope::core {

/// Index of a voxel along x, y, z: voxel (i, j, k) covers [i v, (i + 1) v) x ... in the grid frame.
struct VoxelKey {
  std::int32_t i = 0;
  std::int32_t j = 0;
  std::int32_t k = 0;

  /// Coordinates must lie in [-kRange, kRange): 21 bits each.
  static constexpr std::int32_t kRange = 1 << 20;

  std::uint64_t packed() const noexcept {
    return (static_cast<std::uint64_t>(i + kRange) << 42) |
           (static_cast<std::uint64_t>(j + kRange) << 21) | static_cast<std::uint64_t>(k + kRange);
  }
  static VoxelKey unpack(std::uint64_t packed) noexcept {
    constexpr std::uint64_t mask = (1ULL << 21) - 1;
    return {static_cast<std::int32_t>((packed >> 42) & mask) - kRange,
            static_cast<std::int32_t>((packed >> 21) & mask) - kRange,
            static_cast<std::int32_t>(packed & mask) - kRange};
  }
  bool operator==(const VoxelKey& o) const noexcept { return i == o.i && j == o.j && k == o.k; }
  bool operator!=(const VoxelKey& o) const noexcept { return !(*this == o); }
};

/// The order build() numbers voxels in: by k, then j, then i (x fastest). Adding one offset to two
/// keys keeps their order, which is what lets NeighbourSweep's cursors only move forward.
inline bool inGridOrder(const VoxelKey& a, const VoxelKey& b) noexcept {
  if (a.k != b.k) {
    return a.k < b.k;
  }
  if (a.j != b.j) {
    return a.j < b.j;
  }
  return a.i < b.i;
}

}  // namespace lidarscope::core
