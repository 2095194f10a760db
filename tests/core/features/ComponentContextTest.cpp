// Component context: the shapes of the components standing above the ground, checked against a
// scene built voxel by voxel (ground, a pole, a wire, a tree-like blob touching the pole's foot
// only through the ground), and unchanged when the scene moves by whole voxels.

#include <gtest/gtest.h>

#include <cmath>

#include "core/features/ColumnContext.h"
#include "core/grid/VoxelGrid.h"

namespace lidarscope::core {
namespace {

// Points at voxel centres (0.1 m voxels) shifted by `shift` voxels on every axis.
struct Scene {
  PointCloud cloud;
  int shift = 0;
  void add(int i, int j, int k) {
    cloud.resize(cloud.size() + 1);
    cloud.setWorldPoint(cloud.size() - 1, {(i + shift) * 0.1 + 0.05, (j + shift) * 0.1 + 0.05,
                                           (k + shift) * 0.1 + 0.05});
  }
  std::size_t last() const { return cloud.size() - 1; }
};

struct Landmarks {
  std::size_t ground = 0, poleTop = 0, poleFoot = 0, wire = 0, diagonal = 0;
};

Landmarks buildScene(Scene& scene) {
  Landmarks at;
  for (int i = 0; i < 60; ++i) {  // ground: 6 x 6 m at layer 0
    for (int j = 0; j < 60; ++j) {
      scene.add(i, j, 0);
    }
  }
  for (int k = 1; k < 40; ++k) {  // a pole up to layer 39: standing from layer 6 (above 0.5 m)
    scene.add(30, 30, k);
    if (k == 2) {
      at.poleFoot = scene.last();
    }
  }
  at.poleTop = scene.last();
  for (int i = 0; i < 60; ++i) {  // a wire at 6 m along x, apart from the pole
    scene.add(i, 12, 60);
  }
  at.wire = scene.last();
  for (int s = 0; s < 20; ++s) {  // a stay at 45 degrees in the x-z plane, from 1 to 3 m up
    scene.add(10 + s, 50, 10 + s);
  }
  at.diagonal = scene.last();
  return at;
}

TEST(ComponentContext, ShapesOfPoleWireAndStay) {
  Scene scene;
  const Landmarks at = buildScene(scene);
  VoxelGrid grid(0.1);
  grid.build(scene.cloud);
  VoxelContext context;
  context.compute(grid);
  const auto value = [&](std::size_t point, ContextFeature feature) {
    return context.value(grid.pointVoxel()[point], feature);
  };
  using F = ContextFeature;
  for (const std::size_t ground : {at.ground, at.poleFoot}) {  // on or near the ground: none
    EXPECT_FLOAT_EQ(value(ground, F::ComponentVerticalExtent), 0.0F);
    EXPECT_FLOAT_EQ(value(ground, F::ComponentHorizontalExtent), 0.0F);
    EXPECT_FLOAT_EQ(value(ground, F::ComponentVerticality), 0.0F);
  }
  EXPECT_NEAR(value(at.poleTop, F::ComponentVerticalExtent), 3.4F, 1e-5);  // layers 6 .. 39
  EXPECT_NEAR(value(at.poleTop, F::ComponentHorizontalExtent), std::hypot(0.1, 0.1), 1e-6);
  EXPECT_FLOAT_EQ(value(at.poleTop, F::ComponentVerticality), 1.0F);
  EXPECT_NEAR(value(at.wire, F::ComponentVerticalExtent), 0.1F, 1e-6);
  EXPECT_NEAR(value(at.wire, F::ComponentHorizontalExtent), std::hypot(6.0, 0.1), 1e-5);
  EXPECT_NEAR(value(at.wire, F::ComponentVerticality), 0.0F, 1e-6);
  EXPECT_NEAR(value(at.diagonal, F::ComponentVerticalExtent), 2.0F, 1e-5);
  EXPECT_NEAR(value(at.diagonal, F::ComponentVerticality), std::sqrt(0.5), 1e-5);
  // The stay's voxels share the same shape: one component.
  EXPECT_FLOAT_EQ(value(at.diagonal - 19, F::ComponentVerticalExtent),
                  value(at.diagonal, F::ComponentVerticalExtent));
}

TEST(ComponentContext, SameShapesWhereverTheSceneStands) {
  Scene here;
  Scene there;
  there.shift = 123450;  // 12 km away, whole column cells (10 voxels) too
  buildScene(here);
  buildScene(there);
  VoxelGrid hereGrid(0.1);
  hereGrid.build(here.cloud);
  VoxelGrid thereGrid(0.1);
  thereGrid.build(there.cloud);
  VoxelContext hereContext;
  hereContext.compute(hereGrid);
  VoxelContext thereContext;
  thereContext.compute(thereGrid);
  for (std::size_t p = 0; p < here.cloud.size(); ++p) {
    for (int f = 0; f < kContextFeatureCount; ++f) {
      const auto feature = static_cast<ContextFeature>(f);
      ASSERT_EQ(hereContext.value(hereGrid.pointVoxel()[p], feature),
                thereContext.value(thereGrid.pointVoxel()[p], feature))
          << contextFeatureName(feature) << " at point " << p;
    }
  }
}

TEST(ComponentContext, ARaisedObjectHeightLeavesTheLowStayOut) {
  Scene scene;
  const Landmarks at = buildScene(scene);
  VoxelGrid grid(0.1);
  grid.build(scene.cloud);
  ColumnContextOptions options;
  options.objectHeight = 2.45;  // the stay's upper half (layers 25 .. 29) stands
  VoxelContext context;
  context.compute(grid, options);
  EXPECT_NEAR(
      context.value(grid.pointVoxel()[at.diagonal], ContextFeature::ComponentVerticalExtent), 0.5F,
      1e-5);
  EXPECT_FLOAT_EQ(
      context.value(grid.pointVoxel()[at.diagonal - 19], ContextFeature::ComponentVerticalExtent),
      0.0F);
}

}  // namespace
}  // namespace lidarscope::core
