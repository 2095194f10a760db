// Lalonde et al.'s scan rule, shared by the batch scans and the streaming engine.

#include <gtest/gtest.h>

#include <vector>

#include "core/support/detail/ScanRule.h"

namespace lidarscope::core {
namespace {

TEST(ScanRule, ReusesWithinHalfTheCubeAndTheNearestAxisWins) {
  const int h = 3;  // k = 7
  EXPECT_TRUE(scanReuses(1, h));
  EXPECT_TRUE(scanReuses(3, h));   // 2 * 3 < 7
  EXPECT_FALSE(scanReuses(4, h));  // the slabs would cost more than the cube
  EXPECT_FALSE(scanReuses(0, h));  // no neighbour
  EXPECT_EQ(nearestScanNeighbour({2, 1, 3}, h).axis, 1);
  EXPECT_EQ(nearestScanNeighbour({2, 1, 3}, h).gap, 1);
  EXPECT_EQ(nearestScanNeighbour({2, 0, 2}, h).axis, 0) << "ties go to the lowest axis";
  EXPECT_EQ(nearestScanNeighbour({4, 0, 5}, h).axis, -1) << "none within h";
}

TEST(ScanRule, SlidingASumByTheSlabsGivesTheSumOfTheMovedCube) {
  // One dimension of cells with moments at x = 0..19: the cube [c - h, c + h] summed directly
  // against the cube of c - gap moved by the rule.
  const int h = 2;
  std::vector<FixedMoments> cells(20);
  for (int x = 0; x < 20; ++x) {
    cells[static_cast<std::size_t>(x)].add({x * 1000, 7 * x, 3});
    cells[static_cast<std::size_t>(x)].add({5, x, -x});
  }
  const auto cubeAt = [&](int centre) {
    FixedMoments sums;
    for (int x = centre - h; x <= centre + h; ++x) {
      sums += cells[static_cast<std::size_t>(x)];
    }
    return sums;
  };
  std::vector<int> slabs;
  const auto addSlab = [&](int axis, std::int32_t at, bool subtract, FixedMoments& sums) {
    EXPECT_EQ(axis, 0);
    slabs.push_back(subtract ? -at : at);
    if (subtract) {
      sums -= cells[static_cast<std::size_t>(at)];
    } else {
      sums += cells[static_cast<std::size_t>(at)];
    }
    return std::uint64_t{1};
  };
  for (int gap = 1; gap <= h; ++gap) {
    slabs.clear();
    FixedMoments sums = cubeAt(8);
    EXPECT_EQ(slideCubeSums(0, 8, gap, h, sums, addSlab), 2U * static_cast<unsigned>(gap));
    EXPECT_TRUE(sums == cubeAt(8 + gap)) << "gap " << gap;
  }
  EXPECT_EQ(slabs, (std::vector<int>{-6, 11, -7, 12})) << "left 6 and 7, entered 11 and 12";
}

}  // namespace
}  // namespace lidarscope::core
