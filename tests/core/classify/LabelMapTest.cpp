// Label maps: the Oakland table and bad lines.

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

TEST(LabelMap, ReadsTheOaklandMapAndRejectsBadLines) {
  const std::string dir = test::makeTempDir();
  std::ofstream(dir + "/map.csv") << "code,name,geometric\n1,a,linear\n2,b,ignore\n3,c,surface\n";
  const LabelMap map = LabelMap::read(dir + "/map.csv");
  EXPECT_EQ(map.classes(), (std::vector<std::string>{"linear", "surface"}));
  EXPECT_EQ(map.classOf(3), 1);
  // The geometric classes come first in palette order whatever the file's order.
  std::ofstream(dir + "/order.csv") << "code,geometric\n1,surface\n2,other\n3,scatter\n4,linear\n";
  EXPECT_EQ(LabelMap::read(dir + "/order.csv").classes(),
            (std::vector<std::string>{"scatter", "linear", "surface", "other"}));
  EXPECT_EQ(LabelMap::read(dir + "/order.csv").classOf(1), 2);
  EXPECT_FALSE(map.classOf(2).has_value()) << "ignore";
  EXPECT_FALSE(map.classOf(7).has_value()) << "unlisted";
  EXPECT_EQ(LabelMap::read(dir + "/map.csv", "name").classes().size(), 3U);
  std::ofstream(dir + "/bad.csv") << "code,class\n1,a\nx,b\n";
  try {
    LabelMap::read(dir + "/bad.csv");
    FAIL() << "a non-integer code must be refused";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find("line 3"), std::string::npos) << error.what();
  }
  EXPECT_THROW(LabelMap::read(dir + "/map.csv", "missing"), IoError);
}

}  // namespace
}  // namespace lidarscope::core
