#pragma once
// Squared Mahalanobis distances written once over a lane type V: double (one sample) or the
// four-double AVX2 lane (four samples, core/common/Lane4Avx2.h). The same operations in the same
// order, so both paths give the same bits. Included by GaussianMixture.cpp and
// MahalanobisAvx2.cpp only.

#include <cstddef>
#include <type_traits>

namespace lidarscope::core::lanes {

/// store(c, |L_c^-1 (x - mu_c)|^2) for each component c, by forward substitution with the packed
/// lower Cholesky factor (rows one after the other, each diagonal entry stored as its
/// reciprocal) followed by the mean. D > 0 is the dimension known at compile time (loops
/// unrolled, scratch of D lanes), D = 0 reads it from `d` (at most MaxD).
template <int D, int MaxD, typename V, typename Store>
void squaredMahalanobis(const V* x, const double* packed, std::size_t components, int d,
                        Store&& store) {
  const int n = D > 0 ? D : d;
  V z[D > 0 ? D : MaxD];
  for (std::size_t c = 0; c < components; ++c) {
    const double* lower = packed;
    const double* mean = packed + n * (n + 1) / 2;
    V squared = V(0.0);
    for (int r = 0; r < n; ++r) {
      V value = x[r] - V(mean[r]);
      for (int k = 0; k < r; ++k) {
        value = value - V(lower[k]) * z[k];
      }
      z[r] = value * V(lower[r]);  // the reciprocal of the diagonal entry
      squared = squared + z[r] * z[r];
      lower += r + 1;
    }
    store(c, squared);
    packed = mean + n;
  }
}

/// Calls body(std::integral_constant<int, D>) with D = d for the usual model dimensions (2 to 6,
/// loops unrolled), else D = 0.
template <typename Body>
void withDimension(int d, Body&& body) {
  switch (d) {
    case 2:
      body(std::integral_constant<int, 2>{});
      break;
    case 3:
      body(std::integral_constant<int, 3>{});
      break;
    case 4:
      body(std::integral_constant<int, 4>{});
      break;
    case 5:
      body(std::integral_constant<int, 5>{});
      break;
    case 6:
      body(std::integral_constant<int, 6>{});
      break;
    default:
      body(std::integral_constant<int, 0>{});
      break;
  }
}

}  // namespace lidarscope::core::lanes
