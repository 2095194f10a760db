#include "core/support/MomentKernels.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "core/common/Cpu.h"

namespace lidarscope::core::detail {

#if defined(__x86_64__)

namespace {

static_assert(sizeof(FixedMoments) == 80, "FixedMoments is 2 x 32 + 16 bytes");

// A record as two 256-bit lanes and one 128-bit lane.
struct Wide {
  __m256i a, b;
  __m128i c;
};

__attribute__((target("avx2"))) Wide loadWide(const FixedMoments& m) {
  const auto* p = reinterpret_cast<const char*>(&m);
  return {_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)),
          _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 32)),
          _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 64))};
}

__attribute__((target("avx2"))) void storeWide(FixedMoments& m, const Wide& w) {
  auto* p = reinterpret_cast<char*>(&m);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), w.a);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(p + 32), w.b);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(p + 64), w.c);
}

template <bool kAdd>
__attribute__((target("avx2"))) void updateAvx2(FixedMoments* cells, std::size_t count,
                                                const FixedMoments& m) {
  const Wide d = loadWide(m);
  for (std::size_t i = 0; i < count; ++i) {
    const Wide v = loadWide(cells[i]);
    storeWide(cells[i], kAdd ? Wide{_mm256_add_epi64(v.a, d.a), _mm256_add_epi64(v.b, d.b),
                                    _mm_add_epi64(v.c, d.c)}
                             : Wide{_mm256_sub_epi64(v.a, d.a), _mm256_sub_epi64(v.b, d.b),
                                    _mm_sub_epi64(v.c, d.c)});
  }
}

__attribute__((target("avx2"))) void sumAtAvx2(const FixedMoments* cells,
                                               const std::uint32_t* indices, std::size_t count,
                                               FixedMoments& out) {
  Wide s{_mm256_setzero_si256(), _mm256_setzero_si256(), _mm_setzero_si128()};
  for (std::size_t i = 0; i < count; ++i) {
    const Wide v = loadWide(cells[indices[i]]);
    s = {_mm256_add_epi64(s.a, v.a), _mm256_add_epi64(s.b, v.b), _mm_add_epi64(s.c, v.c)};
  }
  storeWide(out, s);
}

// SSE2 (every x86-64): five 128-bit lanes.
template <bool kAdd>
void updateSse2(FixedMoments* cells, std::size_t count, const FixedMoments& m) {
  const auto* q = reinterpret_cast<const __m128i*>(&m);
  __m128i d[5];
  for (int l = 0; l < 5; ++l) d[l] = _mm_loadu_si128(q + l);
  for (std::size_t i = 0; i < count; ++i) {
    auto* p = reinterpret_cast<__m128i*>(cells + i);
    for (int l = 0; l < 5; ++l) {
      const __m128i v = _mm_loadu_si128(p + l);
      _mm_storeu_si128(p + l, kAdd ? _mm_add_epi64(v, d[l]) : _mm_sub_epi64(v, d[l]));
    }
  }
}

void sumAtSse2(const FixedMoments* cells, const std::uint32_t* indices, std::size_t count,
               FixedMoments& out) {
  __m128i s[5];
  for (auto& lane : s) lane = _mm_setzero_si128();
  for (std::size_t i = 0; i < count; ++i) {
    const auto* p = reinterpret_cast<const __m128i*>(cells + indices[i]);
    for (int l = 0; l < 5; ++l) s[l] = _mm_add_epi64(s[l], _mm_loadu_si128(p + l));
  }
  auto* q = reinterpret_cast<__m128i*>(&out);
  for (int l = 0; l < 5; ++l) _mm_storeu_si128(q + l, s[l]);
}

const bool kHasAvx2 = cpuHasAvx2();  // once, at load: these kernels run per row

}  // namespace

namespace sse2 {
void addToEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept {
  updateSse2<true>(cells, count, m);
}
void subtractFromEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept {
  updateSse2<false>(cells, count, m);
}
void sumAt(const FixedMoments* cells, const std::uint32_t* indices, std::size_t count,
           FixedMoments& out) noexcept {
  sumAtSse2(cells, indices, count, out);
}
}  // namespace sse2

void addToEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept {
  kHasAvx2 ? updateAvx2<true>(cells, count, m) : sse2::addToEach(cells, count, m);
}

void subtractFromEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept {
  kHasAvx2 ? updateAvx2<false>(cells, count, m) : sse2::subtractFromEach(cells, count, m);
}

void sumAt(const FixedMoments* cells, const std::uint32_t* indices, std::size_t count,
           FixedMoments& out) noexcept {
  kHasAvx2 ? sumAtAvx2(cells, indices, count, out) : sse2::sumAt(cells, indices, count, out);
}

#else  // other CPUs: plain loops

void addToEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept {
  for (std::size_t i = 0; i < count; ++i) cells[i] += m;
}

void subtractFromEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept {
  for (std::size_t i = 0; i < count; ++i) cells[i] -= m;
}

void sumAt(const FixedMoments* cells, const std::uint32_t* indices, std::size_t count,
           FixedMoments& out) noexcept {
  out = FixedMoments{};
  for (std::size_t i = 0; i < count; ++i) out += cells[indices[i]];
}

#endif

}  // namespace lidarscope::core::detail
