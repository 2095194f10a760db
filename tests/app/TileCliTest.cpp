// Tiled batches as a user runs them: tile, classify or features on every tile, merge. Every
// point gets exactly what it gets in one whole-cloud run (but its voxel's index, a numbering of
// the grid it was computed in), at several tile sizes: features at any radius, the mixtures, and
// the bundled forest, whose component context reaches as far as a component does and is joined
// across tiles first (docs/algorithms.md, "Tiles"). A missing, foreign or halo-keeping tile
// output is refused, naming the tile.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/batch/TileManifest.h"
#include "core/cloud/CloudSubset.h"
#include "core/io/CloudIo.h"
#include "tests/app/CliRun.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace lidarscope {
namespace {

/// A street of 60 x 40 m: noisy ground, a facade along y = 30 m, poles every 12 m with a wire
/// between them 6 m up, and shrubs; about 200,000 points, written as LAS, `shift` metres from
/// (0, 0) on x and y (UTM-sized coordinates for a shift of 500 km). `blocks` x `blocks` such
/// streets side by side make a town whose facades run through every block on x.
std::string writeStreet(const std::string& dir, double shift = 0.0, int blocks = 1) {
  test::Rng rng(7);
  core::PointCloud cloud;
  cloud.setOrigin({shift, shift, 0.0});
  cloud.reserve(static_cast<std::size_t>(blocks * blocks) * 210000);
  const auto add = [&](double x, double y, double z) {
    cloud.resize(cloud.size() + 1);
    cloud.setWorldPoint(cloud.size() - 1, {x + shift, y + shift, z});
  };
  for (int bx = 0; bx < blocks; ++bx) {
    for (int by = 0; by < blocks; ++by) {
      const auto at = [&](double x, double y, double z) { add(x + 60.0 * bx, y + 40.0 * by, z); };
      for (int p = 0; p < 120000; ++p) {
        at(rng.uniform(0.0, 60.0), rng.uniform(0.0, 40.0), 0.02 * rng.normal());
      }
      for (int p = 0; p < 40000; ++p) {
        at(rng.uniform(0.0, 60.0), 30.0 + 0.02 * rng.normal(), rng.uniform(0.0, 8.0));
      }
      for (int pole = 0; pole < 5; ++pole) {
        const double x = 6.0 + 12.0 * pole;
        for (int p = 0; p < 3000; ++p) {
          const double angle = rng.uniform(0.0, 2.0 * M_PI);
          at(x + 0.15 * std::cos(angle), 10.0 + 0.15 * std::sin(angle), rng.uniform(0.0, 6.5));
        }
      }
      for (int p = 0; p < 8000; ++p) {
        at(rng.uniform(6.0, 54.0), 10.0 + 0.01 * rng.normal(), 6.0 + 0.01 * rng.normal());
      }
      for (int shrub = 0; shrub < 12; ++shrub) {
        const double x = rng.uniform(2.0, 58.0);
        const double y = rng.uniform(15.0, 28.0);
        for (int p = 0; p < 1500; ++p) {
          at(x + rng.uniform(-1.0, 1.0), y + rng.uniform(-1.0, 1.0), rng.uniform(0.0, 1.8));
        }
      }
    }
  }
  const std::string path = dir + "/street" + std::to_string(static_cast<long>(shift)) + "_" +
                           std::to_string(blocks) + ".las";
  core::io::writeCloud(path, cloud);
  return path;
}

std::string mixturesModel() {
  return std::string(LIDARSCOPE_SOURCE_DIR) + "/resources/models/oakland_geometric.json";
}

/// The cloud at `path` without its voxel index (a numbering of the grid, not a result).
core::PointCloud resultsOf(const std::string& path) {
  core::PointCloud cloud = core::io::readCloud(path).cloud;
  cloud.removeField("voxel");
  return cloud;
}

/// tile -> COMMAND on every tile -> merge, returning the merged cloud's path. `joinComponents`:
/// COMMAND --component-parts on every tile and join-components first, as the batch driver does for
/// a classifier that reads the component context.
std::string runTiled(const std::string& input, const std::string& dir, int tileSize,
                     const std::string& command, bool joinComponents = false) {
  const std::string tiles = dir + "/tiles" + std::to_string(tileSize);
  const std::string outputs = dir + "/outputs" + std::to_string(tileSize);
  const CliRun tile =
      runCli("tile " + input + " --out " + tiles + " --tile-size " + std::to_string(tileSize));
  EXPECT_EQ(tile.exitCode, 0) << tile.err;
  std::filesystem::create_directories(outputs);
  const core::TileManifest manifest = core::TileManifest::load(tiles + "/manifest.json");
  EXPECT_GT(manifest.tiles.size(), 3U);
  // Every tile in the whole cloud's local frame: the same float coordinates.
  char origin[128];
  std::snprintf(origin, sizeof(origin), " --frame-origin %.17g,%.17g,%.17g", manifest.origin.x(),
                manifest.origin.y(), manifest.origin.z());
  std::string joined;
  if (joinComponents) {
    const std::string parts = dir + "/parts" + std::to_string(tileSize);
    std::filesystem::create_directories(parts);
    for (const core::TileEntry& entry : manifest.tiles) {
      const CliRun run =
          runCli(command + origin + " " + tiles + "/" + entry.file + " --manifest " + tiles +
                 "/manifest.json --component-parts " + parts + "/" + entry.key.name() + ".parts");
      EXPECT_EQ(run.exitCode, 0) << entry.file << ": " << run.err;
    }
    joined = dir + "/joined" + std::to_string(tileSize);
    const CliRun join =
        runCli("join-components " + tiles + "/manifest.json --parts " + parts + " --out " + joined);
    EXPECT_EQ(join.exitCode, 0) << join.err;
  }
  for (const core::TileEntry& entry : manifest.tiles) {
    EXPECT_EQ(core::fileChecksum(tiles + "/" + entry.file), entry.checksum);
    const std::string joinedFile =
        joined.empty() ? ""
                       : " --joined-components " + joined + "/" + entry.key.name() + ".components";
    const CliRun run = runCli(command + origin + joinedFile + " " + tiles + "/" + entry.file + " " +
                              outputs + "/" + entry.key.name() + ".las");
    EXPECT_EQ(run.exitCode, 0) << entry.file << ": " << run.err;
  }
  const std::string merged = dir + "/merged" + std::to_string(tileSize) + ".las";
  const CliRun merge =
      runCli("merge " + tiles + "/manifest.json --outputs " + outputs + " --out " + merged);
  EXPECT_EQ(merge.exitCode, 0) << merge.err;
  return merged;
}

void expectTiledEqualsWhole(const std::string& input, const std::string& dir,
                            const std::vector<int>& tileSizes, const std::string& command,
                            bool joinComponents = false) {
  const std::string whole = dir + "/whole.las";
  const CliRun run = runCli(command + " " + input + " " + whole);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const core::PointCloud expected = resultsOf(whole);
  for (const int size : tileSizes) {
    const core::PointCloud tiled = resultsOf(runTiled(input, dir, size, command, joinComponents));
    ASSERT_EQ(tiled.size(), expected.size()) << size << " m tiles";
    EXPECT_TRUE(tiled.sameContent(expected)) << command << ", " << size << " m tiles";
  }
}

TEST(TiledBatch, ClassesAndFeaturesOfEveryPointEqualTheWholeCloudRunsOnAStreet) {
  const std::string dir = test::makeTempDir();
  const std::string street = writeStreet(dir);
  expectTiledEqualsWhole(street, dir, {13, 25}, "classify --model " + mixturesModel());
  expectTiledEqualsWhole(street, dir, {17}, "features --radius 0.8");
  expectTiledEqualsWhole(street, dir, {13}, "features --radius 1.6 --voxel 0.2");
}

TEST(TiledBatch, TheBundledForestsClassesEqualTheWholeRunsWithComponentsJoinedAcrossTiles) {
  const std::string dir = test::makeTempDir();
  const std::string street = writeStreet(dir);
  expectTiledEqualsWhole(street, dir, {13, 25}, "classify", true);
  // Without the join a tile sees only its part of the facade and the wire: refused.
  const std::string tiles = dir + "/tiles13";
  const core::TileManifest manifest = core::TileManifest::load(tiles + "/manifest.json");
  const CliRun alone =
      runCli("classify " + tiles + "/" + manifest.tiles[0].file + " " + dir + "/alone.las");
  EXPECT_NE(alone.exitCode, 0);
  EXPECT_NE(alone.err.find("join-components"), std::string::npos) << alone.err;
  // Another tile's joined components, or a tile's parts missing from the join: named.
  const CliRun foreign =
      runCli("classify " + tiles + "/" + manifest.tiles[0].file + " --joined-components " + dir +
             "/joined13/" + manifest.tiles[1].key.name() + ".components " + dir + "/f.las");
  EXPECT_NE(foreign.err.find(manifest.tiles[1].key.name()), std::string::npos) << foreign.err;
  std::filesystem::remove(dir + "/parts13/" + manifest.tiles[2].key.name() + ".parts");
  const CliRun missing = runCli("join-components " + tiles + "/manifest.json --parts " + dir +
                                "/parts13 --out " + dir + "/j2");
  EXPECT_NE(missing.err.find(manifest.tiles[2].key.name()), std::string::npos) << missing.err;
}

TEST(TiledBatch, EveryPointOfAFiveMillionPointTownEqualsTheWholeRunAtTwoTileSizes) {
  const std::string dir = test::makeTempDir();
  const std::string town = writeStreet(dir, 0.0, 5);  // 300 x 200 m, 5.2M points
  ASSERT_GT(core::io::readCloud(town).cloud.size(), 5'000'000U);
  // The results a user keeps: class, confidence and features at the analysis radius.
  const std::string fields =
      " --fields class,confidence,linearity,planarity,scattering,verticality,"
      "support_points";
  expectTiledEqualsWhole(town, dir, {47, 90}, "classify" + fields, true);
  expectTiledEqualsWhole(town, dir, {90}, "classify --model " + mixturesModel() + fields);
}

TEST(TiledBatch, UtmCoordinatesTileExactlyInTheManifestsFrame) {
  const std::string dir = test::makeTempDir();
  const std::string street = writeStreet(dir, 500000.0);
  ASSERT_GT(core::io::readCloud(street).cloud.origin().x(), 499000.0);
  expectTiledEqualsWhole(street, dir, {13}, "classify --model " + mixturesModel());
}

TEST(TiledBatch, TheBundledForestsClassesEqualTheWholeRunOnOaklandAl) {
  const std::string block = test::sharedFile("oakland/oakland_part3_al.xyz_label_conf");
  LIDARSCOPE_REQUIRE_SHARED(block);
  const std::string dir = test::makeTempDir();
  ASSERT_EQ(runCli("convert " + block + " " + dir + "/al.las").exitCode, 0);
  expectTiledEqualsWhole(dir + "/al.las", dir, {13}, "classify", true);
}

TEST(TiledBatch, ClassesOfEveryPointEqualTheWholeCloudRunOnOaklandAn) {
  const std::string block = test::sharedFile("oakland/oakland_part3_an.xyz_label_conf");
  LIDARSCOPE_REQUIRE_SHARED(block);
  const std::string dir = test::makeTempDir();
  ASSERT_EQ(runCli("convert " + block + " " + dir + "/an.las").exitCode, 0);
  expectTiledEqualsWhole(dir + "/an.las", dir, {8, 20}, "classify --model " + mixturesModel());
  expectTiledEqualsWhole(dir + "/an.las", dir, {8}, "classify", true);
}

TEST(TiledBatch, SeveralInputsTileAsTheirConcatenationOneInputInMemoryAtATime) {
  const std::string dir = test::makeTempDir();
  const std::string street = writeStreet(dir);
  const core::PointCloud cloud = core::io::readCloud(street).cloud;
  // Three files of one survey whose points mix in space (ground, facade, poles and shrubs).
  std::string inputs;
  for (std::size_t part = 0; part < 3; ++part) {
    std::vector<std::uint32_t> points;
    for (std::size_t p = part * cloud.size() / 3; p < (part + 1) * cloud.size() / 3; ++p) {
      points.push_back(static_cast<std::uint32_t>(p));
    }
    const std::string path = dir + "/part" + std::to_string(part) + ".las";
    core::io::writeCloud(path, core::gatherPoints(cloud, points));
    inputs += " " + path;
  }
  for (const std::string size : {"--tile-size 13", "--tile-points 40000"}) {
    ASSERT_EQ(runCli("tile " + street + " --out " + dir + "/one " + size).exitCode, 0);
    const CliRun three = runCli("tile" + inputs + " --out " + dir + "/three " + size);
    ASSERT_EQ(three.exitCode, 0) << three.err;
    const core::TileManifest one = core::TileManifest::load(dir + "/one/manifest.json");
    const core::TileManifest many = core::TileManifest::load(dir + "/three/manifest.json");
    EXPECT_EQ(many.inputs.size(), 3U);
    EXPECT_EQ(many.points, one.points);
    ASSERT_EQ(many.tiles.size(), one.tiles.size()) << size;
    for (std::size_t t = 0; t < one.tiles.size(); ++t) {
      EXPECT_EQ(many.tiles[t].key, one.tiles[t].key);
      EXPECT_EQ(many.tiles[t].corePoints, one.tiles[t].corePoints);
      const core::PointCloud a = core::io::readCloud(dir + "/one/" + one.tiles[t].file).cloud;
      const core::PointCloud b = core::io::readCloud(dir + "/three/" + many.tiles[t].file).cloud;
      EXPECT_TRUE(a.sameContent(b)) << one.tiles[t].file << ", " << size;
    }
    EXPECT_FALSE(std::filesystem::exists(dir + "/three/.tile-spool")) << "the spool is cleared";
  }
}

TEST(TiledBatch, MergeNamesAMissingForeignOrHaloKeepingTile) {
  const std::string dir = test::makeTempDir();
  const std::string street = writeStreet(dir);
  ASSERT_EQ(runCli("tile " + street + " --out " + dir + "/tiles --tile-size 20").exitCode, 0);
  const core::TileManifest manifest = core::TileManifest::load(dir + "/tiles/manifest.json");
  std::filesystem::create_directories(dir + "/out");
  for (const core::TileEntry& entry : manifest.tiles) {
    ASSERT_EQ(runCli("classify --model " + mixturesModel() + " " + dir + "/tiles/" + entry.file +
                     " " + dir + "/out/" + entry.key.name() + ".las")
                  .exitCode,
              0);
  }
  const std::string merge = "merge " + dir + "/tiles/manifest.json --outputs " + dir + "/out";
  EXPECT_EQ(runCli(merge).exitCode, 0) << "checked, kept as tiles";
  const core::TileEntry& first = manifest.tiles.front();
  const std::string output = dir + "/out/" + first.key.name() + ".las";
  // A tile's own input (core and halo) in place of its output.
  std::filesystem::copy_file(dir + "/tiles/" + first.file, output,
                             std::filesystem::copy_options::overwrite_existing);
  CliRun run = runCli(merge + " --out " + dir + "/m.las");
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find(first.key.name()), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("core has"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/m.las"));
  std::filesystem::remove(output);
  run = runCli(merge + " --out " + dir + "/m.las");
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find("no output of this tile"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(first.key.name()), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/m.las"));
  // A cloud that is not a tile's output at all.
  ASSERT_EQ(runCli("convert " + street + " " + output).exitCode, 0);
  run = runCli(merge);
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find(first.key.name()), std::string::npos) << run.err;
  // Tiling refuses a size that cuts through voxels and cells, and a tile as input.
  EXPECT_NE(runCli("tile " + street + " --out " + dir + "/t2 --tile-size 12.5").err.find("whole"),
            std::string::npos);
  EXPECT_NE(runCli("tile " + dir + "/tiles/" + first.file + " --out " + dir + "/t3")
                .err.find("a tile already"),
            std::string::npos);
}

}  // namespace
}  // namespace lidarscope
