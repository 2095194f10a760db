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
  Lane4(double value) : v(_mm256_set1_pd(value)) {}  // NOLINT: V(double) is part of the lane interface
  Lane4(__m256d value) : v(value) {}                 // NOLINT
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

}  // namespace lidarscope::core::lanes
