// The synthetic surfaces lie where they claim with the normals they claim, their density falls
// as asked, and the normal error measure counts what it should.

#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/NormalError.h"
#include "core/analysis/SyntheticSurfaces.h"
#include "core/common/Error.h"

namespace lidarscope::core {
namespace {

Eigen::Vector3d trueNormal(const PointCloud& cloud, std::size_t i) {
  return {cloud.field("normal_x").valueAsDouble(i), cloud.field("normal_y").valueAsDouble(i),
          cloud.field("normal_z").valueAsDouble(i)};
}

TEST(SyntheticSurfaces, PointsLieOnTheShapeWithUnitNormals) {
  for (SyntheticShape shape : allSyntheticShapes()) {
    SyntheticOptions options;
    options.shape = shape;
    options.points = 2000;
    const PointCloud cloud = makeSyntheticSurface(options);
    ASSERT_EQ(cloud.size(), 2000U);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3d p = cloud.localPoint(i).cast<double>();
      const Eigen::Vector3d n = trueNormal(cloud, i);
      ASSERT_NEAR(n.norm(), 1.0, 1e-6);
      switch (shape) {
        case SyntheticShape::Plane:
          ASSERT_EQ(p.z(), 0.0);
          break;
        case SyntheticShape::Sphere:
          ASSERT_NEAR(p.norm(), 1.0, 1e-6);
          ASSERT_GT(n.dot(p), 0.999);
          break;
        case SyntheticShape::Cylinder:
          ASSERT_NEAR(std::hypot(p.y(), p.z()), 0.5, 1e-6);
          break;
        case SyntheticShape::Crease: {
          // On the face's plane through the ridge (0, y, 2 tan 30).
          const Eigen::Vector3d ridge(0.0, p.y(), 2.0 * std::tan(M_PI / 6.0));
          ASSERT_NEAR((p - ridge).dot(n), 0.0, 1e-5);
          break;
        }
        case SyntheticShape::Junction:
          ASSERT_NEAR(p.dot(n), 0.0, 1e-6);
          break;
      }
    }
  }
}

TEST(SyntheticSurfaces, DensityFallsByTheRatioAndSeedsRepeat) {
  SyntheticOptions options;
  options.points = 40000;
  options.densityRatio = 30.0;
  const PointCloud cloud = makeSyntheticSurface(options);
  // Plane x in [-2, 2]: density exp(-ln 30 (x + 2) / 4); first and last quarter strips.
  std::size_t low = 0;
  std::size_t high = 0;
  for (float x : cloud.x()) {
    low += x < -1.9F ? 1 : 0;
    high += x > 1.9F ? 1 : 0;
  }
  const double expected = std::exp(std::log(30.0) * 3.8 / 4.0);  // strip centres 3.8 m apart
  EXPECT_NEAR(static_cast<double>(low) / static_cast<double>(high), expected, 0.3 * expected);
  EXPECT_TRUE(makeSyntheticSurface(options).sameContent(cloud));
  options.seed = 2;
  EXPECT_FALSE(makeSyntheticSurface(options).sameContent(cloud));
  options.densityRatio = 0.5;
  EXPECT_THROW(makeSyntheticSurface(options), ParameterError);
}

TEST(NormalError, UnorientedAnglesAndMissingCountAsNinety) {
  SyntheticOptions options;
  options.points = 4;
  const PointCloud plane = makeSyntheticSurface(options);
  std::vector<EigenFeature> estimates(4);
  for (auto& f : estimates) {
    f.valid = true;
  }
  estimates[0].e2 = Eigen::Vector3f(0, 0, 1);
  estimates[1].e2 = Eigen::Vector3f(0, 0, -1);                           // flipped: 0
  estimates[2].e2 = Eigen::Vector3f(std::sin(0.1F), 0, std::cos(0.1F));  // 0.1 rad
  estimates[3].valid = false;                                            // 90
  const std::vector<double> angles = normalAngles(plane, estimates);
  EXPECT_NEAR(angles[0], 0.0, 1e-9);
  EXPECT_NEAR(angles[1], 0.0, 1e-9);
  EXPECT_NEAR(angles[2], 0.1 * 180.0 / M_PI, 1e-4);
  EXPECT_EQ(angles[3], 90.0);
  const NormalErrorSummary summary = normalError(plane, estimates);
  EXPECT_EQ(summary.missing, 1U);
  EXPECT_NEAR(summary.meanDegrees, (0.1 * 180.0 / M_PI + 90.0) / 4.0, 1e-4);
  PointCloud bare;
  bare.resize(4);
  EXPECT_THROW(normalError(bare, estimates), ParameterError);
}

}  // namespace
}  // namespace lidarscope::core
