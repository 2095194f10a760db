// Lalonde et al.'s saliency thresholds on a segment, a square and a ball.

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

std::vector<EigenFeature> featuresOfVoxels(const PointCloud& cloud, FeatureRun& run,
                                           double radius) {
  AnalysisSettings settings;
  settings.supportRadius = radius;
  run.run(cloud, settings);
  return run.features();
}

TEST(ThresholdClassifier, SegmentSquareBallAndLiveThresholds) {
  FeatureRun run;
  VoxelClasses classes;
  const auto majority = [&classes]() {
    std::size_t counts[3] = {0, 0, 0};
    for (std::uint8_t label : classes.label) {
      if (label < 3) {
        ++counts[label];
      }
    }
    return static_cast<int>(std::max_element(counts, counts + 3) - counts);
  };
  classifyByThresholds(featuresOfVoxels(test::noisySegment(20000, 4.0, 0.01, 84), run, 0.3), {}, 1,
                       classes);
  EXPECT_EQ(majority(), 1) << "segment -> linear";
  classifyByThresholds(featuresOfVoxels(test::noisySquare(20000, 0.005, 85), run, 0.3), {}, 1,
                       classes);
  EXPECT_EQ(majority(), 2) << "square -> surface";
  // A big ball, so that most voxels are inside it (near its boundary the support is a half-cube).
  classifyByThresholds(featuresOfVoxels(test::uniformBall(60000, 2.0, 86), run, 0.2), {}, 1,
                       classes);
  EXPECT_EQ(majority(), 0) << "ball -> scatter";
  // Moving a threshold reclassifies from the same features: a planarity threshold above 1 is
  // refused, one at 0 makes every non-linear voxel a surface.
  EXPECT_THROW(classifyByThresholds(run.features(), {0.6, 1.5}, 1, classes), ParameterError);
  classifyByThresholds(run.features(), {1.0, 0.0}, 1, classes);
  EXPECT_EQ(majority(), 2);
}

}  // namespace
}  // namespace lidarscope::core
