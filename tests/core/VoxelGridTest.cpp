#include <gtest/gtest.h>

#include <map>

#include "core/common/Error.h"
#include "core/grid/VoxelGrid.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

TEST(VoxelGrid, RejectsNonPositiveVoxelSize) {
  EXPECT_THROW(VoxelGrid(0.0), ParameterError);
  EXPECT_THROW(VoxelGrid(-0.1), ParameterError);
  EXPECT_THROW(VoxelGrid(std::nan("")), ParameterError);
}

TEST(VoxelGrid, KeysFollowTheFloorRule) {
  VoxelGrid grid(0.125);  // a power of two: every boundary below is exact in float
  EXPECT_EQ(grid.keyOf({0.0625F, -0.0625F, 0.25F}), (VoxelKey{0, -1, 2}));
  EXPECT_EQ(grid.keyOf({-0.125F, 0.0F, 0.124F}), (VoxelKey{-1, 0, 0}));
  EXPECT_THROW(grid.keyOf({1e6F, 0.0F, 0.0F}), ParameterError);
  EXPECT_THROW(grid.keyOf({std::nanf(""), 0.0F, 0.0F}), ParameterError);
  const VoxelKey key{-5, 7, -1048576};
  EXPECT_EQ(VoxelKey::unpack(key.packed()), key);
}

TEST(VoxelGrid, MomentsMatchABruteForceGrouping) {
  const PointCloud cloud = test::uniformBall(20000, 1.0, 11);
  VoxelGrid grid(0.25);
  grid.build(cloud);
  // Brute force: group points by key with std::map, accumulate about the voxel centre.
  std::map<std::uint64_t, Moments> expected;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const VoxelKey key = grid.keyOf(cloud.localPoint(i));
    expected[key.packed()].add(cloud.localPoint(i).cast<double>() - grid.centre(key));
  }
  ASSERT_EQ(grid.voxelCount(), expected.size());
  double total = 0;
  for (std::size_t v = 0; v < grid.voxelCount(); ++v) {
    const Moments& want = expected.at(grid.key(v).packed());
    EXPECT_EQ(grid.moments(v).n, want.n);
    EXPECT_TRUE(grid.moments(v).s2.isApprox(want.s2, 1e-12));
    total += grid.moments(v).n;
  }
  EXPECT_EQ(total, static_cast<double>(cloud.size()));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ASSERT_EQ(grid.key(grid.pointVoxel()[i]), grid.keyOf(cloud.localPoint(i)));
  }
}

TEST(VoxelGrid, IncrementalBatchesEqualOneBatch) {
  const PointCloud cloud = test::flatGround(10000, 5.0, 5.0, 0.02, 12);
  VoxelGrid whole(0.1);
  whole.build(cloud);
  VoxelGrid streamed(0.1);
  std::size_t newVoxels = 0;
  for (std::size_t start = 0; start < cloud.size(); start += 777) {
    const std::size_t count = std::min<std::size_t>(777, cloud.size() - start);
    const std::size_t before = streamed.voxelCount();
    EXPECT_EQ(streamed.insertPoints(cloud.x().data() + start, cloud.y().data() + start,
                                    cloud.z().data() + start, count),
              before);
    newVoxels += streamed.voxelCount() - before;
  }
  ASSERT_EQ(streamed.voxelCount(), whole.voxelCount());
  EXPECT_EQ(newVoxels, whole.voxelCount());
  EXPECT_EQ(streamed.pointVoxel(), whole.pointVoxel());
  for (std::size_t v = 0; v < whole.voxelCount(); ++v) {
    EXPECT_EQ(streamed.key(v), whole.key(v));
    EXPECT_EQ(streamed.moments(v).n, whole.moments(v).n);
    EXPECT_EQ(streamed.moments(v).s2, whole.moments(v).s2);  // same order of additions: exact
  }
}

TEST(VoxelGrid, RemovingPointsRestoresTheEarlierMoments) {
  const PointCloud cloud = test::uniformBall(3000, 0.5, 13);
  VoxelGrid grid(0.2);
  grid.insertPoints(cloud.x().data(), cloud.y().data(), cloud.z().data(), 2000);
  const std::vector<Moments> before = grid.allMoments();
  const std::size_t voxelsBefore = grid.voxelCount();
  grid.insertPoints(cloud.x().data() + 2000, cloud.y().data() + 2000, cloud.z().data() + 2000,
                    1000);
  for (std::size_t i = 2000; i < 3000; ++i) {
    grid.removePoint(i, cloud.localPoint(i));
  }
  for (std::size_t v = 0; v < voxelsBefore; ++v) {
    EXPECT_EQ(grid.moments(v).n, before[v].n);
    EXPECT_LT((grid.moments(v).s2 - before[v].s2).cwiseAbs().maxCoeff(), 1e-12);
  }
  for (std::size_t v = voxelsBefore; v < grid.voxelCount(); ++v) {
    EXPECT_EQ(grid.moments(v).n, 0.0) << "voxel created by removed points keeps its slot, empty";
  }
}

TEST(VoxelGrid, CancelledBuildThrows) {
  const PointCloud cloud = test::uniformBall(1000, 1.0, 14);
  CancelToken token;
  token.requestCancel();
  TaskContext task({}, &token);
  VoxelGrid grid(0.1);
  EXPECT_THROW(grid.build(cloud, task), CancelledError);
}

}  // namespace
}  // namespace lidarscope::core
