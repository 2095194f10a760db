// FeatureRun's tiled mode gives every voxel exactly the features and number of a whole-grid run,
// for any tile size, and the same exported file.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "core/common/Error.h"
#include "core/io/CloudIo.h"
#include "core/pipeline/FeaturePipeline.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace lidarscope::core {
namespace {

bool sameFeature(const EigenFeature& a, const EigenFeature& b) {
  return std::memcmp(a.lambda, b.lambda, sizeof(a.lambda)) == 0 && a.e0 == b.e0 && a.e2 == b.e2 &&
         a.mean == b.mean && a.supportPoints == b.supportPoints && a.valid == b.valid;
}

/// The tiled run of `cloud` at about `pointsPerTile` points per tile equals the whole-grid run.
void expectTiledEqualsWhole(const PointCloud& cloud, const AnalysisSettings& settings,
                            std::size_t pointsPerTile) {
  FeatureRun whole;
  whole.run(cloud, settings);
  FeatureRun tiled;
  tiled.setTiling(pointsPerTile);
  tiled.run(cloud, settings);
  ASSERT_FALSE(tiled.grid().hasMoments()) << "the cloud must be big enough to be tiled";
  ASSERT_EQ(tiled.grid().voxelCount(), whole.grid().voxelCount());
  ASSERT_EQ(tiled.grid().pointVoxel(), whole.grid().pointVoxel());
  ASSERT_EQ(tiled.grid().keys(), whole.grid().keys());
  std::size_t valid = 0;
  for (std::size_t v = 0; v < whole.features().size(); ++v) {
    ASSERT_TRUE(sameFeature(tiled.features()[v], whole.features()[v]))
        << "voxel " << v << " of " << whole.features().size() << ", " << pointsPerTile
        << " points per tile, radius " << settings.supportRadius;
    valid += whole.features()[v].valid ? 1 : 0;
  }
  EXPECT_GT(valid, whole.features().size() / 2);
  EXPECT_EQ(tiled.support().stats.voxels, whole.support().stats.voxels);
}

TEST(TiledRun, OaklandFeaturesEqualTheWholeGridsAtEveryTileSize) {
  const std::string block = test::sharedFile("oakland/oakland_part3_am.xyz_label_conf");
  LIDARSCOPE_REQUIRE_SHARED(block);
  const PointCloud cloud = io::readCloud(block).cloud;
  AnalysisSettings settings;
  for (const std::size_t perTile : {std::size_t{4000}, std::size_t{30000}, cloud.size() / 3}) {
    expectTiledEqualsWhole(cloud, settings, perTile);
  }
  settings.supportRadius = 0.8;  // a halo of 8 voxels
  settings.method = SupportMethod::OptimizedScan;
  expectTiledEqualsWhole(cloud, settings, 30000);
}

TEST(TiledRun, FurtherRadiiEqualTheWholeGridsAtEachRadius) {
  // A forest's radii around the first (smaller and larger: the halo is the largest's).
  const std::string block = test::sharedFile("oakland/oakland_part3_am.xyz_label_conf");
  LIDARSCOPE_REQUIRE_SHARED(block);
  const PointCloud cloud = io::readCloud(block).cloud;
  AnalysisSettings settings;
  const std::vector<double> further = {0.2, 1.6, 0.8};
  FeatureRun whole;
  whole.setFurtherRadii(further);
  whole.run(cloud, settings);
  for (const std::size_t perTile : {std::size_t{9000}, std::size_t{40000}}) {
    FeatureRun tiled;
    tiled.setTiling(perTile);
    tiled.setBufferPolicy(BufferPolicy::Release);
    tiled.setFurtherRadii(further);
    tiled.run(cloud, settings);
    ASSERT_FALSE(tiled.grid().hasMoments()) << "the cloud must be big enough to be tiled";
    for (std::size_t v = 0; v < whole.features().size(); ++v) {
      ASSERT_TRUE(sameFeature(tiled.features()[v], whole.features()[v])) << "voxel " << v;
    }
    for (std::size_t k = 0; k < further.size(); ++k) {
      // The whole grid's further radius is the run at that radius alone.
      AnalysisSettings alone = settings;
      alone.supportRadius = further[k];
      FeatureRun single;
      single.run(cloud, alone);
      const std::vector<EigenFeature>& atRadius = *tiled.furtherFeatures(k);
      ASSERT_EQ(atRadius.size(), single.features().size());
      std::size_t valid = 0;
      for (std::size_t v = 0; v < atRadius.size(); ++v) {
        ASSERT_TRUE(sameFeature((*whole.furtherFeatures(k))[v], single.features()[v]))
            << "voxel " << v << ", radius " << further[k];
        ASSERT_TRUE(sameFeature(atRadius[v], single.features()[v]))
            << "voxel " << v << ", radius " << further[k] << ", " << perTile << " points a tile";
        valid += atRadius[v].valid ? 1 : 0;
      }
      EXPECT_GT(valid, atRadius.size() / 2) << further[k];
    }
  }
  // A new support on the same grid drops them (they are of the old settings), and so does
  // setting other radii, until the next run.
  ASSERT_NE(whole.furtherFeatures(0), nullptr);
  AnalysisSettings fewer = settings;
  fewer.minSupportPoints = 8;
  whole.rerunSupport(fewer);
  EXPECT_EQ(whole.furtherFeatures(0), nullptr);
  whole.run(cloud, settings);
  ASSERT_NE(whole.furtherFeatures(0), nullptr);
  whole.setFurtherRadii({0.4});
  EXPECT_EQ(whole.furtherFeatures(0), nullptr);
}

TEST(TiledRun, NegativeCoordinatesTileAsThePositiveOnes) {
  // A ball around the origin: voxel columns on both sides of zero.
  PointCloud cloud = test::uniformBall(60000, 3.0, 7);
  AnalysisSettings settings;
  settings.supportRadius = 0.3;
  expectTiledEqualsWhole(cloud, settings, 2000);
}

TEST(TiledRun, TheExportIsTheWholeGridsByteForByte) {
  const std::string block = test::sharedFile("oakland/oakland_part3_an.xyz_label_conf");
  LIDARSCOPE_REQUIRE_SHARED(block);
  const PointCloud input = io::readCloud(block).cloud;
  const std::string dir = test::makeTempDir();
  for (const std::size_t perTile : {0, 25000}) {
    FeatureRun run;
    run.setTiling(perTile);
    run.setBufferPolicy(BufferPolicy::Release);
    run.run(input, AnalysisSettings{});
    PointCloud out = input;
    run.attachToPoints(out, FieldStorage::Computed);
    io::writeCloud(dir + "/tiles" + std::to_string(perTile) + ".las", out);
  }
  EXPECT_EQ(test::readFileBytes(dir + "/tiles0.las"), test::readFileBytes(dir + "/tiles25000.las"));
  std::filesystem::remove_all(dir);
}

TEST(TiledRun, ANewRadiusOnATiledRunNeedsAFullRun) {
  PointCloud cloud = test::uniformBall(20000, 2.0, 9);
  FeatureRun run;
  run.setTiling(1000);
  run.run(cloud, AnalysisSettings{});
  AnalysisSettings wider;
  wider.supportRadius = 0.8;
  EXPECT_THROW(run.rerunSupport(wider), ParameterError);
  run.run(cloud, wider);  // a full run works
  EXPECT_EQ(run.settings().supportRadius, 0.8);
}

}  // namespace
}  // namespace lidarscope::core
