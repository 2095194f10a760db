#include "core/support/detail/MomentKernels.h"

#include <climits>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "core/common/Cpu.h"

namespace lidarscope::core::detail {

namespace {

// Cell by cell (CPUs without AVX2, and the reference the tests hold the AVX2 kernel to).
void plainGatherAndSpread(const BlockCube& cube, std::size_t firstSlot, int h, std::int32_t iLow,
                          std::uint32_t firstNew, const FixedMoments& delta,
                          FixedMoments* own) noexcept {
  const auto reach = static_cast<std::uint32_t>(2 * h);
  const auto span = static_cast<std::size_t>(2 * h + 1);
  FixedMoments sum;
  for (std::size_t layer = 0; layer < span; ++layer) {
    const std::size_t slot = firstSlot + layer * cube.width;
    const std::uint32_t end = cube.slotStart[slot + span];
    for (std::uint32_t e = cube.slotStart[slot]; e < end; ++e) {
      if (static_cast<std::uint32_t>(cube.at[e] - iLow) > reach) {
        continue;  // outside [iLow, iLow + 2h]
      }
      if (own != nullptr) {
        sum += cube.moments[e];
      }
      if (cube.voxel[e] < firstNew) {
        cube.change[e] += delta;
      }
    }
  }
  if (own != nullptr) {
    *own += sum;
  }
}

}  // namespace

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

Wide addWide(const Wide& x, const Wide& y) __attribute__((target("avx2")));
Wide addWide(const Wide& x, const Wide& y) {
  return {_mm256_add_epi64(x.a, y.a), _mm256_add_epi64(x.b, y.b), _mm_add_epi64(x.c, y.c)};
}

// Eight cells at a time: which lie in the cube's x range and which are old, as bit masks, then
// the adds for the set bits only (about half the cells a layer's range holds are outside).
template <bool kOwn>
__attribute__((target("avx2"))) void gatherAndSpreadAvx2(const BlockCube& cube,
                                                         std::size_t firstSlot, int h,
                                                         std::int32_t iLow, std::uint32_t firstNew,
                                                         const FixedMoments& delta,
                                                         FixedMoments* own) {
  const __m256i below = _mm256_set1_epi32(iLow - 1);          // in range: x > iLow - 1
  const __m256i above = _mm256_set1_epi32(iLow + 2 * h + 1);  // and x < iLow + 2h + 1
  const __m256i bias = _mm256_set1_epi32(INT32_MIN);          // unsigned order as signed
  const __m256i newFrom = _mm256_set1_epi32(static_cast<std::int32_t>(firstNew ^ 0x80000000U));
  const Wide d = loadWide(delta);
  Wide sum{_mm256_setzero_si256(), _mm256_setzero_si256(), _mm_setzero_si128()};
  const auto span = static_cast<std::size_t>(2 * h + 1);
  for (std::size_t layer = 0; layer < span; ++layer) {
    const std::size_t slot = firstSlot + layer * cube.width;
    const std::uint32_t end = cube.slotStart[slot + span];
    for (std::uint32_t e = cube.slotStart[slot]; e < end; e += 8) {
      const __m256i x = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(cube.at + e));
      const __m256i in =
          _mm256_and_si256(_mm256_cmpgt_epi32(x, below), _mm256_cmpgt_epi32(above, x));
      auto mask = static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(in)));
      if (end - e < 8) {
        mask &= (1U << (end - e)) - 1U;
      }
      if (mask == 0) {
        continue;
      }
      const __m256i v = _mm256_xor_si256(
          _mm256_loadu_si256(reinterpret_cast<const __m256i*>(cube.voxel + e)), bias);
      unsigned old = mask & static_cast<unsigned>(_mm256_movemask_ps(
                                _mm256_castsi256_ps(_mm256_cmpgt_epi32(newFrom, v))));
      if (kOwn) {
        for (unsigned m = mask; m != 0; m &= m - 1) {
          sum = addWide(sum, loadWide(cube.moments[e + static_cast<unsigned>(__builtin_ctz(m))]));
        }
      }
      for (; old != 0; old &= old - 1) {
        FixedMoments& c = cube.change[e + static_cast<unsigned>(__builtin_ctz(old))];
        storeWide(c, addWide(loadWide(c), d));
      }
    }
  }
  if (kOwn) {
    storeWide(*own, addWide(loadWide(*own), sum));
  }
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
void gatherAndSpread(const BlockCube& cube, std::size_t firstSlot, int h, std::int32_t iLow,
                     std::uint32_t firstNew, const FixedMoments& delta,
                     FixedMoments* own) noexcept {
  plainGatherAndSpread(cube, firstSlot, h, iLow, firstNew, delta, own);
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

void gatherAndSpread(const BlockCube& cube, std::size_t firstSlot, int h, std::int32_t iLow,
                     std::uint32_t firstNew, const FixedMoments& delta,
                     FixedMoments* own) noexcept {
  if (!kHasAvx2) {
    plainGatherAndSpread(cube, firstSlot, h, iLow, firstNew, delta, own);
  } else if (own != nullptr) {
    gatherAndSpreadAvx2<true>(cube, firstSlot, h, iLow, firstNew, delta, own);
  } else {
    gatherAndSpreadAvx2<false>(cube, firstSlot, h, iLow, firstNew, delta, own);
  }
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

void gatherAndSpread(const BlockCube& cube, std::size_t firstSlot, int h, std::int32_t iLow,
                     std::uint32_t firstNew, const FixedMoments& delta,
                     FixedMoments* own) noexcept {
  plainGatherAndSpread(cube, firstSlot, h, iLow, firstNew, delta, own);
}

#endif

}  // namespace lidarscope::core::detail
