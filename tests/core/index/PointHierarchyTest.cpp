// The view's octree and its level-of-detail selection: the hierarchy is a permutation whose
// leaves hold exactly the points of their cells, and a view within a budget draws every point of
// a region that fills it (issue 25: zoomed on 1 m of a 20M-point cloud, every point is drawn).

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/index/DetailSelection.h"
#include "core/index/PointHierarchy.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

/// The drawn points' cloud indices.
std::vector<std::uint32_t> drawnPoints(const PointHierarchy& hierarchy,
                                       const DetailSelection& selection) {
  std::vector<std::uint32_t> drawn;
  for (const LeafDraw& leaf : selection.leaves) {
    const std::uint32_t begin = hierarchy.nodes()[leaf.node].begin;
    drawn.insert(drawn.end(), hierarchy.order().begin() + begin,
                 hierarchy.order().begin() + begin + leaf.points);
  }
  return drawn;
}

TEST(PointHierarchy, IsAPermutationWhoseLeavesHoldTheirCellsPoints) {
  PointCloud cloud = test::flatGround(200000, 50.0, 30.0, 0.05, 7);
  const PointCloud ball = test::uniformBall(50000, 3.0, 8);
  cloud.append(ball);
  const PointHierarchy hierarchy(cloud, TaskContext::none(), 512);
  ASSERT_EQ(hierarchy.pointCount(), cloud.size());
  std::vector<std::uint32_t> sorted = hierarchy.order();
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> identity(cloud.size());
  std::iota(identity.begin(), identity.end(), 0U);
  EXPECT_EQ(sorted, identity);

  std::size_t leafPoints = 0;
  std::size_t leaves = 0;
  for (const HierarchyNode& node : hierarchy.nodes()) {
    if (!node.isLeaf()) {
      // The children split the parent's range in order, each a half-size cell inside it.
      std::uint32_t next = node.begin;
      for (std::uint32_t c = node.firstChild; c < node.firstChild + node.childCount; ++c) {
        const HierarchyNode& child = hierarchy.nodes()[c];
        EXPECT_EQ(child.begin, next);
        EXPECT_FLOAT_EQ(child.size, node.size / 2);
        EXPECT_EQ(child.level, node.level + 1);
        next = child.end;
      }
      EXPECT_EQ(next, node.end);
      continue;
    }
    ++leaves;
    leafPoints += node.pointCount();
    EXPECT_TRUE(node.pointCount() <= 512 || node.level == hierarchy.depth());
    const float slack = 1e-4F * hierarchy.nodes().front().size;
    for (std::uint32_t i = node.begin; i < node.end; ++i) {
      const std::uint32_t p = hierarchy.order()[i];
      const Eigen::Vector3f position(cloud.x()[p], cloud.y()[p], cloud.z()[p]);
      ASSERT_TRUE((position.array() >= node.low.array() - slack).all() &&
                  (position.array() <= node.low.array() + node.size + slack).all())
          << "point " << p << " outside its leaf";
    }
  }
  EXPECT_EQ(leaves, hierarchy.leafCount());
  EXPECT_EQ(leafPoints, cloud.size());
  // The same cloud gives the same order (the shuffle is seeded).
  EXPECT_EQ(PointHierarchy(cloud, TaskContext::none(), 512).order(), hierarchy.order());
}

TEST(PointHierarchy, EmptyCloudAndOnePointAreValid) {
  EXPECT_TRUE(PointHierarchy(PointCloud{}).nodes().empty());
  PointCloud one = test::flatGround(1, 1.0, 1.0, 0.0, 3);
  const PointHierarchy hierarchy(one);
  ASSERT_EQ(hierarchy.nodes().size(), 1U);
  EXPECT_EQ(hierarchy.order(), std::vector<std::uint32_t>{0});
}

TEST(DetailSelection, TheWholeCloudInViewFillsTheBudgetEvenly) {
  const PointCloud cloud = test::flatGround(400000, 100.0, 100.0, 0.05, 11);
  const PointHierarchy hierarchy(cloud, TaskContext::none(), 1024);
  const ViewFrustum view =
      perspectiveView({50, 50, 150}, {50, 50, 0}, {0, 1, 0}, 60.0, 800, 600, 1.0, 1000.0);
  const DetailSelection unlimited = selectDetail(hierarchy, view, 0);
  EXPECT_EQ(unlimited.points, cloud.size());
  EXPECT_TRUE(unlimited.complete());

  const DetailSelection budgeted = selectDetail(hierarchy, view, 100000);
  EXPECT_LE(budgeted.points, 100000U);
  EXPECT_GE(budgeted.points, 95000U);  // floors of the per-leaf shares only
  EXPECT_EQ(budgeted.visiblePoints, cloud.size());
  EXPECT_FALSE(budgeted.complete());
  // Seen from straight above, a ground of even density is drawn evenly: every quarter of it
  // gets about a quarter of the points.
  std::array<std::size_t, 4> quarters{};
  for (const std::uint32_t p : drawnPoints(hierarchy, budgeted)) {
    ++quarters[(cloud.x()[p] > 50 ? 1U : 0U) + (cloud.y()[p] > 50 ? 2U : 0U)];
  }
  const auto drawn = static_cast<double>(budgeted.points);
  for (const std::size_t quarter : quarters) {
    EXPECT_NEAR(static_cast<double>(quarter), drawn / 4.0, 0.05 * drawn);
  }
}

