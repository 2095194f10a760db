// Oracles of algorithms.md §3 for the eigen features of a support region.

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/Error.h"
#include "core/features/EigenFeatures.h"
#include "core/features/FeatureFields.h"
#include "core/grid/Moments.h"
#include "core/pipeline/FeaturePipeline.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

EigenFeature featuresOf(const PointCloud& cloud) {
  Moments m;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    m.add(cloud.worldPoint(i));
  }
  return decompose(m.covariance());
}

float value(const EigenFeature& f, Feature feature) { return featureValue(f, feature); }

TEST(EigenFeatures, NoisySegmentIsLinear) {
  const double length = 2.0;
  const double sigma = 0.01;
  const EigenFeature f = featuresOf(test::noisySegment(20000, length, sigma, 61));
  EXPECT_NEAR(f.lambda[0], length * length / 12.0, 0.01);
  EXPECT_NEAR(f.lambda[1], sigma * sigma, 0.1 * sigma * sigma);
  EXPECT_NEAR(f.lambda[2], sigma * sigma, 0.1 * sigma * sigma);
  EXPECT_NEAR(std::fabs(f.e0.x()), 1.0, 1e-3);
  EXPECT_GT(value(f, Feature::SaliencyLinear), 10 * value(f, Feature::SaliencySurface));
  EXPECT_GT(value(f, Feature::SaliencyLinear), 10 * value(f, Feature::SaliencyScatter));
  EXPECT_GT(value(f, Feature::Linearity), 0.99F);
}

TEST(EigenFeatures, NoisySquareIsSurface) {
  const EigenFeature f = featuresOf(test::noisySquare(20000, 0.005, 62));
  EXPECT_NEAR(f.lambda[0], 1.0 / 12.0, 0.003);
  EXPECT_NEAR(f.lambda[1], 1.0 / 12.0, 0.003);
  EXPECT_NEAR(std::fabs(f.e2.z()), 1.0, 1e-4);
  EXPECT_GT(f.e2.z(), 0.0F) << "normals are oriented up";
  EXPECT_GT(value(f, Feature::SaliencySurface), 10 * value(f, Feature::SaliencyLinear));
  EXPECT_GT(value(f, Feature::SaliencySurface), 10 * value(f, Feature::SaliencyScatter));
  EXPECT_LT(value(f, Feature::Verticality), 1e-3F);
}

TEST(EigenFeatures, UniformBallIsScatterWithEntropyLn3) {
  const double radius = 0.5;
  const EigenFeature f = featuresOf(test::uniformBall(50000, radius, 63));
  for (float lambda : f.lambda) {
    EXPECT_NEAR(lambda, radius * radius / 5.0, 0.003);
  }
  EXPECT_GT(value(f, Feature::SaliencyScatter), value(f, Feature::SaliencyLinear));
  EXPECT_GT(value(f, Feature::SaliencyScatter), value(f, Feature::SaliencySurface));
  EXPECT_NEAR(value(f, Feature::Eigenentropy), std::log(3.0), 1e-3);
  EXPECT_NEAR(value(f, Feature::Omnivariance), 1.0 / 3.0, 1e-3);
}

TEST(EigenFeatures, DegenerateSupportsDoNotProduceNaN) {
  const EigenFeature zero = decompose(Eigen::Matrix3d::Zero());
  for (int f = 0; f < kFeatureCount; ++f) {
    EXPECT_TRUE(std::isfinite(featureValue(zero, static_cast<Feature>(f))))
        << featureName(static_cast<Feature>(f));
  }
}

TEST(EigenFeatures, AllValuesAtOnceEqualOneByOne) {
  const EigenFeature records[] = {featuresOf(test::noisySegment(2000, 2.0, 0.01, 64)),
                                  featuresOf(test::noisySquare(2000, 0.005, 65)),
                                  featuresOf(test::uniformBall(2000, 0.5, 66)),
                                  decompose(Eigen::Matrix3d::Zero())};
  for (const EigenFeature& f : records) {
    float all[kFeatureCount];
    featureValues(f, all);
    for (int i = 0; i < kFeatureCount; ++i) {
      EXPECT_EQ(all[i], featureValue(f, static_cast<Feature>(i)))
          << featureName(static_cast<Feature>(i));
    }
  }
}

