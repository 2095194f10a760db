// The forest model file: what is saved is what is loaded (the same trees, the same classes for the
// same features), a bad file is refused with its name and what is wrong, and either kind of model
// file loads as a ClassifierModel of its kind.

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "core/classify/ClassifierModel.h"
#include "core/classify/ForestModel.h"
#include "core/common/Error.h"
#include "core/common/Resources.h"
#include "tests/support/TestData.h"

namespace lidarscope::core {
namespace {

/// Voxel features whose linearity decides the class (0: below 0.5), at two radii, plus a context.
std::vector<EigenFeature> features(std::size_t count, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(0.0F, 1.0F);
  std::vector<EigenFeature> out(count);
  for (EigenFeature& f : out) {
    f.lambda[0] = 1.0F;
    f.lambda[1] = unit(random);
    f.lambda[2] = f.lambda[1] * unit(random);
    f.supportPoints = 10;
    f.valid = unit(random) > 0.05F;  // some voxels too sparse
  }
  return out;
}

ForestModel trainedModel() {
  ForestModel model;
  model.classNames = {"low", "high"};
  model.features = {"linearity", "planarity"};
  model.radii = {0.4, 0.8};
  const std::vector<EigenFeature> small = features(2000, 1);
  const std::vector<EigenFeature> large = features(2000, 2);
  const ForestInputs inputs{{&small, &large}, nullptr};
  const ForestRows rows(model, inputs);
  std::vector<float> values;
  std::vector<int> labels;
  for (std::size_t v = 0; v < small.size(); ++v) {
    values.resize(values.size() + static_cast<std::size_t>(rows.width()));
    rows.row(v, values.data() + values.size() - static_cast<std::size_t>(rows.width()));
    labels.push_back(featureValue(small[v], Feature::Linearity) < 0.5 ? 0 : 1);
  }
  ForestOptions options;
  options.trees = 8;
  model.options = options;
  model.forest.train(values, rows.width(), labels, 2, options);
  return model;
}

TEST(ForestModel, SavedAndLoadedClassifiesTheSame) {
  const ForestModel model = trainedModel();
  const std::string path = test::makeTempDir() + "/forest.json";
  model.save(path);
  const ForestModel loaded = ForestModel::load(path);
  EXPECT_EQ(loaded.classNames, model.classNames);
  EXPECT_EQ(loaded.features, model.features);
  EXPECT_EQ(loaded.radii, model.radii);
  ASSERT_EQ(loaded.forest.nodes().size(), model.forest.nodes().size());
  for (std::size_t n = 0; n < model.forest.nodes().size(); ++n) {
    ASSERT_EQ(loaded.forest.nodes()[n].threshold, model.forest.nodes()[n].threshold) << n;
  }
  const std::vector<EigenFeature> small = features(3000, 3);
  const std::vector<EigenFeature> large = features(3000, 4);
  VoxelClasses before;
  VoxelClasses after;
  classifyByForest(model, {{&small, &large}, nullptr}, 2, before);
  classifyByForest(loaded, {{&small, &large}, nullptr}, 1, after);
  EXPECT_EQ(after.label, before.label);
  EXPECT_EQ(after.confidence, before.confidence);
  std::size_t right = 0;
  std::size_t unknown = 0;
  for (std::size_t v = 0; v < small.size(); ++v) {
    if (!small[v].valid && !large[v].valid) {
      EXPECT_EQ(before.label[v], kUnknownClass);
      ++unknown;
    } else if (small[v].valid) {
      right += before.label[v] == (featureValue(small[v], Feature::Linearity) < 0.5 ? 0 : 1);
    }
  }
  EXPECT_GT(right, 9 * (small.size() - unknown) / 10) << "the forest learnt the threshold";
  // Inputs that do not fit: one radius short.
  EXPECT_THROW(classifyByForest(model, {{&small}, nullptr}, 1, after), ParameterError);
  // As a ClassifierModel: its kind, radii and settings.
  const ClassifierModel any = ClassifierModel::load(path);
  EXPECT_EQ(any.kind(), ModelKind::Forest);
  EXPECT_EQ(any.radii(), model.radii);
  EXPECT_EQ(any.furtherRadii(), std::vector<double>(model.radii.begin() + 1, model.radii.end()));
  EXPECT_EQ(any.trainedSettings().supportRadius, 0.4);
  EXPECT_TRUE(any.mismatches(any.trainedSettings()).empty());
  EXPECT_EQ(ClassifierModel::load(defaultModelPath()).kind(), ModelKind::Forest);
  EXPECT_EQ(ClassifierModel::load(mixturesModelPath()).kind(), ModelKind::Mixtures);
  EXPECT_TRUE(ClassifierModel::load(mixturesModelPath()).furtherRadii().empty());
}

TEST(ForestModel, ABadFileIsRefusedWithItsNameAndWhy) {
  const ForestModel model = trainedModel();
  const std::string dir = test::makeTempDir();
  model.save(dir + "/good.json");
  std::stringstream text;
  text << std::ifstream(dir + "/good.json").rdbuf();
  const std::string good = text.str();
  const auto refused = [&](const std::string& content, const std::string& why) {
    const std::string path = dir + "/bad.json";
    std::ofstream(path) << content;
    try {
      ClassifierModel::load(path);
      ADD_FAILURE() << "loaded: " << why;
    } catch (const IoError& error) {
      EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find(why), std::string::npos) << error.what();
    }
  };
  refused(good.substr(0, good.size() / 2), "not a JSON model file");
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  refused(replaced("\"lidarscope-forest\"", "\"lidarscope-other\""), "lidarscope-gmm");
  refused(replaced("\"radii\":[0.4,0.8]", "\"radii\":[0.4,-0.8]"), "must be positive");
  refused(replaced("\"right\":[", "\"right\":[0,"), "differ in length");
  refused(replaced("\"linearity\"", "\"straightness\""), "straightness");
  refused(replaced("\"version\":1", "\"version\":7"), "version 7");
}

}  // namespace
}  // namespace lidarscope::core
