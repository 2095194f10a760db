// Training: retraining on Oakland reproduces the bundled model.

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

TEST(DefaultModel, RetrainingOnOaklandAnReproducesTheBundledModel) {
  const std::string train = test::sharedFile("oakland/oakland_part3_an.xyz_label_conf");
  const std::string mapPath = test::sharedFile("oakland/classes.csv");
  LIDARSCOPE_REQUIRE_SHARED(train);
  LIDARSCOPE_REQUIRE_SHARED(mapPath);
  const MixtureModel bundled =
      MixtureModel::load(std::string(LIDARSCOPE_RESOURCE_DIR) + "/models/oakland_geometric.json");
  const LabelMap map = LabelMap::read(mapPath);
  TrainingOptions options;
  options.features = bundled.features;
  TrainingSet training(map, options);
  const auto read = io::readCloud(train);
  FeatureRun run;
  const AnalysisSettings settings = bundled.trainedSettings();
  run.run(read.cloud, settings);
  training.add(read.cloud, run.features(), run.grid().pointVoxel());
  const MixtureModel retrained = training.fit(settings);
  ASSERT_EQ(retrained.classNames, bundled.classNames);
  EXPECT_TRUE(bundled.usePriors) << "the bundled model recommends MAP";
  EXPECT_EQ(retrained.trainingSamples, bundled.trainingSamples);
  for (std::size_t c = 0; c < bundled.classNames.size(); ++c) {
    EXPECT_NEAR(retrained.priors[c], bundled.priors[c], 1e-12);
    const auto& a = retrained.mixtures[c].components();
    const auto& b = bundled.mixtures[c].components();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_NEAR(a[k].weight, b[k].weight, 1e-9);
      EXPECT_LT((a[k].mean - b[k].mean).norm(), 1e-7 * (1.0 + b[k].mean.norm()));
      EXPECT_LT((a[k].covariance - b[k].covariance).norm(), 1e-7 * (1.0 + b[k].covariance.norm()));
    }
  }
}

}  // namespace
}  // namespace lidarscope::core
