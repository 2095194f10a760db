// Scores from a confusion counted by hand.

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

TEST(Evaluation, ScoresFromAHandCountedConfusion) {
  Evaluation e({"a", "b"});
  e.count(0, 0, 8);  // a as a
  e.count(0, 1, 2);  // a as b
  e.count(1, 1, 5);  // b as b
  e.count(1, 2, 5);  // b unknown
  EXPECT_EQ(e.scored(), 20U);
  EXPECT_DOUBLE_EQ(e.accuracy(), 13.0 / 20.0);
  EXPECT_DOUBLE_EQ(e.score(0).precision, 1.0);
  EXPECT_DOUBLE_EQ(e.score(0).recall, 0.8);
  EXPECT_DOUBLE_EQ(e.score(1).precision, 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(e.score(1).recall, 0.5);
  const double f1b = 2 * (5.0 / 7.0) * 0.5 / (5.0 / 7.0 + 0.5);
  EXPECT_NEAR(e.macroF1(), (2 * 0.8 / 1.8 + f1b) / 2, 1e-12);
}

}  // namespace
}  // namespace lidarscope::core
