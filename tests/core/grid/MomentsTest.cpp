// Oracles of algorithms.md §1: voxel sufficient statistics.

#include <gtest/gtest.h>

#include "core/grid/FixedMoments.h"
#include "core/grid/Moments.h"
#include "core/grid/VoxelGrid.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

Moments accumulate(const std::vector<Eigen::Vector3d>& points) {
  Moments m;
  for (const auto& p : points) {
    m.add(p);
  }
  return m;
}

std::vector<Eigen::Vector3d> randomPoints(std::size_t count, std::uint64_t seed) {
  test::Rng rng(seed);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < count; ++i) {
    points.emplace_back(rng.normal(), rng.normal() * 0.5, rng.normal() * 0.1);
  }
  return points;
}

TEST(Moments, TwoPointsOnXGiveUnbiasedVarianceTwo) {
  const Moments m = accumulate({{-1, 0, 0}, {1, 0, 0}});
  const Eigen::Matrix3d c = m.covariance();
  EXPECT_DOUBLE_EQ(c(0, 0), 2.0);  // unbiased: ((-1)^2 + 1^2) / (2 - 1)
  EXPECT_DOUBLE_EQ(c(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(m.scatterPerPoint()(0, 0), 1.0);  // the biased normalisation
}

TEST(Moments, MergeEqualsAccumulatingTheUnion) {
  const auto a = randomPoints(200, 1);
  const auto b = randomPoints(300, 2);
  std::vector<Eigen::Vector3d> both = a;
  both.insert(both.end(), b.begin(), b.end());
  Moments merged = accumulate(a);
  merged += accumulate(b);
  const Moments whole = accumulate(both);
  EXPECT_EQ(merged.n, whole.n);
  EXPECT_TRUE(merged.s1.isApprox(whole.s1, 1e-12));
  EXPECT_TRUE(merged.s2.isApprox(whole.s2, 1e-12));
  EXPECT_TRUE(merged.covariance().isApprox(whole.covariance(), 1e-12));
}

TEST(Moments, SubtractUndoesMerge) {
  const Moments a = accumulate(randomPoints(50, 3));
  const Moments b = accumulate(randomPoints(70, 4));
  Moments m = a;
  m += b;
  m -= b;
  EXPECT_EQ(m.n, a.n);
  EXPECT_TRUE(m.s2.isApprox(a.s2, 1e-12));
}

TEST(Moments, ShiftMovesTheReferenceWithoutChangingCovariance) {
  const auto points = randomPoints(100, 5);
  const Eigen::Vector3d offset(3.0, -2.0, 0.5);
  std::vector<Eigen::Vector3d> moved;
  for (const auto& p : points) {
    moved.push_back(p + offset);
  }
  const Moments shifted = accumulate(points).shiftedBy(offset);
  const Moments direct = accumulate(moved);
  EXPECT_TRUE(shifted.s1.isApprox(direct.s1, 1e-12));
  EXPECT_TRUE(shifted.s2.isApprox(direct.s2, 1e-12));
  EXPECT_TRUE(shifted.covariance().isApprox(accumulate(points).covariance(), 1e-12));
}

// A 1 cm cluster translated by +1e6 m (UTM-sized coordinates) keeps its covariance to 1e-9
// relative through the whole pipeline: cloud origin, float local coordinates, voxel moments.
// The cluster sits on a 2^-12 m lattice so both copies are exactly representable; naive raw
// double sums would lose about 8 digits here.
TEST(Moments, UtmSizedTranslationKeepsCovariance) {
  test::Rng rng(6);
  std::vector<Eigen::Vector3d> cluster;
  for (int i = 0; i < 500; ++i) {
    const auto lattice = [&](double sigma) {
      return std::round(rng.normal() * sigma * 4096.0) / 4096.0;
    };
    cluster.emplace_back(0.3 + lattice(0.01), 0.2 + lattice(0.005), 0.1 + lattice(0.002));
  }
  const auto covarianceOf = [&](const Eigen::Vector3d& translation) {
    PointCloud cloud;
    cloud.resize(cluster.size());
    cloud.setOrigin(PointCloud::chooseOrigin(cluster[0] + translation));
    for (std::size_t i = 0; i < cluster.size(); ++i) {
      cloud.setWorldPoint(i, cluster[i] + translation);
    }
    VoxelGrid grid(1.0);  // one voxel, [0, 1) m on each axis, holds the whole cluster
    grid.build(cloud);
    EXPECT_EQ(grid.voxelCount(), 1U);
    return grid.covariance(0);
  };
  const Eigen::Matrix3d near = covarianceOf(Eigen::Vector3d::Zero());
  const Eigen::Matrix3d far = covarianceOf(Eigen::Vector3d(1e6, 1e6, 1e6));
  EXPECT_LE((far - near).norm() / near.norm(), 1e-9);

  // The naive alternative this guards against: raw sums of the translated coordinates.
  Moments naive;
  for (const auto& p : cluster) {
    naive.add(p + Eigen::Vector3d(1e6, 1e6, 1e6));
  }
  EXPECT_GT((naive.covariance() - near).norm() / near.norm(), 1e-6);
}

}  // namespace
}  // namespace lidarscope::core

namespace lidarscope::core {
namespace {

TEST(FixedMoments, WrapAroundSumsDecodeExactly) {
  // Grid-frame coordinates near 2^32 quanta overflow sums of squares; relative to a nearby
  // reference the true values come back bit for bit.
  test::Rng rng(7);
  FixedMoments far;
  FixedMoments near;
  const std::int64_t base = (std::int64_t{1} << 32) - 12345;
  for (int i = 0; i < 1000; ++i) {
    const std::array<std::int64_t, 3> local = {static_cast<std::int64_t>(rng.next() % 8192) - 4096,
                                               static_cast<std::int64_t>(rng.next() % 8192) - 4096,
                                               static_cast<std::int64_t>(rng.next() % 8192) - 4096};
    near.add(local);
    far.add({local[0] + base, local[1] - base, local[2] + 3 * base});
  }
  EXPECT_EQ(far.relativeTo({base, -base, 3 * base}), near);
  FixedMoments a = far;
  a -= near;  // subtracting a different frame's sums is meaningless but must still be a ring op
  a += near;
  EXPECT_EQ(a, far);
}

}  // namespace
}  // namespace lidarscope::core
