// The k-d tree wrapper against brute force, and the cube-vs-ball comparison on known geometry.

#include <gtest/gtest.h>

#include <algorithm>

#include "core/analysis/CubeVsSphere.h"
#include "core/index/PointIndex.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

std::vector<std::uint32_t> bruteForceBall(const PointCloud& cloud, const Eigen::Vector3f& q,
                                          float r) {
  std::vector<std::uint32_t> inside;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if ((cloud.localPoint(i) - q).squaredNorm() <= r * r) {
      inside.push_back(static_cast<std::uint32_t>(i));
    }
  }
  return inside;
}

TEST(PointIndex, RadiusSearchEqualsBruteForce) {
  const PointCloud cloud = test::uniformBall(5000, 1.0, 71);
  const PointIndex index(cloud);
  std::vector<std::uint32_t> found;
  for (std::size_t p = 0; p < cloud.size(); p += 97) {
    for (float r : {0.05F, 0.2F, 0.6F}) {
      index.radius(cloud.localPoint(p), r, found);
      std::sort(found.begin(), found.end());
      EXPECT_EQ(found, bruteForceBall(cloud, cloud.localPoint(p), r))
          << "point " << p << " r " << r;
    }
  }
}

TEST(PointIndex, NearestAreTheKClosest) {
  const PointCloud cloud = test::uniformBall(3000, 1.0, 72);
  const PointIndex index(cloud);
  std::vector<std::uint32_t> found;
  const Eigen::Vector3f query(0.1F, -0.2F, 0.3F);
  index.nearest(query, 20, found);
  ASSERT_EQ(found.size(), 20U);
  std::vector<float> distances;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    distances.push_back((cloud.localPoint(i) - query).squaredNorm());
  }
  std::nth_element(distances.begin(), distances.begin() + 19, distances.end());
  const float twentieth = distances[19];
  for (std::uint32_t i : found) {
    EXPECT_LE((cloud.localPoint(i) - query).squaredNorm(), twentieth);
  }
  index.nearest(query, 10000, found);
  EXPECT_EQ(found.size(), cloud.size()) << "k above the cloud size returns every point";
}

TEST(CubeVsSphere, DominantSaliencyReadsTheEigenvalues) {
  const float scatter[3] = {1.0F, 0.9F, 0.8F};
  const float linear[3] = {1.0F, 0.01F, 0.01F};
  const float surface[3] = {1.0F, 0.9F, 0.01F};
  EXPECT_EQ(dominantSaliency(scatter), 0);
  EXPECT_EQ(dominantSaliency(linear), 1);
  EXPECT_EQ(dominantSaliency(surface), 2);
}

TEST(CubeVsSphere, FlatGroundAgreesOnNormalAndClass) {
  const PointCloud ground = test::flatGround(40000, 10.0, 10.0, 0.005, 73);
  AnalysisSettings settings;
  settings.voxelSize = 0.1;
  settings.supportRadius = 0.3;
  FeatureRun run;
  run.run(ground, settings);
  const CubeVsSphereReport report = compareCubeWithSphere(ground, run, 7);
  EXPECT_GT(report.sampled, 5000U);
  EXPECT_GT(report.cubeToBallPoints, 1.0)
      << "the cube (half-width 0.35 m) holds more than the 0.3 m ball";
  EXPECT_LT(report.normalAngleDegrees.median, 2.0);
  // Only near the border, where ball and cube see different half-discs, may they disagree.
  EXPECT_GT(report.saliencyAgreement, 0.97);
  EXPECT_LT(report.eigenvalueDifference[2].p90, 0.01) << "both see a thin plane";
}

}  // namespace
}  // namespace lidarscope::core
