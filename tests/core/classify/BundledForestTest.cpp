// The bundled default model (resources/models/oakland_geometric_forest.json): the forest that the
// code's defaults grow on Oakland part3_an, node for node, and on the six other part3 blocks at
// or above the issue's figures, which beat the scikit-learn forest peer (macro-F1 0.772, linear
// F1 0.471; docs/benchmarks.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/classify/Evaluation.h"
#include "core/classify/ForestModel.h"
#include "core/classify/ForestTraining.h"
#include "core/classify/LabelMap.h"
#include "core/common/Resources.h"
#include "core/io/CloudIo.h"
#include "core/pipeline/ClassificationPipeline.h"
#include "core/pipeline/CrossValidation.h"
#include "tests/support/TestData.h"

namespace lidarscope::core {
namespace {

/// What a forest reads of a cloud: the model's radii and column context.
CvOptions featuresOf(const ForestModel& model) {
  CvOptions options;
  options.classifier = ModelKind::Forest;
  options.radii = model.radii;
  options.context = model.context;
  return options;
}

TEST(BundledForest, IsWhatTheDefaultsGrowOnOaklandAn) {
  const std::string train = test::sharedFile("oakland/oakland_part3_an.xyz_label_conf");
  const std::string mapPath = test::sharedFile("oakland/classes.csv");
  LIDARSCOPE_REQUIRE_SHARED(train);
  LIDARSCOPE_REQUIRE_SHARED(mapPath);
  const ForestModel bundled = ForestModel::load(defaultModelPath());
  EXPECT_EQ(bundled.radii, ForestModel::defaultRadii());
  EXPECT_EQ(bundled.features.size() + bundled.contextFeatures.size(),
            ForestModel::defaultFeatures().size());
  const LabelMap map = LabelMap::read(mapPath);
  const auto read = io::readCloud(train);
  const AnalysisSettings settings = bundled.trainedSettings();
  BlockFeatures block;
  block.compute(read.cloud, featuresOf(bundled), settings);
  ForestTrainingSet training(map, ForestModel::defaultFeatures());
  training.add(read.cloud, block.inputs.forestInputs(block.run), block.run.grid().pointVoxel());
  const ForestModel grown = training.fit(settings, bundled.radii, ForestOptions{}, bundled.context);
  EXPECT_EQ(grown.classNames, bundled.classNames);
  EXPECT_EQ(grown.trainingSamples, bundled.trainingSamples);
  ASSERT_EQ(grown.forest.roots(), bundled.forest.roots());
  ASSERT_EQ(grown.forest.nodes().size(), bundled.forest.nodes().size());
  for (std::size_t n = 0; n < grown.forest.nodes().size(); ++n) {
    const ForestNode& a = grown.forest.nodes()[n];
    const ForestNode& b = bundled.forest.nodes()[n];
    ASSERT_EQ(a.feature, b.feature) << "node " << n;
    ASSERT_EQ(a.threshold, b.threshold) << "node " << n;  // saved exactly
    ASSERT_EQ(a.right, b.right) << "node " << n;
    ASSERT_EQ(a.label, b.label) << "node " << n;
  }
}

TEST(BundledForest, ReachesTheIssuesFiguresOnTheOtherSixBlocks) {
  const std::string mapPath = test::sharedFile("oakland/classes.csv");
  LIDARSCOPE_REQUIRE_SHARED(mapPath);
  const ForestModel model = ForestModel::load(defaultModelPath());
  const LabelMap map = LabelMap::read(mapPath);
  Evaluation evaluation(map.classes());
  for (const char* name : {"aj", "ak", "al", "am", "ao", "ap"}) {
    const std::string path =
        test::sharedFile(std::string("oakland/oakland_part3_") + name + ".xyz_label_conf");
    LIDARSCOPE_REQUIRE_SHARED(path);
    const auto read = io::readCloud(path);
    BlockFeatures block;
    block.compute(read.cloud, featuresOf(model), model.trainedSettings());
    VoxelClassifier classifier;
    classifier.forest = &model;
    classifier.inputs = &block.inputs;
    VoxelClasses classes;
    classifyVoxels(block.run, classifier, 0, classes);
    evaluation.add(read.cloud, block.run.grid(), classes, map);
  }
  const auto linear = static_cast<std::size_t>(
      std::find(map.classes().begin(), map.classes().end(), "linear") - map.classes().begin());
  EXPECT_GE(evaluation.macroF1(), 0.80);
  EXPECT_GE(evaluation.score(linear).f1, 0.55);
}

}  // namespace
}  // namespace lidarscope::core
