// The four-lane path of GaussianMixture::componentLogDensities4, built with -mavx2 and no FMA
// (products rounded as in the scalar path, so both give the same bits). Called only when the
// CPU has AVX2.

#include "core/classify/GaussianMixture.h"

#if defined(__x86_64__) && defined(__AVX2__)

#include "core/classify/MahalanobisLanes.h"
#include "core/common/Lane4Avx2.h"

namespace lidarscope::core::detail {

void squaredMahalanobisx4Avx2(const double* x4, const double* packed, std::size_t components, int d,
                              double* squared4) noexcept {
  using lanes::Lane4;
  lanes::withDimension(d, [&](auto dimension) {
    constexpr int D = decltype(dimension)::value;
    Lane4 x[D > 0 ? D : GaussianMixture::kMaxDimension];
    for (int r = 0; r < d; ++r) {
      x[r] = _mm256_loadu_pd(x4 + 4 * r);
    }
    lanes::squaredMahalanobis<D, GaussianMixture::kMaxDimension>(
        x, packed, components, d, [&](std::size_t c, Lane4 squared) { _mm256_storeu_pd(squared4 + 4 * c, squared.v); });
  });
}

}  // namespace lidarscope::core::detail

#else  // no AVX2 build (cpuHasAvx2 is false off x86-64): lane by lane

#include "core/classify/MahalanobisLanes.h"

namespace lidarscope::core::detail {
void squaredMahalanobisx4Avx2(const double* x4, const double* packed, std::size_t components, int d,
                              double* squared4) noexcept {
  for (int lane = 0; lane < 4; ++lane) {
    double x[GaussianMixture::kMaxDimension];
    for (int r = 0; r < d; ++r) x[r] = x4[4 * r + lane];
    lanes::squaredMahalanobis<0, GaussianMixture::kMaxDimension>(
        x, packed, components, d, [&](std::size_t c, double squared) { squared4[4 * c + lane] = squared; });
  }
}
}  // namespace lidarscope::core::detail

#endif
