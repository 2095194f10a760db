#pragma once
// Exact voxel moments: integer sums of quantised coordinates, in wrap-around (mod 2^64) arithmetic.

#include <array>
#include <cstdint>

#include "core/grid/Moments.h"

namespace lidarscope::core {

/// Coordinates are quantised to kQuantaPerVoxel steps per voxel edge (0.024 mm for 0.1 m voxels,
/// far below lidar noise) and expressed in one grid-wide frame. Sums are kept modulo 2^64: every
/// operation (add, subtract, change of reference) is a ring operation, so any order of additions
/// and subtractions gives bit-identical results, and once the reference is moved next to the
/// points the true small values come back exactly, even where intermediate grid-frame sums of
/// squares overflowed. This is what makes every support-region method agree exactly with direct
/// summation. Valid while the true sums relative to the final reference fit in int64: supports up
/// to 2^26 points within +-2^7 voxels of their reference.
struct FixedMoments {
  static constexpr int kQuantaBits = 12;
  static constexpr std::int64_t kQuantaPerVoxel = std::int64_t{1} << kQuantaBits;

  std::uint64_t n = 0;
  std::array<std::uint64_t, 3> s1{};
  /// xx, xy, xz, yy, yz, zz
  std::array<std::uint64_t, 6> s2{};

  void add(const std::array<std::int64_t, 3>& q) noexcept {
    const auto x = static_cast<std::uint64_t>(q[0]);
    const auto y = static_cast<std::uint64_t>(q[1]);
    const auto z = static_cast<std::uint64_t>(q[2]);
    n += 1;
    s1[0] += x;
    s1[1] += y;
    s1[2] += z;
    s2[0] += x * x;
    s2[1] += x * y;
    s2[2] += x * z;
    s2[3] += y * y;
    s2[4] += y * z;
    s2[5] += z * z;
  }
  void remove(const std::array<std::int64_t, 3>& q) noexcept {
    FixedMoments single;
    single.add(q);
    *this -= single;
  }
  FixedMoments& operator+=(const FixedMoments& o) noexcept {
    n += o.n;
    for (int a = 0; a < 3; ++a) s1[a] += o.s1[a];
    for (int a = 0; a < 6; ++a) s2[a] += o.s2[a];
    return *this;
  }
  FixedMoments& operator-=(const FixedMoments& o) noexcept {
    n -= o.n;
    for (int a = 0; a < 3; ++a) s1[a] -= o.s1[a];
    for (int a = 0; a < 6; ++a) s2[a] -= o.s2[a];
    return *this;
  }
  bool operator==(const FixedMoments& o) const noexcept {
    return n == o.n && s1 == o.s1 && s2 == o.s2;
  }
  bool operator!=(const FixedMoments& o) const noexcept { return !(*this == o); }

  /// The same sums with every coordinate q replaced by q - reference (exact, mod 2^64).
  FixedMoments relativeTo(const std::array<std::int64_t, 3>& reference) const noexcept;
  /// Exact sums relative to reference, as doubles in metres (quantum = voxel / kQuantaPerVoxel).
  Moments decode(const std::array<std::int64_t, 3>& reference, double quantum) const noexcept;
};

}  // namespace lidarscope::core
