// Grouping voxels of one class into components.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/classify/Evaluation.h"
#include "core/classify/GaussianMixture.h"
#include "core/classify/Grouping.h"
#include "core/classify/LabelMap.h"
#include "core/classify/MixtureClassifier.h"
#include "core/classify/ModelFeatures.h"
#include "core/classify/ThresholdClassifier.h"
#include "core/classify/Training.h"
#include "core/common/Cpu.h"
#include "core/common/Error.h"
#include "core/io/CloudIo.h"
#include "core/pipeline/FeaturePipeline.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace lidarscope::core {
namespace {

TEST(Grouping, CrossingWiresSplitOnlyWithTheDirectionTest) {
  PointCloud wires = test::noisySegment(8000, 4.0, 0.005, 90);
  const PointCloud across = test::noisySegment(8000, 4.0, 0.005, 91);
  // The second wire along y: swap its x and y.
  for (std::size_t i = 0; i < across.size(); ++i) {
    wires.x().push_back(across.y()[i]);
    wires.y().push_back(across.x()[i]);
    wires.z().push_back(across.z()[i]);
  }
  FeatureRun run;
  AnalysisSettings settings;
  // r = 0.1 m: only the 3 voxels of each wire nearest the crossing see both wires (their e0 is
  // off-axis); a gap of 4 voxels lets each wire bridge them.
  settings.supportRadius = 0.1;
  run.run(wires, settings);
  VoxelClasses classes;
  classes.names = {"scatter", "linear", "surface"};
  classes.label.assign(run.grid().voxelCount(), 1);  // every voxel linear
  classes.confidence.assign(run.grid().voxelCount(), 1.0F);
  VoxelGrouping grouping;
  GroupingOptions options;
  options.maxGapVoxels = 4;
  options.angleDegrees = 90.0;
  groupVoxels(run.grid(), run.features(), classes, options, grouping);
  EXPECT_EQ(grouping.components.size(), 1U) << "without the direction test the cross is one piece";
  ASSERT_EQ(grouping.components[0].voxels, run.grid().voxelCount());
  options.angleDegrees = 20.0;
  groupVoxels(run.grid(), run.features(), classes, options, grouping);
  const auto componentAt = [&](float x, float y) {
    return grouping.voxelComponent[*run.grid().find(run.grid().keyOf({x, y, 0.0F}))];
  };
  EXPECT_NE(componentAt(1.5F, 0.0F), componentAt(0.0F, 1.5F)) << "with it, the wires part";
  EXPECT_EQ(componentAt(1.5F, 0.0F), componentAt(-1.5F, 0.0F)) << "each wire stays whole";
  EXPECT_EQ(componentAt(0.0F, 1.5F), componentAt(0.0F, -1.5F));
  const VoxelComponent& alongX = grouping.components[componentAt(1.5F, 0.0F) - 1];
  EXPECT_GT(std::fabs(alongX.direction.x()), 0.99F);
  EXPECT_NEAR(alongX.max.x() - alongX.min.x(), 4.0, 0.25);
  // The objects' grouping: linear voxels join whatever their direction, at the same angle.
  options.linearDirections = false;
  groupVoxels(run.grid(), run.features(), classes, options, grouping);
  EXPECT_EQ(grouping.components.size(), 1U) << "no direction test for linear voxels";
  EXPECT_THROW(
      groupVoxels(run.grid(), run.features(), classes, GroupingOptions{120.0, 1, 5}, grouping),
      ParameterError);
}

TEST(Grouping, TheSweepOfASortedGridGroupsAsTheHashIndexDoes) {
  // A room-sized scene with surfaces, a wire and scatter: every class has components.
  PointCloud cloud = test::flatGround(40000, 6.0, 6.0, 0.01, 21);
  const PointCloud wire = test::noisySegment(4000, 5.0, 0.005, 22);
  const PointCloud bush = test::uniformBall(6000, 0.8, 23);
  for (std::size_t p = 0; p < wire.size(); ++p) {
    cloud.x().push_back(wire.x()[p]);
    cloud.y().push_back(wire.y()[p] + 1.0F);
    cloud.z().push_back(wire.z()[p] + 2.0F);
  }
  for (std::size_t p = 0; p < bush.size(); ++p) {
    cloud.x().push_back(bush.x()[p] - 1.5F);
    cloud.y().push_back(bush.y()[p] - 1.5F);
    cloud.z().push_back(bush.z()[p] + 1.0F);
  }
  FeatureRun run;
  AnalysisSettings settings;
  settings.supportRadius = 0.3;
  run.run(cloud, settings);
  const VoxelGrid& sorted = run.grid();
  ASSERT_TRUE(sorted.keysSorted());
  VoxelClasses classes;
  classifyByThresholds(run.features(), SaliencyThresholds{}, 1, classes);

  // The same voxels numbered in reverse arrival order: grouped through the hash index.
  VoxelGrid hashed(sorted.voxelSize());
  std::vector<float> x(cloud.x().rbegin(), cloud.x().rend());
  std::vector<float> y(cloud.y().rbegin(), cloud.y().rend());
  std::vector<float> z(cloud.z().rbegin(), cloud.z().rend());
  hashed.insertPoints(x.data(), y.data(), z.data(), x.size());
  ASSERT_FALSE(hashed.keysSorted());
  ASSERT_EQ(hashed.voxelCount(), sorted.voxelCount());
  std::vector<std::uint32_t> sortedOf(hashed.voxelCount());
  std::vector<EigenFeature> hashedFeatures(hashed.voxelCount());
  VoxelClasses hashedClasses;
  hashedClasses.names = classes.names;
  hashedClasses.label.resize(hashed.voxelCount());
  hashedClasses.confidence.resize(hashed.voxelCount());
  for (std::size_t v = 0; v < hashed.voxelCount(); ++v) {
    sortedOf[v] = *sorted.find(hashed.key(v));
    hashedFeatures[v] = run.features()[sortedOf[v]];
    hashedClasses.label[v] = classes.label[sortedOf[v]];
  }

  // And numbered only (no moments, as a tiled run keeps it): points counted through pointVoxel.
  VoxelGrid numbering(sorted.voxelSize());
  numbering.build(cloud, TaskContext::none(), 0, VoxelGrid::Contents::Numbering);
  ASSERT_FALSE(numbering.hasMoments());

  for (const int gap : {1, 2}) {
    const GroupingOptions options{20.0, gap, 5};
    VoxelGrouping bySweep;
    VoxelGrouping byHash;
    VoxelGrouping byNumbering;
    groupVoxels(sorted, run.features(), classes, options, bySweep);
    groupVoxels(hashed, hashedFeatures, hashedClasses, options, byHash);
    groupVoxels(numbering, run.features(), classes, options, byNumbering);
    ASSERT_EQ(byNumbering.voxelComponent, bySweep.voxelComponent);
    ASSERT_EQ(byNumbering.components.size(), bySweep.components.size());
    for (std::size_t c = 0; c < bySweep.components.size(); ++c) {
      EXPECT_EQ(byNumbering.components[c].points, bySweep.components[c].points);
    }
    ASSERT_EQ(bySweep.components.size(), byHash.components.size()) << "gap " << gap;
    ASSERT_GE(bySweep.components.size(), 3U);
    // The same partition: ids differ (each numbers by its first voxel), the pieces do not.
    std::vector<std::uint32_t> sweepIdOfHashId(byHash.components.size() + 1, UINT32_MAX);
    for (std::size_t v = 0; v < hashed.voxelCount(); ++v) {
      const std::uint32_t h = byHash.voxelComponent[v];
      const std::uint32_t s = bySweep.voxelComponent[sortedOf[v]];
      ASSERT_EQ(h == 0, s == 0) << "voxel " << v;
      if (sweepIdOfHashId[h] == UINT32_MAX) {
        sweepIdOfHashId[h] = s;
      }
      ASSERT_EQ(sweepIdOfHashId[h], s) << "voxel " << v;
    }
    for (std::size_t h = 1; h <= byHash.components.size(); ++h) {
      const VoxelComponent& a = byHash.components[h - 1];
      const VoxelComponent& b = bySweep.components[sweepIdOfHashId[h] - 1];
      EXPECT_EQ(a.classLabel, b.classLabel);
      EXPECT_EQ(a.voxels, b.voxels);
      EXPECT_EQ(a.points, b.points);
      EXPECT_EQ(a.min, b.min);
      EXPECT_EQ(a.max, b.max);
    }
  }
}

}  // namespace
}  // namespace lidarscope::core
