// The four-lane paths of the mixture classifier (GaussianMixture::componentLogDensities4 and
// MixturePosterior's posterior), built with -mavx2 and no FMA (products rounded as in the
// scalar path, so both give the same bits). Called only when the CPU has AVX2.

#include "core/classify/GaussianMixture.h"
#include "core/classify/MixtureClassifier.h"

#if defined(__x86_64__) && defined(__AVX2__)

#include "core/classify/MahalanobisLanes.h"
#include "core/classify/PosteriorLanes.h"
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
        x, packed, components, d,
        [&](std::size_t c, Lane4 squared) { _mm256_storeu_pd(squared4 + 4 * c, squared.v); });
  });
}

void classPosteriorx4Avx2(const double* terms4, const std::size_t* classStart, std::size_t classes,
                          double* best4, double* confidence4) {
  using lanes::Lane4;
  Lane4 best;
  Lane4 confidence;
  lanes::classPosterior([&](std::size_t t) { return Lane4(_mm256_loadu_pd(terms4 + 4 * t)); },
                        classStart, classes, best, confidence);
  _mm256_storeu_pd(best4, best.v);
  _mm256_storeu_pd(confidence4, confidence.v);
}

}  // namespace lidarscope::core::detail

#else  // not built for AVX2: never called (cpuHasAvx2 is then false; the callers go lane by lane)

#include <cstdlib>

namespace lidarscope::core::detail {
void squaredMahalanobisx4Avx2(const double*, const double*, std::size_t, int, double*) noexcept {
  std::abort();
}
void classPosteriorx4Avx2(const double*, const std::size_t*, std::size_t, double*, double*) {
  std::abort();
}
}  // namespace lidarscope::core::detail

#endif
