// Every support method returns the direct sums exactly; the scans' read counters follow 2 d k^2.

#include <gtest/gtest.h>

#include "core/common/Error.h"
#include "core/io/CloudIo.h"
#include "core/support/SupportSums.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace lidarscope::core {
namespace {

/// Random sparse voxels: clusters and isolated points in a 3 m box, 0.1 m voxels.
PointCloud sparseCloud(std::uint64_t seed, std::size_t count) {
  test::Rng rng(seed);
  PointCloud cloud;
  cloud.resize(count);
  for (std::size_t p = 0; p < count; ++p) {
    cloud.setWorldPoint(p, {rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(0, 0.8)});
  }
  return cloud;
}

SupportResult run(const VoxelGrid& grid, SupportMethod method, double radius,
                  ScanAxis axis = ScanAxis::X, int threads = 1) {
  SupportParameters parameters;
  parameters.method = method;
  parameters.radius = radius;
  parameters.scanAxis = axis;
  parameters.threads = threads;
  SupportResult result;
  computeSupportSums(grid, parameters, result);
  return result;
}

void expectSameSums(const SupportResult& a, const SupportResult& b, const char* what) {
  ASSERT_EQ(a.sums.size(), b.sums.size());
  for (std::size_t v = 0; v < a.sums.size(); ++v) {
    ASSERT_EQ(a.sums[v], b.sums[v]) << what << ": voxel " << v;
  }
}

TEST(SupportSums, HalfWidthAndParameterErrors) {
  EXPECT_EQ(supportHalfWidth(0.4, 0.1), 4);  // k = 9
  EXPECT_EQ(supportHalfWidth(0.41, 0.1), 5);
  EXPECT_EQ(supportHalfWidth(0.05, 0.1), 1);
  EXPECT_THROW(supportHalfWidth(0.0, 0.1), ParameterError);
  EXPECT_THROW(supportHalfWidth(-1.0, 0.1), ParameterError);
  EXPECT_THROW(supportHalfWidth(20.0, 0.1), ParameterError);
}

TEST(SupportSums, EveryMethodEqualsDirectOnRandomSparseGrids) {
  for (std::uint64_t seed : {1, 2, 3}) {
    VoxelGrid grid(0.1);
    grid.build(sparseCloud(seed, 3000));
    for (double radius : {0.1, 0.25, 0.4}) {
      const SupportResult direct = run(grid, SupportMethod::Direct, radius);
      expectSameSums(run(grid, SupportMethod::Fast, radius), direct, "fast");
      expectSameSums(run(grid, SupportMethod::OptimizedScan, radius), direct, "optimized");
      for (auto axis : {ScanAxis::X, ScanAxis::Y, ScanAxis::Z}) {
        expectSameSums(run(grid, SupportMethod::DefaultScan, radius, axis), direct, "default");
      }
    }
  }
}

TEST(SupportSums, DirectMatchesABruteForceCubeOverPoints) {
  const PointCloud cloud = sparseCloud(4, 500);
  VoxelGrid grid(0.1);
  grid.build(cloud);
  const SupportResult direct = run(grid, SupportMethod::Direct, 0.2);
  for (std::size_t v = 0; v < grid.voxelCount(); v += 7) {
    FixedMoments expected;
    const VoxelKey& key = grid.key(v);
    for (std::size_t p = 0; p < cloud.size(); ++p) {
      const VoxelKey other = grid.keyOf(cloud.localPoint(p));
      if (std::abs(other.i - key.i) <= 2 && std::abs(other.j - key.j) <= 2 &&
          std::abs(other.k - key.k) <= 2) {
        expected.add(grid.quantize(cloud.localPoint(p)));
      }
    }
    ASSERT_EQ(direct.sums[v], expected) << "voxel " << v;
  }
}

TEST(SupportSums, ScanReadCountersFollowTwoDkSquared) {
  for (auto axis : {ScanAxis::X, ScanAxis::Y, ScanAxis::Z}) {
    const int a = static_cast<int>(axis);
    for (int d = 1; d <= 9; ++d) {  // k = 9 at r = 0.4: reuse pays while d < 4.5
      PointCloud cloud;
      cloud.resize(2);
      Eigen::Vector3d second(0.05, 0.05, 0.05);
      second[a] += 0.1 * d;
      cloud.setWorldPoint(0, {0.05, 0.05, 0.05});
      cloud.setWorldPoint(1, second);
      VoxelGrid grid(0.1);
      grid.build(cloud);
      const SupportResult scan = run(grid, SupportMethod::DefaultScan, 0.4, axis);
      const std::uint64_t k = 9;
      const std::uint64_t second2 =
          2 * static_cast<std::uint64_t>(d) < k ? 2 * d * k * k : k * k * k;
      EXPECT_EQ(scan.stats.reads, k * k * k + second2) << "axis " << a << " gap " << d;
      EXPECT_EQ(scan.stats.reused, 2 * static_cast<std::uint64_t>(d) < k ? 1U : 0U);
      expectSameSums(scan, run(grid, SupportMethod::Direct, 0.4), "two voxels");
      const SupportResult optimized = run(grid, SupportMethod::OptimizedScan, 0.4);
      EXPECT_EQ(optimized.stats.reads, scan.stats.reads) << "optimized, axis " << a << " gap " << d;
    }
  }
}

TEST(SupportSums, OptimizedScanReusesAlongTheClosestAxis) {
  // A vertical column of voxels: x-rows hold one voxel each, so only z reuse is possible.
  PointCloud cloud;
  cloud.resize(20);
  for (std::size_t p = 0; p < 20; ++p) {
    cloud.setWorldPoint(p, {0.05, 0.05, 0.05 + 0.1 * static_cast<double>(p)});
  }
  VoxelGrid grid(0.1);
  grid.build(cloud);
  const SupportResult optimized = run(grid, SupportMethod::OptimizedScan, 0.4);
  EXPECT_EQ(optimized.stats.reused, 19U);
  EXPECT_EQ(optimized.stats.reusedAlong[2], 19U);
  EXPECT_EQ(optimized.stats.gapHistogram[2][1], 19U);
  const SupportResult alongX = run(grid, SupportMethod::DefaultScan, 0.4, ScanAxis::X);
  EXPECT_EQ(alongX.stats.reused, 0U);
  expectSameSums(optimized, run(grid, SupportMethod::Direct, 0.4), "column");
}

TEST(SupportSums, SphericalDirectIsASubsetOfTheCube) {
  VoxelGrid grid(0.1);
  grid.build(sparseCloud(5, 2000));
  SupportParameters ball;
  ball.method = SupportMethod::Direct;
  ball.spherical = true;
  ball.radius = 0.3;
  SupportResult sphere;
  computeSupportSums(grid, ball, sphere);
  const SupportResult cube = run(grid, SupportMethod::Direct, 0.3);
  std::uint64_t fewer = 0;
  for (std::size_t v = 0; v < grid.voxelCount(); ++v) {
    ASSERT_LE(sphere.sums[v].n, cube.sums[v].n);
    fewer += sphere.sums[v].n < cube.sums[v].n ? 1 : 0;
  }
  EXPECT_GT(fewer, 0U);
  EXPECT_LT(sphere.stats.reads, cube.stats.reads);
  ball.method = SupportMethod::Fast;
  EXPECT_THROW(computeSupportSums(grid, ball, sphere), ParameterError);
}

TEST(SupportSums, DeterministicWithOneOrTwoThreads) {
  VoxelGrid grid(0.1);
  grid.build(sparseCloud(6, 20000));
  for (auto method : {SupportMethod::Fast, SupportMethod::Direct}) {
    const SupportResult one = run(grid, method, 0.3, ScanAxis::X, 1);
    const SupportResult two = run(grid, method, 0.3, ScanAxis::X, 2);
    expectSameSums(one, two, "threads");
    EXPECT_EQ(one.stats.reads, two.stats.reads);
  }
}

/// Random points in a box of the given size (metres), 0.1 m voxels.
PointCloud boxCloud(std::uint64_t seed, std::size_t count, double x, double y, double z) {
  test::Rng rng(seed);
  PointCloud cloud;
  cloud.resize(count);
  for (std::size_t p = 0; p < count; ++p) {
    cloud.setWorldPoint(p, {rng.uniform(0, x), rng.uniform(0, y), rng.uniform(0, z)});
  }
  return cloud;
}

TEST(SupportSums, FastBandsOfLayersEqualDirect) {
  // 80 z layers: with h = 3 the fast method cuts them into as many bands as threads (each at
  // least 4h layers), every band sweeping h halo layers either side.
  VoxelGrid grid(0.1);
  grid.build(boxCloud(9, 8000, 2.0, 2.0, 8.0));
  const SupportResult direct = run(grid, SupportMethod::Direct, 0.3);
  const SupportResult one = run(grid, SupportMethod::Fast, 0.3, ScanAxis::X, 1);
  expectSameSums(one, direct, "fast, one band");
  for (int threads : {2, 3, 6}) {
    const SupportResult banded = run(grid, SupportMethod::Fast, 0.3, ScanAxis::X, threads);
    expectSameSums(banded, direct, "fast, bands");
    EXPECT_EQ(banded.stats.reads, one.stats.reads) << threads << " threads";
  }
}

TEST(SupportSums, FastReusesItsRunningSumsAcrossGridsAndAfterACancel) {
  // The running sums are all zero after a complete sweep and are not cleared again; a sweep
  // cancelled halfway leaves them dirty, and the next run must clear them.
  VoxelGrid big(0.1);
  big.build(boxCloud(10, 150000, 10.0, 10.0, 1.0));  // one band of more than 65,536 voxels
  VoxelGrid small(0.1);
  small.build(sparseCloud(11, 3000));
  SupportParameters parameters;
  parameters.method = SupportMethod::Fast;
  parameters.radius = 0.2;
  parameters.threads = 1;
  SupportResult reused;
  computeSupportSums(big, parameters, reused);
  computeSupportSums(small, parameters, reused);
  expectSameSums(reused, run(small, SupportMethod::Direct, 0.2), "small after big");

  CancelToken token;
  bool cancelledMidway = false;
  TaskContext task(
      [&](double fraction, const std::string&) {
        if (fraction > 0.0 && fraction < 1.0 && !token.isCancelled()) {
          cancelledMidway = true;
          token.requestCancel();
        }
      },
      &token, std::chrono::milliseconds(0));
  EXPECT_THROW(computeSupportSums(big, parameters, reused, task), CancelledError);
  ASSERT_TRUE(cancelledMidway) << "the sweep never reported progress before it ended";
  computeSupportSums(big, parameters, reused);
  expectSameSums(reused, run(big, SupportMethod::Direct, 0.2), "big after a cancelled run");
}

TEST(SupportSums, IncrementallyBuiltGridsGiveTheSameSums) {
  const PointCloud cloud = sparseCloud(7, 3000);
  VoxelGrid batch(0.1);
  batch.build(cloud);
  VoxelGrid streamed(0.1);  // voxels in creation order, not sorted
  streamed.insertPoints(cloud.x().data(), cloud.y().data(), cloud.z().data(), cloud.size());
  const SupportResult a = run(batch, SupportMethod::Fast, 0.3);
  const SupportResult b = run(streamed, SupportMethod::Fast, 0.3);
  const SupportResult c = run(streamed, SupportMethod::DefaultScan, 0.3, ScanAxis::Y);
  for (std::size_t v = 0; v < batch.voxelCount(); ++v) {
    const auto w = streamed.find(batch.key(v));
    ASSERT_TRUE(w.has_value());
    ASSERT_EQ(b.sums[*w], a.sums[v]);
    ASSERT_EQ(c.sums[*w], a.sums[v]);
  }
}

TEST(SupportSums, OaklandBlockAllMethodsAgree) {
  const std::string path = test::sharedFile("oakland/oakland_part3_ap.xyz_label_conf");
  LIDARSCOPE_REQUIRE_SHARED(path);
  VoxelGrid grid(0.1);
  grid.build(io::readCloud(path).cloud);
  const SupportResult direct = run(grid, SupportMethod::Direct, 0.4, ScanAxis::X, 0);
  expectSameSums(run(grid, SupportMethod::Fast, 0.4, ScanAxis::X, 0), direct, "fast");
  expectSameSums(run(grid, SupportMethod::OptimizedScan, 0.4), direct, "optimized");
  for (auto axis : {ScanAxis::X, ScanAxis::Y, ScanAxis::Z}) {
    expectSameSums(run(grid, SupportMethod::DefaultScan, 0.4, axis), direct, "default");
  }
}

TEST(SupportSums, CancelledRunThrows) {
  VoxelGrid grid(0.1);
  grid.build(sparseCloud(8, 2000));
  CancelToken token;
  token.requestCancel();
  TaskContext task({}, &token);
  SupportResult result;
  for (auto method : {SupportMethod::Direct, SupportMethod::DefaultScan,
                      SupportMethod::OptimizedScan, SupportMethod::Fast}) {
    SupportParameters parameters;
    parameters.method = method;
    EXPECT_THROW(computeSupportSums(grid, parameters, result, task), CancelledError);
  }
}

}  // namespace
}  // namespace lidarscope::core
