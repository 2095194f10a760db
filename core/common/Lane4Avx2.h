#pragma once
// The four-double AVX2 lane of the code written once over a lane type (see Lane1.h). Include only
// from files built with -mavx2 -mno-fma (core/CMakeLists.txt): without FMA every product is
// rounded as in the scalar lane, so both give the same bits.

#if !defined(__AVX2__)
#error "Lane4Avx2.h needs -mavx2"
#endif

#include <immintrin.h>

namespace lidarscope::core::lanes {

struct Mask4 {
  __m256d m;
};
struct Lane4 {
  __m256d v;
  Lane4() : v(_mm256_setzero_pd()) {}
  Lane4(double value)
      : v(_mm256_set1_pd(value)) {}   // NOLINT: V(double) is part of the lane interface
  Lane4(__m256d value) : v(value) {}  // NOLINT
};
inline Lane4 operator+(Lane4 a, Lane4 b) { return _mm256_add_pd(a.v, b.v); }
inline Lane4 operator-(Lane4 a, Lane4 b) { return _mm256_sub_pd(a.v, b.v); }
inline Lane4 operator*(Lane4 a, Lane4 b) { return _mm256_mul_pd(a.v, b.v); }
inline Lane4 operator/(Lane4 a, Lane4 b) { return _mm256_div_pd(a.v, b.v); }
inline Mask4 operator>(Lane4 a, Lane4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
inline Mask4 operator>=(Lane4 a, Lane4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GE_OQ)}; }
inline Mask4 operator<(Lane4 a, Lane4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
inline Lane4 sqrtOf(Lane4 a) { return _mm256_sqrt_pd(a.v); }
inline Lane4 absOf(Lane4 a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v); }
inline Lane4 minOf(Lane4 a, Lane4 b) { return _mm256_min_pd(a.v, b.v); }  // a < b ? a : b
inline Lane4 maxOf(Lane4 a, Lane4 b) { return _mm256_max_pd(a.v, b.v); }  // a > b ? a : b
inline Lane4 select(Mask4 m, Lane4 a, Lane4 b) { return _mm256_blendv_pd(b.v, a.v, m.m); }
/// Nearest integer, ties to even.
inline Lane4 roundOf(Lane4 a) {
  return _mm256_round_pd(a.v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
}
/// 2^n for an integral n in [-1022, 1023], from its bits.
inline Lane4 powerOfTwo(Lane4 n) {
  const __m256i biased =
      _mm256_add_epi64(_mm256_cvtepi32_epi64(_mm256_cvtpd_epi32(n.v)), _mm256_set1_epi64x(1023));
  return _mm256_castsi256_pd(_mm256_slli_epi64(biased, 52));
}

}  // namespace lidarscope::core::lanes
