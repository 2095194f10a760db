#pragma once
// The scalar lane of the code written once over a lane type (core/features/SymmetricEigen3Lanes.h,
// core/classify/MahalanobisLanes.h): the same operations as the AVX2 lane (Lane4Avx2.h),
// including min/max's operand order (a < b ? a : b), so the two paths agree bit for bit.

#include <cmath>
#include <cstdint>
#include <cstring>

namespace lidarscope::core::lanes {

struct Mask1 {
  bool on;
};
struct Lane1 {
  double v;
  Lane1() : v(0.0) {}
  Lane1(double value) : v(value) {}  // NOLINT: V(double) is part of the lane interface
};
inline Lane1 operator+(Lane1 a, Lane1 b) { return a.v + b.v; }
inline Lane1 operator-(Lane1 a, Lane1 b) { return a.v - b.v; }
inline Lane1 operator*(Lane1 a, Lane1 b) { return a.v * b.v; }
inline Lane1 operator/(Lane1 a, Lane1 b) { return a.v / b.v; }
inline Mask1 operator>(Lane1 a, Lane1 b) { return {a.v > b.v}; }
inline Mask1 operator>=(Lane1 a, Lane1 b) { return {a.v >= b.v}; }
inline Mask1 operator<(Lane1 a, Lane1 b) { return {a.v < b.v}; }
inline Lane1 sqrtOf(Lane1 a) { return std::sqrt(a.v); }
inline Lane1 absOf(Lane1 a) { return std::fabs(a.v); }
inline Lane1 minOf(Lane1 a, Lane1 b) { return a.v < b.v ? a.v : b.v; }
inline Lane1 maxOf(Lane1 a, Lane1 b) { return a.v > b.v ? a.v : b.v; }
inline Lane1 select(Mask1 m, Lane1 a, Lane1 b) { return m.on ? a : b; }
/// Nearest integer, ties to even (the default rounding mode, as _mm256_round_pd is told to).
inline Lane1 roundOf(Lane1 a) { return std::nearbyint(a.v); }
/// 2^n for an integral n in [-1022, 1023], from its bits.
inline Lane1 powerOfTwo(Lane1 n) {
  const auto bits = static_cast<std::uint64_t>(static_cast<std::int64_t>(n.v) + 1023) << 52;
  double value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

}  // namespace lidarscope::core::lanes
