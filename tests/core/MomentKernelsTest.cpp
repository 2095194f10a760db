// The fast sweep's SIMD kernels equal plain FixedMoments arithmetic, in both their AVX2 (when the
// CPU has it) and SSE2 versions.

#include <gtest/gtest.h>

#include <vector>

#include "core/support/MomentKernels.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core::detail {
namespace {

FixedMoments randomMoments(test::Rng& rng) {
  FixedMoments m;
  for (int p = 0; p < 3; ++p) {  // a few quantised points, large enough to wrap the squares
    m.add({static_cast<std::int64_t>(rng.uniform(-3e9, 3e9)), static_cast<std::int64_t>(rng.uniform(-3e9, 3e9)),
           static_cast<std::int64_t>(rng.uniform(-3e9, 3e9))});
  }
  return m;
}

using Update = void (*)(FixedMoments*, std::size_t, const FixedMoments&) noexcept;
using Gather = void (*)(const FixedMoments*, const std::uint32_t*, std::size_t, FixedMoments&) noexcept;

void expectKernelsMatch(Update add, Update subtract, Gather sum) {
  test::Rng rng(21);
  std::vector<FixedMoments> cells(40);
  for (auto& c : cells) c = randomMoments(rng);
  std::vector<FixedMoments> expected = cells;
  const FixedMoments m = randomMoments(rng);
  add(cells.data() + 3, 17, m);
  for (std::size_t i = 3; i < 20; ++i) expected[i] += m;
  subtract(cells.data() + 10, 21, m);
  for (std::size_t i = 10; i < 31; ++i) expected[i] -= m;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    ASSERT_EQ(cells[i], expected[i]) << "cell " << i;  // and the cells outside are untouched
  }
  const std::vector<std::uint32_t> indices = {7, 0, 39, 7, 12};
  FixedMoments gathered;
  sum(cells.data(), indices.data(), indices.size(), gathered);
  FixedMoments plain;
  for (auto i : indices) plain += cells[i];
  EXPECT_EQ(gathered, plain);
  sum(cells.data(), indices.data(), 0, gathered);
  EXPECT_EQ(gathered, FixedMoments{});
}

TEST(MomentKernels, DispatchedKernelsEqualPlainArithmetic) {
  expectKernelsMatch(&addToEach, &subtractFromEach, &sumAt);
}

#if defined(__x86_64__)
TEST(MomentKernels, Sse2KernelsEqualPlainArithmetic) {
  expectKernelsMatch(&sse2::addToEach, &sse2::subtractFromEach, &sse2::sumAt);
}
#endif

}  // namespace
}  // namespace lidarscope::core::detail
