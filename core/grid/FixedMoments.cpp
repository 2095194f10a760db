#include "core/grid/FixedMoments.h"

namespace lidarscope::core {

FixedMoments FixedMoments::relativeTo(const std::array<std::int64_t, 3>& reference) const noexcept {
  // sum (q - r)(q - r)^T = S2 - S1 r^T - r S1^T + n r r^T, all mod 2^64.
  const std::uint64_t r[3] = {static_cast<std::uint64_t>(reference[0]),
                              static_cast<std::uint64_t>(reference[1]),
                              static_cast<std::uint64_t>(reference[2])};
  FixedMoments out;
  out.n = n;
  for (int a = 0; a < 3; ++a) {
    out.s1[a] = s1[a] - n * r[a];
  }
  constexpr int kRow[6] = {0, 0, 0, 1, 1, 2};
  constexpr int kCol[6] = {0, 1, 2, 1, 2, 2};
  for (int e = 0; e < 6; ++e) {
    const int a = kRow[e];
    const int b = kCol[e];
    out.s2[e] = s2[e] - s1[a] * r[b] - r[a] * s1[b] + n * r[a] * r[b];
  }
  return out;
}

Moments FixedMoments::decode(const std::array<std::int64_t, 3>& reference,
                             double quantum) const noexcept {
  const FixedMoments local = relativeTo(reference);
  Moments m;
  m.n = static_cast<double>(local.n);
  for (int a = 0; a < 3; ++a) {
    m.s1[a] = static_cast<double>(static_cast<std::int64_t>(local.s1[a])) * quantum;
  }
  const double quantum2 = quantum * quantum;
  for (int e = 0; e < 6; ++e) {
    m.s2[e] = static_cast<double>(static_cast<std::int64_t>(local.s2[e])) * quantum2;
  }
  return m;
}

}  // namespace lidarscope::core
