#include "core/features/SymmetricEigen3.h"

#include <cmath>

#include "core/features/SymmetricEigen3Lanes.h"

namespace lidarscope::core {

namespace {

// The scalar lane: the same operations as the AVX2 intrinsics, including min/max's operand
// order (a < b ? a : b), so the two paths agree bit for bit.
struct Mask1 {
  bool on;
};
struct Lane1 {
  double v;
  Lane1() : v(0.0) {}
  Lane1(double value) : v(value) {}  // NOLINT: V(double) is part of the lane interface
};
Lane1 operator+(Lane1 a, Lane1 b) { return a.v + b.v; }
Lane1 operator-(Lane1 a, Lane1 b) { return a.v - b.v; }
Lane1 operator*(Lane1 a, Lane1 b) { return a.v * b.v; }
Lane1 operator/(Lane1 a, Lane1 b) { return a.v / b.v; }
Mask1 operator>(Lane1 a, Lane1 b) { return {a.v > b.v}; }
Mask1 operator>=(Lane1 a, Lane1 b) { return {a.v >= b.v}; }
Mask1 operator<(Lane1 a, Lane1 b) { return {a.v < b.v}; }
Lane1 sqrtOf(Lane1 a) { return std::sqrt(a.v); }
Lane1 absOf(Lane1 a) { return std::fabs(a.v); }
Lane1 minOf(Lane1 a, Lane1 b) { return a.v < b.v ? a.v : b.v; }
Lane1 maxOf(Lane1 a, Lane1 b) { return a.v > b.v ? a.v : b.v; }
Lane1 select(Mask1 m, Lane1 a, Lane1 b) { return m.on ? a : b; }

}  // namespace

SymmetricEigen3 decomposeSymmetric3(const SymmetricMatrix3& a) noexcept {
  const lanes::Matrix<Lane1> m{a.xx, a.xy, a.xz, a.yy, a.yz, a.zz};
  const lanes::Result<Lane1> r = lanes::decompose(m);
  return {{r.values[0].v, r.values[1].v, r.values[2].v},
          {r.e0.x.v, r.e0.y.v, r.e0.z.v},
          {r.e2.x.v, r.e2.y.v, r.e2.z.v}};
}

double smallestEigenvalueSymmetric3(const SymmetricMatrix3& a) noexcept {
  return lanes::smallestValue(lanes::Matrix<Lane1>{a.xx, a.xy, a.xz, a.yy, a.yz, a.zz}).v;
}

void decomposeSymmetric3(const SymmetricMatrix3* in, SymmetricEigen3* out, std::size_t count) noexcept {
  std::size_t i = 0;
  if (detail::cpuHasAvx2()) {
    for (; i + 4 <= count; i += 4) {
      detail::decomposeSymmetric3x4Avx2(in + i, out + i);
    }
  }
  for (; i < count; ++i) {
    out[i] = decomposeSymmetric3(in[i]);
  }
}

namespace detail {
bool cpuHasAvx2() noexcept {
#if defined(__x86_64__)
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}
}  // namespace detail

}  // namespace lidarscope::core
