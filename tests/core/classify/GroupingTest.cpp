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
  EXPECT_THROW(
      groupVoxels(run.grid(), run.features(), classes, GroupingOptions{120.0, 1, 5}, grouping),
      ParameterError);
}

}  // namespace
}  // namespace lidarscope::core
