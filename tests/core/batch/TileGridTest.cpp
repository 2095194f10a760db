// Tiles of a batch: each point in one core and in the halos within reach, the halo a run needs,
// sizes from a point budget, and the manifest's round trip and refusals.

#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "core/batch/TileGrid.h"
#include "core/batch/TileManifest.h"
#include "core/common/Error.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace lidarscope::core {
namespace {

TEST(TileGrid, EveryPointInOneCoreAndInTheHalosWithinReach) {
  const TileGrid grid(10.0, 2.0);
  test::Rng rng(3);
  for (int p = 0; p < 20000; ++p) {
    const double x = rng.uniform(-35.0, 35.0);
    const double y = rng.uniform(-35.0, 35.0);
    int cores = 0;
    int holders = 0;
    grid.forEachTileHolding(x, y, [&](const TileKey& tile, bool inCore) {
      double minX, minY, maxX, maxY;
      grid.coreOf(tile, minX, minY, maxX, maxY);
      const bool inside = x >= minX && x < maxX && y >= minY && y < maxY;
      EXPECT_EQ(inCore, inside) << x << ", " << y;
      // Within the halo of the core box on both axes.
      EXPECT_TRUE(x >= minX - 2.0 && x < maxX + 2.0 && y >= minY - 2.0 && y < maxY + 2.0);
      cores += inCore ? 1 : 0;
      ++holders;
    });
    EXPECT_EQ(cores, 1);
    // A point 1 m from a border is in its neighbour's halo too.
    const double toBorderX =
        std::min(x - std::floor(x / 10.0) * 10.0, std::ceil(x / 10.0) * 10.0 - x);
    if (toBorderX < 1.9) {
      EXPECT_GE(holders, 2);
    }
  }
  EXPECT_EQ(grid.tileOf(-0.001, 9.999).ix, -1);
  EXPECT_EQ(grid.tileOf(-0.001, 9.999).iy, 0);
  EXPECT_EQ((TileKey{-1, 3}).name(), "tile_-1_3");
  EXPECT_THROW(TileGrid(10.0, 10.0), ParameterError);
  EXPECT_THROW(TileGrid(0.0, 0.0), ParameterError);
  EXPECT_THROW(TileGrid(10.0, -1.0), ParameterError);
}

TEST(TileGrid, HaloAndSizeFollowTheRunAndTheBudget) {
  EXPECT_DOUBLE_EQ(tileHaloFor(0.4, 0.1), 0.6);
  EXPECT_DOUBLE_EQ(tileHaloFor(1.6, 0.1, 1.0, 2), 3.1);  // the column context's reach wins
  Bounds bounds;
  bounds.empty = false;
  bounds.min = {0, 0, 0};
  bounds.max = {100, 50, 10};
  // 5000 m^2, 1M points, 100k a tile: 10 tiles of 500 m^2, 22.4 m rounded up to 23.
  EXPECT_DOUBLE_EQ(TileGrid::sizeForPoints(bounds, 1'000'000, 100'000, 1.0), 23.0);
  EXPECT_DOUBLE_EQ(TileGrid::sizeForPoints(bounds, 1000, 100'000, 1.0), 71.0);  // one tile
}

TEST(TileGrid, AssignmentCountsEachPointOnceInACore) {
  PointCloud cloud = test::noisySquare(5000, 0.01, 4);  // the unit square
  TileGrid grid(1.0, 0.3);
  // Scale the square to 4 x 4 m.
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    cloud.x()[p] *= 4.0F;
    cloud.y()[p] *= 4.0F;
  }
  const std::vector<TileMembers> tiles = assignToTiles(cloud, grid);
  std::size_t cores = 0;
  std::map<std::uint32_t, int> seen;
  for (const TileMembers& tile : tiles) {
    ASSERT_EQ(tile.points.size(), tile.halo.size());
    cores += tile.corePoints;
    for (std::size_t i = 0; i < tile.points.size(); ++i) {
      if (tile.halo[i] == 0) {
        ++seen[tile.points[i]];
      }
    }
  }
  EXPECT_EQ(cores, cloud.size());
  EXPECT_EQ(seen.size(), cloud.size());
  EXPECT_GE(tiles.size(), 16U);
}

TEST(TileManifest, RoundTripAndBadFilesNameTheProblem) {
  const std::string dir = test::makeTempDir();
  TileManifest manifest;
  manifest.inputs = {{"a.las", 30, 0x0123456789abcdefULL}};
  manifest.origin = {500000.0, 4000000.0, 0.0};
  manifest.tileSize = 20.0;
  manifest.halo = 3.1;
  manifest.points = 30;
  manifest.tiles = {{{-1, 2}, "tile_-1_2.las", 40, 30, 0xfedcba9876543210ULL}};
  manifest.save(dir + "/manifest.json");
  const TileManifest loaded = TileManifest::load(dir + "/manifest.json");
  EXPECT_EQ(loaded.origin, manifest.origin);
  EXPECT_EQ(loaded.inputs.at(0).checksum, 0x0123456789abcdefULL);
  EXPECT_EQ(loaded.tiles.at(0).checksum, 0xfedcba9876543210ULL);
  EXPECT_EQ(loaded.tiles.at(0).key, (TileKey{-1, 2}));
  EXPECT_EQ(loaded.tiles.at(0).corePoints, 30U);
  manifest.points = 31;  // the tiles' cores do not add up
  manifest.save(dir + "/bad.json");
  try {
    TileManifest::load(dir + "/bad.json");
    ADD_FAILURE() << "loaded a manifest whose cores do not add up";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find("add up to 30"), std::string::npos) << error.what();
  }
  std::ofstream(dir + "/other.json") << "{\"format\": \"lidarscope-forest\", \"version\": 1}";
  EXPECT_THROW(TileManifest::load(dir + "/other.json"), IoError);
  std::ofstream(dir + "/garbage.json") << "garbage";
  try {
    TileManifest::load(dir + "/garbage.json");
    ADD_FAILURE() << "loaded garbage";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find("not a tile manifest"), std::string::npos)
        << error.what();
  }
  std::ofstream(dir + "/data.bin") << "abc";
  EXPECT_EQ(fileChecksum(dir + "/data.bin"), 0xe71fa2190541574bULL);  // FNV-1a 64 of "abc"
}

}  // namespace
}  // namespace lidarscope::core
