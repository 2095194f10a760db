#pragma once
// The fast sweep's inner loops over FixedMoments records (80 bytes: ten 64-bit sums). Written with
// SIMD intrinsics, AVX2 where the CPU has it (checked once at run time) and SSE2 otherwise: left
// to itself GCC interchanges the add-to-many-cells loop (field by field over the cells, through
// the stack) and runs it 3x slower. Wrap-around integer adds, so the results are exact either way.

#include <cstddef>
#include <cstdint>

#include "core/grid/FixedMoments.h"

namespace lidarscope::core::detail {

/// cells[c] += m for c in [0, count).
void addToEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept;
/// cells[c] -= m for c in [0, count).
void subtractFromEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept;
/// out = the sum of cells[indices[i]] for i in [0, count) (zero when count is 0).
void sumAt(const FixedMoments* cells, const std::uint32_t* indices, std::size_t count,
           FixedMoments& out) noexcept;

#if defined(__x86_64__)
/// The SSE2 versions a CPU without AVX2 runs (exposed for the tests).
namespace sse2 {
void addToEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept;
void subtractFromEach(FixedMoments* cells, std::size_t count, const FixedMoments& m) noexcept;
void sumAt(const FixedMoments* cells, const std::uint32_t* indices, std::size_t count,
           FixedMoments& out) noexcept;
}  // namespace sse2
#endif

}  // namespace lidarscope::core::detail