TEST(DetailSelection, CellsOutsideTheViewDrawNothing) {
  const PointCloud cloud = test::flatGround(200000, 100.0, 100.0, 0.05, 12);
  const PointHierarchy hierarchy(cloud, TaskContext::none(), 1024);
  // Looking at the x > 50 half from above; the x < 50 half is out of view.
  const ViewFrustum view =
      perspectiveView({75, 50, 40}, {75, 50, 0}, {0, 1, 0}, 60.0, 800, 800, 1.0, 1000.0);
  const DetailSelection selection = selectDetail(hierarchy, view, 0);
  EXPECT_LT(selection.points, cloud.size() * 3 / 4);
  for (const std::uint32_t p : drawnPoints(hierarchy, selection)) {
    ASSERT_GT(cloud.x()[p], 40.0F) << "a point far outside the view is drawn";
  }
}

/// Every point of the 1 m square around (cx, cy) (any height), counted directly.
std::vector<std::uint32_t> pointsInSquare(const PointCloud& cloud, float cx, float cy) {
  std::vector<std::uint32_t> inside;
  for (std::uint32_t p = 0; p < cloud.size(); ++p) {
    if (std::abs(cloud.x()[p] - cx) <= 0.5F && std::abs(cloud.y()[p] - cy) <= 0.5F) {
      inside.push_back(p);
    }
  }
  return inside;
}

TEST(DetailSelection, ZoomedOnOneMetreOfTwentyMillionPointsEveryPointIsDrawn) {
  // 20M points: 500 m x 400 m of ground at 100 points per m2.
  const PointCloud cloud = test::flatGround(20000000, 500.0, 400.0, 0.05, 21);
  const PointHierarchy hierarchy(cloud);
  constexpr std::size_t kBudget = 1000000;
  const float cx = 123.4F;
  const float cy = 256.7F;
  const std::vector<std::uint32_t> inside = pointsInSquare(cloud, cx, cy);
  ASSERT_GT(inside.size(), 50U);

  const auto missing = [&](const ViewFrustum& view) {
    const DetailSelection selection = selectDetail(hierarchy, view, kBudget);
    EXPECT_LE(selection.points, kBudget);
    std::vector<std::uint32_t> drawn = drawnPoints(hierarchy, selection);
    std::sort(drawn.begin(), drawn.end());
    std::size_t count = 0;
    for (const std::uint32_t p : inside) {
      count += std::binary_search(drawn.begin(), drawn.end(), p) ? 0U : 1U;
    }
    return count;
  };
  const auto check = [&](const ViewFrustum& view, const char* what) {
    EXPECT_EQ(missing(view), 0U) << what << ": points of the region (" << inside.size()
                                 << ") not drawn";
  };
  // From above, the square filling a 1280 x 800 view (30 degrees: 1 m across at 1.87 m).
  check(perspectiveView({cx, cy, 1.87}, {cx, cy, 0}, {0, 1, 0}, 30.0, 1280, 800, 0.1, 2000.0),
        "from above");
  // Low and oblique: the region in front, the rest of the 20M points behind it in view.
  check(perspectiveView({cx - 1.2, cy, 0.9}, {cx, cy, 0}, {0, 0, 1}, 45.0, 1280, 800, 0.1, 2000.0),
        "oblique");

  // The whole cloud in view: the budget holds, and the region gets only its share.
  const ViewFrustum whole =
      perspectiveView({250, 200, 600}, {250, 200, 0}, {0, 1, 0}, 60.0, 1280, 800, 1.0, 5000.0);
  const DetailSelection overview = selectDetail(hierarchy, whole, kBudget);
  EXPECT_LE(overview.points, kBudget);
  EXPECT_GE(overview.points, kBudget * 9 / 10);
  EXPECT_GT(missing(whole), inside.size() * 9 / 10);
}

}  // namespace
}  // namespace lidarscope::core