TEST(FeatureFields, EveryPointGetsItsOwnVoxelsValuesWhateverTheOrder) {
  // Runs of points in one voxel reuse its values: the runs here change voxel at every length.
  std::vector<EigenFeature> features = {featuresOf(test::noisySegment(2000, 2.0, 0.01, 67)),
                                        featuresOf(test::noisySquare(2000, 0.005, 68)),
                                        EigenFeature{}};
  const std::vector<std::uint32_t> voxelOf = {0, 0, 1, 0, 2, 2, 1, 1, 1, 0};
  PointCloud cloud;
  cloud.resize(voxelOf.size());
  writeFeatureFields(cloud, features, &voxelOf, 2);
  for (int i = 0; i < kFeatureCount; ++i) {
    const auto feature = static_cast<Feature>(i);
    const float* column = cloud.field(std::string(featureName(feature))).data<float>();
    for (std::size_t p = 0; p < voxelOf.size(); ++p) {
      const EigenFeature& own = features[voxelOf[p]];
      if (own.valid) {
        EXPECT_EQ(column[p], featureValue(own, feature)) << featureName(feature) << " point " << p;
      } else {
        EXPECT_TRUE(std::isnan(column[p])) << featureName(feature) << " point " << p;
      }
    }
  }
}

TEST(FeaturePipeline, WallVoxelsGetHorizontalNormalsAndSparseOnesNone) {
  // A wall in the plane x = 0 (normal along x) plus one stray point far away.
  PointCloud cloud = test::noisySquare(20000, 0.002, 64);
  PointCloud wall;
  wall.resize(cloud.size() + 1);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = cloud.worldPoint(i);
    wall.setWorldPoint(i, {p.z(), p.x(), p.y()});
  }
  wall.setWorldPoint(cloud.size(), {10.0, 10.0, 10.0});
  AnalysisSettings settings;
  settings.supportRadius = 0.2;
  FeatureRun run;
  run.run(wall, settings);
  std::size_t valid = 0;
  for (std::size_t v = 0; v < run.grid().voxelCount(); ++v) {
    const EigenFeature& f = run.features()[v];
    if (!f.valid) {
      continue;
    }
    ++valid;
    EXPECT_GT(std::fabs(f.e2.x()), 0.99F);
    EXPECT_GT(featureValue(f, Feature::Verticality), 0.99F);
  }
  EXPECT_EQ(valid + 1, run.grid().voxelCount()) << "only the stray voxel lacks features";
  run.attachToPoints(wall);
  EXPECT_TRUE(std::isnan(wall.field("linearity").data<float>()[cloud.size()]));
  EXPECT_EQ(wall.field("support_points").data<std::uint32_t>()[cloud.size()], 1U);
  EXPECT_NEAR(std::fabs(wall.field("normal_x").data<float>()[0]), 1.0, 0.01);
}

TEST(FeaturePipeline, CoincidentPointsHaveUndefinedFeaturesNotRoundingNoise) {
  // 1,000 points at one spot (a sensor's repeated return) beside a real wall.
  PointCloud cloud = test::noisySquare(5000, 0.002, 66);
  const std::size_t wallPoints = cloud.size();
  cloud.resize(wallPoints + 1000);
  for (std::size_t i = wallPoints; i < cloud.size(); ++i) {
    cloud.setWorldPoint(i, {5.0, 5.0, 5.0});
  }
  AnalysisSettings settings;
  FeatureRun run;
  run.run(cloud, settings);
  run.attachToPoints(cloud);
  const std::size_t spot = cloud.size() - 1;
  EXPECT_EQ(cloud.field("support_points").data<std::uint32_t>()[spot], 1000U);
  for (const char* name : {"lambda0", "linearity", "anisotropy", "normal_x"}) {
    EXPECT_TRUE(std::isnan(cloud.field(name).data<float>()[spot])) << name;
  }
  EXPECT_FALSE(std::isnan(cloud.field("linearity").data<float>()[0]))
      << "the wall keeps its features";
  // One point a single quantum off is a shape again (the bound is far below it).
  cloud.setWorldPoint(spot, {5.0 + run.grid().quantum(), 5.0, 5.0});
  FeatureRun again;
  again.run(cloud, settings);
  again.attachToPoints(cloud);
  EXPECT_FALSE(std::isnan(cloud.field("lambda0").data<float>()[spot]));
}

TEST(FeaturePipeline, RerunWithAnotherRadiusKeepsTheGrid) {
  const PointCloud cloud = test::flatGround(5000, 3, 3, 0.01, 65);
  AnalysisSettings settings;
  FeatureRun run;
  run.run(cloud, settings);
  const auto voxels = run.grid().voxelCount();
  const auto firstSupport = run.features()[0].supportPoints;
  settings.supportRadius = 0.2;
  run.rerunSupport(settings);
  EXPECT_EQ(run.grid().voxelCount(), voxels);
  EXPECT_LT(run.features()[0].supportPoints, firstSupport);
  settings.voxelSize = 0.2;
  EXPECT_THROW(run.rerunSupport(settings), ParameterError);
}

TEST(FeaturePipeline, RejectsBadSettingsAndEmptyClouds) {
  FeatureRun run;
  AnalysisSettings settings;
  EXPECT_THROW(run.run(PointCloud(), settings), ParameterError);
  settings.minSupportPoints = 1;
  EXPECT_THROW(run.run(test::flatGround(10, 1, 1, 0, 1), settings), ParameterError);
}

}  // namespace
}  // namespace lidarscope::core
