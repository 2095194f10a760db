// The sweep's forward cursors find exactly the voxels the hash index finds.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "core/grid/NeighbourSweep.h"
#include "core/grid/VoxelGrid.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

TEST(NeighbourSweep, FindsWhatTheHashIndexFindsAtEveryOffset) {
  // A sparse ball (most neighbours empty) and a plane (rows full): both cursor paths.
  PointCloud cloud = test::uniformBall(20000, 1.0, 3);
  const PointCloud plane = test::flatGround(20000, 3.0, 2.0, 0.01, 4);
  for (std::size_t p = 0; p < plane.size(); ++p) {
    cloud.x().push_back(plane.x()[p] + 2.5F);
    cloud.y().push_back(plane.y()[p]);
    cloud.z().push_back(plane.z()[p]);
  }
  VoxelGrid grid(0.1);
  grid.build(cloud);
  ASSERT_TRUE(grid.keysSorted());
  // Offsets of both signs, beyond the forward half, and far ones that leave the cloud.
  std::vector<VoxelKey> offsets = NeighbourSweep::forwardHalf(2);
  offsets.push_back({-1, 0, 0});
  offsets.push_back({3, -2, -1});
  offsets.push_back({0, 0, -40});
  offsets.push_back({40, 0, 0});
  NeighbourSweep sweep(grid, offsets);
  std::size_t found = 0;
  for (std::size_t v = 0; v < grid.voxelCount(); ++v) {
    const VoxelKey& key = grid.key(v);
    for (std::size_t o = 0; o < offsets.size(); ++o) {
      const VoxelKey& d = offsets[o];
      const auto expected = grid.find({key.i + d.i, key.j + d.j, key.k + d.k});
      ASSERT_EQ(sweep.find(v, o), expected) << "voxel " << v << " offset " << o;
      found += expected ? 1 : 0;
    }
  }
  EXPECT_GT(found, grid.voxelCount() * 4) << "the clouds have neighbours to find";
}

TEST(NeighbourSweep, TheForwardHalfMeetsEachPairOnce) {
  for (int reach = 1; reach <= 4; ++reach) {
    const std::vector<VoxelKey> half = NeighbourSweep::forwardHalf(reach);
    const int side = 2 * reach + 1;
    ASSERT_EQ(static_cast<int>(half.size()), (side * side * side - 1) / 2);
    for (const VoxelKey& d : half) {
      EXPECT_TRUE(inGridOrder(VoxelKey{}, d));
      EXPECT_EQ(std::count(half.begin(), half.end(), VoxelKey{-d.i, -d.j, -d.k}), 0);
    }
  }
}

TEST(NeighbourSweep, NeedsAGridNumberedInGridOrder) {
  VoxelGrid grid(0.5);
  // Inserted from high to low keys: numbered in order of arrival, not in grid order.
  const float x[] = {3.0F, 2.0F, 1.0F};
  const float y[] = {0.0F, 0.0F, 0.0F};
  const float z[] = {0.0F, 0.0F, 0.0F};
  grid.insertPoints(x, y, z, 1);
  EXPECT_TRUE(grid.keysSorted());
  grid.insertPoints(x + 1, y + 1, z + 1, 2);
  EXPECT_FALSE(grid.keysSorted());
  EXPECT_THROW(NeighbourSweep(grid, NeighbourSweep::forwardHalf(1)), std::logic_error);
  // A stream whose new voxels come after the old keeps the order.
  VoxelGrid stream(0.5);
  stream.insertPoints(x + 2, y + 2, z + 2, 1);
  stream.insertPoints(x + 1, y + 1, z + 1, 1);
  stream.insertPoints(x, y, z, 1);
  EXPECT_TRUE(stream.keysSorted());
  stream.reset();
  EXPECT_TRUE(stream.keysSorted());
}

}  // namespace
}  // namespace lidarscope::core
