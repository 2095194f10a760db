// The random forest (OpenCV's RTrees grows it, flat nodes walk it): it learns classes a threshold
// on one feature cannot separate, its flat trees vote exactly as OpenCV's own, a walk that stops
// once a row's class is decided gives the class of all the trees, it repeats itself with a seed
// whatever the worker count, and it refuses bad training data and bad trees.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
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

TEST(RandomForest, FlatTreesVoteAsOpenCvsOwnAndRebuildFromTheirNodes) {
  std::vector<float> rows;
  std::vector<int> labels;
  rings(4000, 11, rows, labels);
  ForestOptions options;
  options.trees = 23;  // groves of unequal size
  options.minSamplesLeaf = 1;
  RandomForest forest;
  forest.train(rows, 2, labels, 3, options);
  EXPECT_EQ(forest.roots().size(), 23U);
  std::vector<float> test;
  std::vector<int> truth;
  rings(3000, 12, test, truth);
  const std::size_t count = truth.size();
  std::vector<std::uint8_t> flat(count);
  std::vector<std::uint8_t> openCv(count);
  std::vector<float> flatShare(count);
  std::vector<float> openCvShare(count);
  forest.predict(test.data(), count, flat.data(), flatShare.data(), 2, ForestVoting::Complete);
  forest.predictByOpenCv(test.data(), count, openCv.data(), openCvShare.data());
  EXPECT_EQ(flat, openCv);
  EXPECT_EQ(flatShare, openCvShare);
  // The nodes alone (what a model file keeps) make the same forest.
  const RandomForest rebuilt =
      RandomForest::fromNodes(forest.nodes(), forest.roots(), forest.dimension(), 3);
  std::vector<std::uint8_t> again(count);
  std::vector<float> againShare(count);
  rebuilt.predict(test.data(), count, again.data(), againShare.data(), 1, ForestVoting::Complete);
  EXPECT_EQ(again, flat);
  EXPECT_EQ(againShare, flatShare);
  EXPECT_THROW(rebuilt.predictByOpenCv(test.data(), 1, again.data(), againShare.data()),
               ParameterError);
}

TEST(RandomForest, StoppingOnceDecidedGivesEveryRowTheClassOfAllTheTrees) {
  std::vector<float> rows;
  std::vector<int> labels;
  rings(4000, 21, rows, labels);
  ForestOptions options;
  options.trees = 31;
  RandomForest forest;
  forest.train(rows, 2, labels, 3, options);
  std::vector<float> test;
  std::vector<int> truth;
  rings(5000, 22, test, truth);  // not a multiple of the blocks or lanes
  const std::size_t count = truth.size();
  std::vector<std::uint8_t> complete(count);
  std::vector<std::uint8_t> decided(count);
  std::vector<float> completeShare(count);
  std::vector<float> decidedShare(count);
  forest.predict(test.data(), count, complete.data(), completeShare.data(), 2,
                 ForestVoting::Complete);
  forest.predict(test.data(), count, decided.data(), decidedShare.data(), 2,
                 ForestVoting::UntilDecided);
  EXPECT_EQ(decided, complete);
  std::size_t stoppedEarly = 0;
  for (std::size_t i = 0; i < count; ++i) {
    ASSERT_GE(decidedShare[i], 1.0F / 3.0F) << i;  // the most votes of three classes
    ASSERT_LE(decidedShare[i], 1.0F) << i;
    if (completeShare[i] == 1.0F) {
      ASSERT_EQ(decidedShare[i], 1.0F) << i;  // unanimous among all, so among the walked
    }
    stoppedEarly += decidedShare[i] != completeShare[i] ? 1 : 0;
  }
  // Rows with a split vote that left before the last tree: their share is of fewer trees.
  EXPECT_GT(stoppedEarly, 0U);
}

TEST(RandomForest, TheSameForestWithOneWorkerOrTwo) {
  std::vector<float> rows;
  std::vector<int> labels;
  rings(3000, 5, rows, labels);
  ForestOptions options;
  options.trees = 12;
  options.threads = 1;
  RandomForest one;
  one.train(rows, 2, labels, 3, options);
  options.threads = 2;
  RandomForest two;
  two.train(rows, 2, labels, 3, options);
  ASSERT_EQ(one.nodes().size(), two.nodes().size());
  for (std::size_t n = 0; n < one.nodes().size(); ++n) {
    ASSERT_EQ(one.nodes()[n].feature, two.nodes()[n].feature) << n;
    ASSERT_EQ(one.nodes()[n].threshold, two.nodes()[n].threshold) << n;
    ASSERT_EQ(one.nodes()[n].right, two.nodes()[n].right) << n;
    ASSERT_EQ(one.nodes()[n].label, two.nodes()[n].label) << n;
  }
}

TEST(RandomForest, RefusesTreesThatDoNotEndAtALeaf) {
  // One split on feature 0 at 0.5: left leaf class 0, right leaf class 1.
  const auto leaf = [](std::uint16_t label) {
    ForestNode node;
    node.label = label;
    return node;
  };
  ForestNode split;
  split.feature = 0;
  split.threshold = 0.5F;
  split.right = 2;
  const std::vector<ForestNode> good = {split, leaf(0), leaf(1)};
  const RandomForest forest = RandomForest::fromNodes(good, {0}, 1, 2);
  const float infinity = std::numeric_limits<float>::infinity();
  const std::vector<float> values = {0.2F, 0.5F, 0.7F, -infinity,
                                     std::numeric_limits<float>::quiet_NaN()};
  std::vector<std::uint8_t> predicted(values.size());
  std::vector<float> share(values.size());
  forest.predict(values.data(), values.size(), predicted.data(), share.data());
  // <= goes left; a leaf holds every value (-infinity too); NaN compares false, so goes right.
  EXPECT_EQ(predicted, (std::vector<std::uint8_t>{0, 0, 1, 0, 1}));
  auto loop = good;
  loop[0].right = 0;  // back to itself: a walk that never ends
  EXPECT_THROW(RandomForest::fromNodes(loop, {0}, 1, 2), ParameterError);
  auto outside = good;
  outside[0].right = 3;
  EXPECT_THROW(RandomForest::fromNodes(outside, {0}, 1, 2), ParameterError);
  auto feature = good;
  feature[0].feature = 1;  // only feature 0 exists
  EXPECT_THROW(RandomForest::fromNodes(feature, {0}, 1, 2), ParameterError);
  auto label = good;
  label[2].label = 2;  // classes 0 and 1 only
  EXPECT_THROW(RandomForest::fromNodes(label, {0}, 1, 2), ParameterError);
  EXPECT_THROW(RandomForest::fromNodes(good, {0, 3}, 1, 2), ParameterError);           // empty tree
  EXPECT_THROW(RandomForest::fromNodes({split, leaf(0)}, {0}, 1, 2), ParameterError);  // cut short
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
