// Column context: heights above the local ground and column extents, checked against a scene
// built voxel by voxel (ground, a pole, a wire, a box beyond the ground's reach).

#include <gtest/gtest.h>

#include <vector>

#include "core/common/Error.h"
#include "core/features/ColumnContext.h"
#include "core/grid/VoxelGrid.h"

namespace lidarscope::core {
namespace {

// Points at voxel centres (0.1 m voxels): voxel (i, j, k) holds the point (i, j, k) * 0.1 + 0.05.
struct Scene {
  PointCloud cloud;
  void add(int i, int j, int k) {
    cloud.resize(cloud.size() + 1);
    cloud.setWorldPoint(cloud.size() - 1, {i * 0.1 + 0.05, j * 0.1 + 0.05, k * 0.1 + 0.05});
  }
  std::size_t last() const { return cloud.size() - 1; }
};

TEST(ColumnContext, HeightsAndExtentsOfGroundPoleAndWire) {
  Scene scene;
  for (int i = 0; i < 60; ++i) {  // ground: 6 x 6 m at layer 0
    for (int j = 0; j < 60; ++j) {
      scene.add(i, j, 0);
    }
  }
  const std::size_t groundBelowWire = 10 * 60 + 12;  // point (i 10, j 12)
  for (int k = 1; k < 40; ++k) {                     // a pole at (3.05, 3.05) up to layer 39
    scene.add(30, 30, k);
  }
  const std::size_t poleTop = scene.last();
  for (int i = 0; i < 60; ++i) {  // a wire at 6 m along x
    scene.add(i, 12, 60);
  }
  const std::size_t wire = scene.last() - 49;  // over (i 10, j 12)
  scene.add(82, 30, 20);  // 2 m up, three 1 m cells beyond the ground's last cell
  const std::size_t beyond = scene.last();
  VoxelGrid grid(0.1);
  grid.build(scene.cloud);
  const auto at = [&](const VoxelContext& context, std::size_t point, ContextFeature feature) {
    return context.value(grid.pointVoxel()[point], feature);
  };
  VoxelContext context;
  context.compute(grid);
  ASSERT_EQ(context.voxelCount(), grid.voxelCount());
  using F = ContextFeature;
  EXPECT_FLOAT_EQ(at(context, 0, F::HeightAboveGround), 0.0F);
  EXPECT_FLOAT_EQ(at(context, 0, F::ColumnExtent), 0.0F);  // bare ground
  EXPECT_FLOAT_EQ(at(context, poleTop, F::HeightAboveGround), 3.9F);
  EXPECT_FLOAT_EQ(at(context, poleTop, F::ColumnExtent), 3.9F);
  EXPECT_FLOAT_EQ(at(context, poleTop, F::BelowColumnTop), 0.0F);
  EXPECT_FLOAT_EQ(at(context, wire, F::HeightAboveGround), 6.0F);
  EXPECT_FLOAT_EQ(at(context, wire, F::ColumnExtent), 6.0F);
  EXPECT_FLOAT_EQ(at(context, groundBelowWire, F::BelowColumnTop), 6.0F);
  // Three cells away from any ground, beyond the default reach of two: its own bottom.
  EXPECT_FLOAT_EQ(at(context, beyond, F::HeightAboveGround), 0.0F);
  ColumnContextOptions farther;
  farther.groundReach = 3;
  context.compute(grid, farther);
  EXPECT_FLOAT_EQ(at(context, beyond, F::HeightAboveGround), 2.0F);
}

TEST(ColumnContext, NamesAndOptions) {
  for (int f = 0; f < kContextFeatureCount; ++f) {
    const auto feature = static_cast<ContextFeature>(f);
    EXPECT_EQ(parseContextFeature(contextFeatureName(feature)), feature);
  }
  EXPECT_FALSE(parseContextFeature("linearity"));
  ColumnContextOptions bad;
  bad.cellSize = 0.0;
  EXPECT_THROW(bad.validate(), ParameterError);
  bad.cellSize = 1.0;
  bad.groundReach = -1;
  EXPECT_THROW(bad.validate(), ParameterError);
}

}  // namespace
}  // namespace lidarscope::core
