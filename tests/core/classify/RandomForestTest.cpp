// The random forest (OpenCV's RTrees behind our interface): it learns classes a threshold on one
// feature cannot separate, repeats itself with a seed, and refuses bad training data.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/classify/RandomForest.h"
#include "core/common/Error.h"

namespace lidarscope::core {
namespace {

// Three classes in 2-D: inside the unit circle, a ring around it, and the corners beyond; no
// single feature separates them, a forest of axis-aligned splits does.
void rings(std::size_t count, std::uint32_t seed, std::vector<float>& rows,
           std::vector<int>& labels) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> coordinate(-2.0F, 2.0F);
  for (std::size_t i = 0; i < count; ++i) {
    const float x = coordinate(random);
    const float y = coordinate(random);
    const float r = std::sqrt(x * x + y * y);
    rows.push_back(x);
    rows.push_back(y);
    labels.push_back(r < 1.0F ? 0 : r < 1.6F ? 1 : 2);
  }
}

TEST(RandomForest, LearnsRingsAndRepeatsItselfWithASeed) {
  std::vector<float> rows;
  std::vector<int> labels;
  rings(6000, 7, rows, labels);
  ForestOptions options;
  options.trees = 30;
  RandomForest forest;
  EXPECT_FALSE(forest.trained());
  forest.train(rows, 2, labels, 3, options);
  ASSERT_TRUE(forest.trained());
  std::vector<float> test;
  std::vector<int> truth;
  rings(2000, 8, test, truth);
  std::vector<std::uint8_t> predicted(truth.size());
  std::vector<float> confidence(truth.size());
  forest.predict(test.data(), truth.size(), predicted.data(), confidence.data());
  std::size_t right = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    right += predicted[i] == truth[i] ? 1 : 0;
    ASSERT_GT(confidence[i], 0.0F);
    ASSERT_LE(confidence[i], 1.0F);
  }
  EXPECT_GT(static_cast<double>(right) / static_cast<double>(truth.size()), 0.95);
  // The same seed, the same forest.
  RandomForest again;
  again.train(rows, 2, labels, 3, options);
  std::vector<std::uint8_t> repeated(truth.size());
  again.predict(test.data(), truth.size(), repeated.data(), confidence.data());
  EXPECT_EQ(repeated, predicted);
}

TEST(RandomForest, RefusesBadTrainingData) {
  RandomForest forest;
  const std::vector<float> rows = {0, 0, 1, 1};
  EXPECT_THROW(forest.train(rows, 2, {0, 3}, 2, {}), ParameterError);  // label out of range
  EXPECT_THROW(forest.train(rows, 2, {0, 0}, 2, {}), ParameterError);  // class 1 empty
  EXPECT_THROW(forest.train(rows, 3, {0, 1}, 2, {}), ParameterError);  // rows of 3?
  std::uint8_t label = 0;
  float confidence = 0.0F;
  EXPECT_THROW(forest.predict(rows.data(), 1, &label, &confidence), ParameterError);
}

}  // namespace
}  // namespace lidarscope::core
