// NearestBlocks (block-shared k-nearest lists) against the tree's own k-nearest query for every
// point in Morton order: same distances, same points (ties at the k-th distance aside), and a
// refusal rather than a wrong answer when the guess of the reach is far too small.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/index/NearestBlocks.h"
#include "core/index/PointIndex.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

/// Runs NearestBlocks over every sorted position as scale selection does (the previous answer's
/// k-th distance as the reach) and checks each answer it gives against the tree. Returns how many
/// it answered.
std::size_t checkAgainstTheTree(const PointCloud& cloud, std::size_t k) {
  const PointIndex index(cloud);
  NearestBlocks blocks;
  std::vector<std::uint32_t> expected, got;
  std::vector<float> expectedDistance, gotDistance;
  float reach = 0.0F;
  std::size_t answered = 0;
  for (std::uint32_t position = 0; position < index.size(); ++position) {
    index.nearestSorted(index.sortedPoint(position), k, expected, expectedDistance);
    if (reach > 0.0F && blocks.nearest(index, position, k, reach, got, gotDistance)) {
      ++answered;
      EXPECT_EQ(gotDistance, expectedDistance) << "position " << position;
      // The same points; among equal distances the order may differ, so compare as sets below
      // the k-th distance.
      std::vector<std::uint32_t> a, b;
      for (std::size_t i = 0; i < k; ++i) {
        if (expectedDistance[i] < expectedDistance[k - 1]) {
          a.push_back(expected[i]);
          b.push_back(got[i]);
        }
      }
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      EXPECT_EQ(a, b) << "position " << position;
      EXPECT_TRUE(std::is_sorted(gotDistance.begin(), gotDistance.end()));
    }
    reach = std::sqrt(expectedDistance.back());
  }
  return answered;
}

TEST(NearestBlocks, EqualsTheTreeOnGroundAndInABall) {
  const std::size_t onGround = checkAgainstTheTree(test::flatGround(6000, 10, 10, 0.02, 11), 100);
  const std::size_t inBall = checkAgainstTheTree(test::uniformBall(4000, 1.0, 12), 30);
  // Most points are answered from their block, not left to the tree.
  EXPECT_GT(onGround, 5000U);
  EXPECT_GT(inBall, 3000U);
}

TEST(NearestBlocks, DuplicatedPointsTieByPosition) {
  // Every point twice: equal distances everywhere; the lists still hold the k nearest distances.
  PointCloud ground = test::flatGround(2000, 5, 5, 0.01, 13);
  const std::size_t n = ground.size();
  for (std::size_t i = 0; i < n; ++i) {
    ground.x().push_back(ground.x()[i]);
    ground.y().push_back(ground.y()[i]);
    ground.z().push_back(ground.z()[i]);
  }
  EXPECT_GT(checkAgainstTheTree(ground, 40), 3000U);
}

TEST(NearestBlocks, RefusesWhatItCannotGuarantee) {
  const PointCloud cloud = test::flatGround(3000, 10, 10, 0.02, 14);
  const PointIndex index(cloud);
  NearestBlocks blocks;
  std::vector<std::uint32_t> positions;
  std::vector<float> distances;
  // A reach a thousandth of the spacing: the block's gather holds almost nothing.
  EXPECT_FALSE(blocks.nearest(index, 100, 50, 1e-4F, positions, distances));
  EXPECT_FALSE(blocks.nearest(index, 100, 50, 0.0F, positions, distances));
  EXPECT_FALSE(blocks.nearest(index, 100, 0, 1.0F, positions, distances));
}

}  // namespace
}  // namespace lidarscope::core
