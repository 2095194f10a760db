// The component context of a tiled batch: tiles' border parts joined over every tile give each
// core point exactly the component shape of the whole-cloud run, whatever the tile size, for
// components that cross several tiles (a facade, a wire span); without the join they do not.
// Parts and joined files round-trip, and a foreign, truncated or mismatched one is refused.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/batch/ComponentJoin.h"
#include "core/cloud/CloudSubset.h"
#include "core/common/Error.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace lidarscope::core {
namespace {

constexpr double kVoxel = 0.1;

/// Ground 40 x 30 m, a facade along y = 22 m, poles every 9 m joined by a wire 5 m up, shrubs.
PointCloud streetScene() {
  test::Rng rng(11);
  PointCloud cloud;
  const auto add = [&](double x, double y, double z) {
    cloud.resize(cloud.size() + 1);
    cloud.setWorldPoint(cloud.size() - 1, {x, y, z});
  };
  for (int p = 0; p < 30000; ++p) {
    add(rng.uniform(0.0, 40.0), rng.uniform(0.0, 30.0), 0.02 * rng.normal());
  }
  for (int p = 0; p < 15000; ++p) {
    add(rng.uniform(0.0, 40.0), 22.0 + 0.02 * rng.normal(), rng.uniform(0.0, 7.0));
  }
  for (int pole = 0; pole < 4; ++pole) {
    for (int p = 0; p < 1200; ++p) {
      const double angle = rng.uniform(0.0, 2.0 * M_PI);
      add(5.0 + 9.0 * pole + 0.15 * std::cos(angle), 8.0 + 0.15 * std::sin(angle),
          rng.uniform(0.0, 5.5));
    }
  }
  for (int p = 0; p < 4000; ++p) {
    add(rng.uniform(5.0, 32.0), 8.0 + 0.01 * rng.normal(), 5.0 + 0.01 * rng.normal());
  }
  for (int shrub = 0; shrub < 6; ++shrub) {
    const double x = rng.uniform(2.0, 38.0);
    const double y = rng.uniform(12.0, 19.0);
    for (int p = 0; p < 800; ++p) {
      add(x + rng.uniform(-1.0, 1.0), y + rng.uniform(-1.0, 1.0), rng.uniform(0.0, 1.6));
    }
  }
  return cloud;
}

/// Each tile's points as `lidarscope-cli tile` writes them: core and halo, flagged.
std::vector<PointCloud> cutIntoTiles(const PointCloud& cloud, double tileSize, double halo) {
  std::vector<PointCloud> tiles;
  for (const TileMembers& members : assignToTiles(cloud, TileGrid(tileSize, halo))) {
    PointCloud tile = gatherPoints(cloud, members.points);
    auto* flags = tile.addField(kTileHaloField, ScalarType::UInt8).data<std::uint8_t>();
    std::copy(members.halo.begin(), members.halo.end(), flags);
    tiles.push_back(std::move(tile));
  }
  return tiles;
}

/// The context features of every point of `cloud`, by the voxel it falls in.
std::vector<float> pointContext(const PointCloud& cloud, const TileComponents* tile) {
  VoxelGrid grid(kVoxel);
  grid.build(cloud, TaskContext::none(), 0, VoxelGrid::Contents::Numbering);
  VoxelContext context;
  context.compute(grid, ColumnContextOptions{}, tile);
  std::vector<float> out;
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    for (int f = 0; f < kContextFeatureCount; ++f) {
      out.push_back(context.value(grid.pointVoxel()[p], static_cast<ContextFeature>(f)));
    }
  }
  return out;
}

struct TiledContext {
  std::size_t differing = 0;  ///< core points whose context differs from the whole run's
  std::size_t tiles = 0;
  std::size_t parts = 0;
};

TiledContext compareTiled(const PointCloud& cloud, double tileSize, bool join) {
  const std::vector<float> whole = pointContext(cloud, nullptr);
  const double halo = tileHaloFor(1.6, kVoxel, 1.0, 2);
  std::vector<PointCloud> tiles = cutIntoTiles(cloud, tileSize, halo);
  std::vector<TileComponentParts> parts;
  for (const PointCloud& tile : tiles) {
    parts.push_back(componentPartsOf(
        tile, componentJoinSettings(tile, kVoxel, ColumnContextOptions{}, tileSize)));
  }
  const std::vector<TileJoinedComponents> joined = joinComponentParts(parts);
  TiledContext out;
  out.tiles = tiles.size();
  // The tiles' points in the cloud's order, to find each core point's whole-run features.
  const std::vector<TileMembers> members = assignToTiles(cloud, TileGrid(tileSize, halo));
  for (std::size_t t = 0; t < tiles.size(); ++t) {
    out.parts += parts[t].parts.size();
    const TileComponents components = tileComponentsOf(
        joined[t], tiles[t], componentJoinSettings(tiles[t], kVoxel, {}, tileSize));
    const std::vector<float> tiled = pointContext(tiles[t], join ? &components : nullptr);
    for (std::size_t i = 0; i < members[t].points.size(); ++i) {
      if (members[t].halo[i] != 0) {
        continue;
      }
      const std::size_t p = members[t].points[i];
      for (int f = 0; f < kContextFeatureCount; ++f) {
        if (tiled[i * kContextFeatureCount + f] != whole[p * kContextFeatureCount + f]) {
          ++out.differing;
          break;
        }
      }
    }
  }
  return out;
}

