#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <tuple>
#include <vector>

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
  // Brute force: group the quantised points by key with std::map.
  std::map<std::uint64_t, FixedMoments> expected;
  std::map<std::uint64_t, Moments> floating;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto q = grid.quantize(cloud.localPoint(i));
    const VoxelKey key = VoxelGrid::keyOfQuanta(q);
    expected[key.packed()].add(q);
    floating[key.packed()].add(cloud.localPoint(i).cast<double>() - grid.centre(key));
  }
  ASSERT_EQ(grid.voxelCount(), expected.size());
  std::uint64_t total = 0;
  for (std::size_t v = 0; v < grid.voxelCount(); ++v) {
    EXPECT_EQ(grid.fixedMoments(v), expected.at(grid.key(v).packed()));  // exact
    // Decoded moments equal the floating-point ones up to the 0.06 mm quantisation.
    const Moments want = floating.at(grid.key(v).packed());
    const Moments got = grid.moments(v);
    EXPECT_LT((got.s1 - want.s1).cwiseAbs().maxCoeff(), want.n * grid.quantum());
    total += grid.count(v);
  }
  EXPECT_EQ(total, cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ASSERT_EQ(grid.key(grid.pointVoxel()[i]), grid.keyOf(cloud.localPoint(i)));
  }
  // Voxels come sorted by (k, j, i), x fastest.
  for (std::size_t v = 1; v < grid.voxelCount(); ++v) {
    const VoxelKey& a = grid.key(v - 1);
    const VoxelKey& b = grid.key(v);
    ASSERT_LT(std::make_tuple(a.k, a.j, a.i), std::make_tuple(b.k, b.j, b.i));
  }
}

TEST(VoxelGrid, BuildInPartsOnTwoThreadsEqualsBruteForce) {
  // 300,000 points: the sorted points are cut into four parts, many voxels straddle a cut.
  const PointCloud cloud = test::uniformBall(300000, 1.0, 12);
  VoxelGrid one(0.05);
  one.build(cloud, TaskContext::none(), 1);
  VoxelGrid two(0.05);
  two.build(cloud, TaskContext::none(), 2);
  std::map<std::uint64_t, FixedMoments> expected;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto q = one.quantize(cloud.localPoint(i));
    expected[VoxelGrid::keyOfQuanta(q).packed()].add(q);
  }
  ASSERT_EQ(two.voxelCount(), expected.size());
  ASSERT_EQ(one.voxelCount(), expected.size());
  for (std::size_t w = 0; w < two.voxelCount(); ++w) {
    ASSERT_EQ(two.fixedMoments(w), expected.at(two.key(w).packed())) << "voxel " << w;
    ASSERT_EQ(two.key(w), one.key(w));
    ASSERT_EQ(two.fixedMoments(w), one.fixedMoments(w));
  }
  ASSERT_EQ(two.pointVoxel(), one.pointVoxel());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ASSERT_EQ(two.key(two.pointVoxel()[i]), two.keyOf(cloud.localPoint(i)));
  }
}

TEST(VoxelGrid, IncrementalBatchesEqualOneBatch) {
  const PointCloud cloud = test::flatGround(10000, 5.0, 5.0, 0.02, 12);
  VoxelGrid whole(0.1);
  whole.build(cloud);
  VoxelGrid streamed(0.1);
  for (std::size_t start = 0; start < cloud.size(); start += 777) {
    const std::size_t count = std::min<std::size_t>(777, cloud.size() - start);
    const std::size_t before = streamed.voxelCount();
    EXPECT_EQ(streamed.insertPoints(cloud.x().data() + start, cloud.y().data() + start,
                                    cloud.z().data() + start, count),
              before);
  }
  ASSERT_EQ(streamed.voxelCount(), whole.voxelCount());
  for (std::size_t v = 0; v < whole.voxelCount(); ++v) {
    const auto found = streamed.find(whole.key(v));
    ASSERT_TRUE(found.has_value());
    // Integer sums: any insertion order gives the same bits.
    EXPECT_EQ(streamed.fixedMoments(*found), whole.fixedMoments(v));
  }
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ASSERT_EQ(streamed.key(streamed.pointVoxel()[i]), whole.key(whole.pointVoxel()[i]));
  }
}

TEST(VoxelGrid, ABatchWithAPointOutOfRangeAddsNothing) {
  const PointCloud cloud = test::flatGround(3000, 5.0, 5.0, 0.02, 14);
  VoxelGrid grid(0.1);
  grid.insertPoints(cloud.x().data(), cloud.y().data(), cloud.z().data(), 1000);
  const std::vector<FixedMoments> before = grid.allFixedMoments();
  const std::size_t voxels = grid.voxelCount();
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), 1e9F}) {
    // The bad point comes late in the batch, after points that would create voxels.
    std::vector<float> x(cloud.x().begin() + 1000, cloud.x().end());
    x[1500] = bad;
    EXPECT_THROW(
        grid.insertPoints(x.data(), cloud.y().data() + 1000, cloud.z().data() + 1000, 2000),
        ParameterError);
    EXPECT_EQ(grid.voxelCount(), voxels);
    EXPECT_EQ(grid.pointCount(), 1000U);
    EXPECT_EQ(grid.allFixedMoments(), before);
  }
}

