// The support sums' SIMD kernels (the fast sweep's, the streaming block update's) equal plain
// FixedMoments arithmetic, in both their AVX2 (when the CPU has it) and SSE2 versions.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/support/detail/MomentKernels.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core::detail {
namespace {

FixedMoments randomMoments(test::Rng& rng) {
  FixedMoments m;
  for (int p = 0; p < 3; ++p) {  // a few quantised points, large enough to wrap the squares
    m.add({static_cast<std::int64_t>(rng.uniform(-3e9, 3e9)),
           static_cast<std::int64_t>(rng.uniform(-3e9, 3e9)),
           static_cast<std::int64_t>(rng.uniform(-3e9, 3e9))});
  }
  return m;
}

using Update = void (*)(FixedMoments*, std::size_t, const FixedMoments&) noexcept;
using Gather = void (*)(const FixedMoments*, const std::uint32_t*, std::size_t,
                        FixedMoments&) noexcept;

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

using GatherAndSpread = void (*)(const BlockCube&, std::size_t, int, std::int32_t, std::uint32_t,
                                 const FixedMoments&, FixedMoments*) noexcept;

// A block's cells: 6 layers of 7 slots, 0-19 cells per slot (ranges that end anywhere in a group
// of eight, and empty ones) sorted along x in [-4, 12]; voxels 0-99, the old ones below 50.
void expectCubeKernelMatches(GatherAndSpread kernel) {
  test::Rng rng(23);
  constexpr std::size_t kWidth = 7;
  constexpr std::size_t kSlots = 6 * kWidth;
  constexpr std::uint32_t kFirstNew = 50;
  std::vector<std::uint32_t> slotStart;
  std::vector<std::int32_t> at;
  std::vector<std::uint32_t> voxel;
  for (std::size_t slot = 0; slot < kSlots; ++slot) {
    slotStart.push_back(static_cast<std::uint32_t>(at.size()));
    const auto cells = static_cast<int>(rng.uniform(0.0, 20.0));
    std::vector<std::int32_t> xs;
    for (int c = 0; c < cells; ++c)
      xs.push_back(static_cast<std::int32_t>(rng.uniform(-4.0, 13.0)));
    std::sort(xs.begin(), xs.end());
    for (const std::int32_t x : xs) {
      at.push_back(x);
      voxel.push_back(static_cast<std::uint32_t>(rng.uniform(0.0, 100.0)));
    }
  }
  slotStart.push_back(static_cast<std::uint32_t>(at.size()));
  std::vector<FixedMoments> moments(at.size());
  for (auto& m : moments) m = randomMoments(rng);
  at.resize(at.size() + kBlockCubePadding, 0);
  voxel.resize(voxel.size() + kBlockCubePadding, 0);
  const FixedMoments delta = randomMoments(rng);
  for (const int h : {1, 2}) {
    const auto span = static_cast<std::size_t>(2 * h + 1);
    for (std::size_t firstSlot = 0; firstSlot + (span - 1) * kWidth + span <= kSlots; ++firstSlot) {
      for (std::int32_t iLow = -6; iLow <= 12; iLow += 3) {
        for (const bool wantOwn : {true, false}) {
          std::vector<FixedMoments> change(moments.size());
          std::vector<FixedMoments> expectedChange(moments.size());
          FixedMoments own = randomMoments(rng);  // added to, not overwritten
          FixedMoments expectedOwn = own;
          for (std::size_t layer = 0; layer < span; ++layer) {
            const std::size_t slot = firstSlot + layer * kWidth;
            for (std::uint32_t e = slotStart[slot]; e < slotStart[slot + span]; ++e) {
              if (at[e] < iLow || at[e] > iLow + 2 * h) continue;
              if (wantOwn) expectedOwn += moments[e];
              if (voxel[e] < kFirstNew) expectedChange[e] += delta;
            }
          }
          const BlockCube cube{at.data(),     voxel.data(),     moments.data(),
                               change.data(), slotStart.data(), kWidth};
          kernel(cube, firstSlot, h, iLow, kFirstNew, delta, wantOwn ? &own : nullptr);
          ASSERT_EQ(change, expectedChange)
              << "h " << h << ", slot " << firstSlot << ", x from " << iLow;
          ASSERT_EQ(own, expectedOwn) << "h " << h << ", slot " << firstSlot << ", x from " << iLow;
        }
      }
    }
  }
}

TEST(MomentKernels, TheBlockCubeKernelSumsAndSpreadsOverExactlyTheCube) {
  expectCubeKernelMatches(&gatherAndSpread);
}

#if defined(__x86_64__)
TEST(MomentKernels, TheSse2BlockCubeKernelSumsAndSpreadsOverExactlyTheCube) {
  expectCubeKernelMatches(&sse2::gatherAndSpread);
}
#endif

}  // namespace
}  // namespace lidarscope::core::detail
