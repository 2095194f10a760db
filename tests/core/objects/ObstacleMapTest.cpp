// The obstacle map of a yard for a vehicle 2 m tall that drives over 0.3 m: a wall and a dense
// hedge are obstacles, a sparse bush is vegetation to push through, a curb and the ground under
// an overhead wire are free, cells without points unknown; the image, the ASCII grids and the
// OctoMap file say the same.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/common/Error.h"
#include "core/objects/ObstacleMap.h"
#include "core/pipeline/FeaturePipeline.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace lidarscope::core {
namespace {

enum Part : std::uint8_t { Ground, Wall, Curb, Bush, Hedge, Wire };

struct Yard {
  PointCloud cloud;
  std::vector<std::uint8_t> part;
};

Yard yard() {
  test::Rng rng(4);
  Yard y;
  const auto add = [&](double x, double yy, double z, Part part) {
    y.cloud.resize(y.cloud.size() + 1);
    y.cloud.setWorldPoint(y.cloud.size() - 1, {x, yy, z});
    y.part.push_back(part);
  };
  for (int p = 0; p < 80000; ++p) {
    add(rng.uniform(0.0, 20.0), rng.uniform(0.0, 20.0), 0.01 * rng.normal(), Ground);
  }
  for (int p = 0; p < 20000; ++p) {
    add(5.0 + 0.01 * rng.normal(), rng.uniform(2.0, 18.0), rng.uniform(0.0, 3.0), Wall);
  }
  for (int p = 0; p < 3000; ++p) {
    add(rng.uniform(10.0, 10.2), rng.uniform(2.0, 18.0), rng.uniform(0.0, 0.15), Curb);
  }
  for (int p = 0; p < 150; ++p) {
    add(rng.uniform(14.0, 16.0), rng.uniform(4.0, 6.0), rng.uniform(0.4, 1.2), Bush);
  }
  for (int p = 0; p < 30000; ++p) {
    add(rng.uniform(14.0, 16.0), rng.uniform(12.0, 14.0), rng.uniform(0.4, 1.6), Hedge);
  }
  for (int p = 0; p < 3000; ++p) {
    add(rng.uniform(0.0, 20.0), 10.0, 6.0 + 0.01 * rng.normal(), Wire);
  }
  return y;
}

TEST(ObstacleMap, WallsAndHedgesBlockBushesArePushedThroughCurbsAndWiresOverheadAreFree) {
  const Yard scene = yard();
  FeatureRun run;
  run.run(scene.cloud, AnalysisSettings{});
  const VoxelGrid& grid = run.grid();
  VoxelClasses classes;
  classes.names = {"scatter", "linear", "surface"};
  classes.label.assign(grid.voxelCount(), 2);
  classes.confidence.assign(grid.voxelCount(), 1.0F);
  for (std::size_t p = 0; p < scene.cloud.size(); ++p) {
    const Part part = static_cast<Part>(scene.part[p]);
    if (part == Bush || part == Hedge) {
      classes.label[grid.pointVoxel()[p]] = 0;
    } else if (part == Wire) {
      classes.label[grid.pointVoxel()[p]] = 1;
    }
  }
  const ObstacleMap map = buildObstacleMap(grid, classes, VehicleOptions{});
  const auto stateAt = [&](double x, double y) {
    const int column = static_cast<int>(std::floor((x - map.origin.x()) / map.cellSize));
    const int row = static_cast<int>(std::floor((y - map.origin.y()) / map.cellSize));
    return map.state[map.cell(column, row)];
  };
  EXPECT_EQ(stateAt(5.0, 10.0), CellState::Obstacle) << "the wall";
  EXPECT_EQ(stateAt(15.0, 13.0), CellState::Obstacle) << "the dense hedge";
  EXPECT_EQ(stateAt(15.0, 5.0), CellState::Vegetation) << "the sparse bush";
  EXPECT_EQ(stateAt(10.1, 8.0), CellState::Free) << "the curb";
  EXPECT_EQ(stateAt(8.0, 10.0), CellState::Free) << "under the wire";
  EXPECT_EQ(stateAt(2.0, 2.0), CellState::Free) << "open ground";
  EXPECT_NEAR(map.ground[map.cell(4, 4)], 0.0, 0.1);
  EXPECT_EQ(map.count(CellState::Unknown), 0U);
  for (const Eigen::Vector3f& c : map.occupied) {
    EXPECT_LT(c.z(), 2.1F) << "nothing above the vehicle's height";
  }
  EXPECT_THROW(buildObstacleMap(grid, classes, VehicleOptions{1.0, 1.5}), ParameterError);

  const std::string dir = test::makeTempDir();
  writeObstaclePng(dir + "/map.png", map);
  std::ifstream png(dir + "/map.png", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(png)), {});
  ASSERT_GT(bytes.size(), 24U);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) |
           (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) |
           static_cast<unsigned char>(bytes[at + 3]);
  };
  EXPECT_EQ(be32(16), static_cast<unsigned>(map.columns));
  EXPECT_EQ(be32(20), static_cast<unsigned>(map.rows));

  writeObstacleAsciiGrids(dir + "/ground.asc", dir + "/states.asc", map, {1000.0, 2000.0, 5.0});
  std::ifstream states(dir + "/states.asc");
  std::string key;
  int columns = 0;
  int rows = 0;
  double xll = 0.0;
  states >> key >> columns >> key >> rows >> key >> xll;
  EXPECT_EQ(columns, map.columns);
  EXPECT_EQ(rows, map.rows);
  EXPECT_NEAR(xll, 1000.0 + map.origin.x(), 1e-3);
  std::string line;
  std::getline(states, line);
  for (int header = 0; header < 3; ++header) {
    std::getline(states, line);
  }
  std::size_t values = 0;
  std::size_t obstacles = 0;
  int value = 0;
  while (states >> value) {
    ++values;
    obstacles += value == 3 ? 1 : 0;
  }
  EXPECT_EQ(values, static_cast<std::size_t>(map.columns) * map.rows);
  EXPECT_EQ(obstacles, map.count(CellState::Obstacle));

  writeObstacleOctomap(dir + "/map.bt", map, grid.voxelSize());
  std::ifstream bt(dir + "/map.bt");
  std::getline(bt, line);
  EXPECT_NE(line.find("Octomap OcTree binary file"), std::string::npos) << line;
}

}  // namespace
}  // namespace lidarscope::core