TEST(VoxelGrid, RemovingPointsRestoresTheEarlierMomentsExactly) {
  const PointCloud cloud = test::uniformBall(3000, 0.5, 13);
  VoxelGrid grid(0.2);
  grid.insertPoints(cloud.x().data(), cloud.y().data(), cloud.z().data(), 2000);
  const std::vector<FixedMoments> before = grid.allFixedMoments();
  const std::size_t voxelsBefore = grid.voxelCount();
  grid.insertPoints(cloud.x().data() + 2000, cloud.y().data() + 2000, cloud.z().data() + 2000,
                    1000);
  for (std::size_t i = 2000; i < 3000; ++i) {
    grid.removePoint(i, cloud.localPoint(i));
  }
  for (std::size_t v = 0; v < voxelsBefore; ++v) {
    EXPECT_EQ(grid.fixedMoments(v), before[v]);
  }
  for (std::size_t v = voxelsBefore; v < grid.voxelCount(); ++v) {
    EXPECT_EQ(grid.count(v), 0U) << "voxel created by removed points keeps its slot, empty";
  }
}

TEST(VoxelGrid, HugeBoundingBoxFallsBackToHashing) {
  // Two clusters 5 km apart at 1 cm voxels: more than 2^32 voxels in the bounding box.
  PointCloud cloud = test::uniformBall(2000, 0.5, 15);
  for (std::size_t i = 0; i < cloud.size(); i += 2) {
    cloud.x()[i] += 5000.0F;
  }
  VoxelGrid grid(0.01);
  grid.build(cloud);
  std::uint64_t total = 0;
  for (std::size_t v = 0; v < grid.voxelCount(); ++v) {
    total += grid.count(v);
  }
  EXPECT_EQ(total, cloud.size());
  EXPECT_EQ(grid.key(grid.pointVoxel()[0]), grid.keyOf(cloud.localPoint(0)));
}

TEST(VoxelGrid, AKeyTooWideToShareWithThePointIndexSortsByPairs) {
  // 2 km along every axis at 1 cm voxels: 18 bits of key per axis and 12 of point index, more than
  // 64 together; the build sorts (key, point) pairs and gives the same voxels in (k, j, i) order.
  PointCloud cloud = test::uniformBall(3000, 0.5, 21);
  for (std::size_t i = 0; i < cloud.size(); i += 2) {
    cloud.x()[i] += 2000.0F;
    cloud.y()[i] += 2000.0F;
    cloud.z()[i] += 2000.0F;
  }
  VoxelGrid sorted(0.01);
  sorted.build(cloud);
  VoxelGrid hashed(0.01);
  hashed.insertPoints(cloud.x().data(), cloud.y().data(), cloud.z().data(), cloud.size());
  ASSERT_EQ(sorted.voxelCount(), hashed.voxelCount());
  for (std::size_t v = 0; v < sorted.voxelCount(); ++v) {
    const VoxelKey& key = sorted.key(v);
    if (v > 0) {
      const VoxelKey& before = sorted.key(v - 1);
      ASSERT_LT(std::tie(before.k, before.j, before.i), std::tie(key.k, key.j, key.i));
    }
    const auto same = hashed.find(key);
    ASSERT_TRUE(same.has_value());
    EXPECT_EQ(sorted.fixedMoments(v), hashed.fixedMoments(*same));
  }
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    ASSERT_EQ(sorted.key(sorted.pointVoxel()[p]), sorted.keyOf(cloud.localPoint(p)));
  }
}

// A stream reserves address space for millions of voxels; reserving must not map it (that would
// clear hundreds of MB up front: it once did, and a 30,000-point playback took 0.5 s to start).
TEST(VoxelGrid, ReservingLeavesThePagesUnmapped) {
  VoxelGrid grid(0.1);
  grid.reserve(std::size_t{1} << 22, std::size_t{1} << 23);
  const auto& moments = grid.allFixedMoments();
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto begin = (reinterpret_cast<std::uintptr_t>(moments.data()) + page - 1) & ~(page - 1);
  const auto end =
      (reinterpret_cast<std::uintptr_t>(moments.data() + moments.capacity())) & ~(page - 1);
  ASSERT_GT(end, begin);
  std::vector<unsigned char> flags((end - begin) / page);
  ASSERT_EQ(mincore(reinterpret_cast<void*>(begin), end - begin, flags.data()), 0);
  const auto resident =
      std::count_if(flags.begin(), flags.end(), [](unsigned char f) { return (f & 1) != 0; });
  EXPECT_LT(static_cast<std::size_t>(resident), flags.size() / 10)
      << "of " << flags.size() << " pages";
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