TEST(ComponentJoin, EveryCorePointGetsTheWholeRunsComponentShapeAtAnyTileSize) {
  const PointCloud cloud = streetScene();
  for (const double size : {7.0, 10.0, 16.0}) {
    const TiledContext joined = compareTiled(cloud, size, true);
    EXPECT_GT(joined.tiles, 4U) << size;
    EXPECT_GT(joined.parts, 0U) << size;
    EXPECT_EQ(joined.differing, 0U) << size << " m tiles";
  }
  // The facade and the wire cross the borders: a tile alone sees only its part of them.
  EXPECT_GT(compareTiled(cloud, 10.0, false).differing, 1000U);
}

TEST(ComponentJoin, SumsOfPartsEqualTheWholeAndDoNotDependOnTheOrigin) {
  test::Rng rng(5);
  std::vector<VoxelKey> keys;
  for (int v = 0; v < 500; ++v) {
    keys.push_back({static_cast<std::int32_t>(rng.uniform(-300.0, 300.0)),
                    static_cast<std::int32_t>(rng.uniform(-20.0, 20.0)),
                    static_cast<std::int32_t>(rng.uniform(0.0, 90.0))});
  }
  ComponentSums whole(keys[0]);
  ComponentSums left(keys[7]);
  ComponentSums right(keys[300]);
  for (std::size_t v = 0; v < keys.size(); ++v) {
    whole.add(keys[v]);
    (v < 250 ? left : right).add(keys[v]);
  }
  left.merge(right);
  EXPECT_EQ(left.count, whole.count);
  const ComponentShape a = whole.shape(kVoxel);
  const ComponentShape b = left.shape(kVoxel);
  EXPECT_EQ(a.verticalExtent, b.verticalExtent);
  EXPECT_EQ(a.horizontalExtent, b.horizontalExtent);
  EXPECT_EQ(a.verticality, b.verticality);  // exact, not near
  EXPECT_GT(a.verticality, 0.0F);
  EXPECT_NEAR(a.verticalExtent, 9.0F, 0.11F);
}

TEST(ComponentJoin, FilesRoundTripAndForeignOrMismatchedOnesAreRefused) {
  const PointCloud cloud = streetScene();
  std::vector<PointCloud> tiles = cutIntoTiles(cloud, 10.0, tileHaloFor(1.6, kVoxel, 1.0, 2));
  const ComponentJoinSettings settings =
      componentJoinSettings(tiles[0], kVoxel, ColumnContextOptions{}, 10.0);
  const TileComponentParts parts = componentPartsOf(tiles[0], settings);
  ASSERT_FALSE(parts.parts.empty());
  const std::string dir = test::makeTempDir();
  parts.save(dir + "/a.parts");
  const TileComponentParts loaded = TileComponentParts::load(dir + "/a.parts");
  ASSERT_EQ(loaded.parts.size(), parts.parts.size());
  EXPECT_EQ(loaded.tile, parts.tile);
  EXPECT_EQ(loaded.settings, settings);
  EXPECT_EQ(loaded.parts.back().band.size(), parts.parts.back().band.size());
  EXPECT_EQ(loaded.parts.back().sums.second[5], parts.parts.back().sums.second[5]);

  std::vector<TileJoinedComponents> joined = joinComponentParts({loaded}, 42);
  joined[0].save(dir + "/a.components");
  const TileJoinedComponents back = TileJoinedComponents::load(dir + "/a.components");
  EXPECT_EQ(back.joinId, 42U);
  EXPECT_EQ(back.shapes.size(), parts.parts.size());

  // Truncated, foreign, another tile's, other settings.
  {
    std::ifstream in(dir + "/a.parts", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(dir + "/cut.parts", std::ios::binary) << bytes.substr(0, bytes.size() - 5);
  }
  EXPECT_THROW(TileComponentParts::load(dir + "/cut.parts"), IoError);
  EXPECT_THROW(TileJoinedComponents::load(dir + "/a.parts"), IoError);
  EXPECT_THROW(tileComponentsOf(back, tiles[1], settings), ParameterError);
  ComponentJoinSettings coarser = settings;
  coarser.voxelSize = 0.2;
  EXPECT_THROW(tileComponentsOf(back, tiles[0], coarser), ParameterError);
  TileComponentParts other = parts;
  other.settings.context.objectHeight = 1.0;
  EXPECT_THROW(joinComponentParts({parts, other}), ParameterError);  // and the same tile twice
  // A border part the join does not know: another batch's shapes.
  TileJoinedComponents empty = back;
  empty.shapes.clear();
  const TileComponents missing = tileComponentsOf(empty, tiles[0], settings);
  EXPECT_THROW(pointContext(tiles[0], &missing), ParameterError);
  // Borders between voxels only.
  EXPECT_THROW(TileVoxels::ofCore(0.05, 0.0, 10.05, 10.0, kVoxel), ParameterError);
  PointCloud plain = cloud;
  EXPECT_THROW(componentPartsOf(plain, settings), ParameterError);  // no tile fields
}

}  // namespace
}  // namespace lidarscope::core
