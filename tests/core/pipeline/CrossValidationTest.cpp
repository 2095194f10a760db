// Leave-one-block-out cross-validation on three Oakland blocks: each fold is exactly a model
// trained on the other blocks and scored on its own, and the pooled score adds the folds.

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/classify/Evaluation.h"
#include "core/classify/LabelMap.h"
#include "core/classify/MixtureClassifier.h"
#include "core/classify/Training.h"
#include "core/common/Error.h"
#include "core/io/CloudIo.h"
#include "core/pipeline/CrossValidation.h"
#include "core/pipeline/FeaturePipeline.h"
#include "tests/support/TestData.h"

namespace lidarscope::core {
namespace {

TEST(CrossValidation, EachFoldIsTheModelOfTheOtherBlocksScoredOnItsOwn) {
  const std::string mapPath = test::sharedFile("oakland/classes.csv");
  LIDARSCOPE_REQUIRE_SHARED(mapPath);
  std::vector<std::string> paths;
  for (const char* block : {"aj", "ak", "ap"}) {
    paths.push_back(
        test::sharedFile(std::string("oakland/oakland_part3_") + block + ".xyz_label_conf"));
    LIDARSCOPE_REQUIRE_SHARED(paths.back());
  }
  const LabelMap map = LabelMap::read(mapPath);
  AnalysisSettings settings;
  settings.threads = 2;
  std::vector<PointCloud> clouds;
  for (const std::string& path : paths) {
    clouds.push_back(io::readCloud(path).cloud);
  }
  std::vector<FeatureRun> runs(clouds.size());
  std::vector<LabelledBlock> blocks;
  for (std::size_t b = 0; b < clouds.size(); ++b) {
    runs[b].run(clouds[b], settings);
    blocks.push_back({&clouds[b], &runs[b], {}});
  }
  CvOptions cvOptions;
  cvOptions.training.fit.components = 2;
  const TrainingOptions& options = cvOptions.training;
  const CrossValidation cv = crossValidate(blocks, map, cvOptions, settings);
  ASSERT_EQ(cv.folds.size(), 3U);
  // Fold 1 by hand: trained on blocks 0 and 2, classifying block 1.
  TrainingSet training(map, options);
  training.add(clouds[0], runs[0].features(), runs[0].grid().pointVoxel());
  training.add(clouds[2], runs[2].features(), runs[2].grid().pointVoxel());
  const MixtureModel model = training.fit(settings);
  VoxelClasses classes;
  classifyByMixtures(model, runs[1].features(), true, settings.threads, classes);
  Evaluation byHand(map.classes());
  byHand.add(clouds[1], runs[1].grid(), classes, map);
  EXPECT_EQ(cv.folds[1].confusion(), byHand.confusion());
  // The pooled confusion is the folds' sum.
  std::vector<std::vector<std::size_t>> sum = cv.folds[0].confusion();
  for (std::size_t f = 1; f < cv.folds.size(); ++f) {
    for (std::size_t r = 0; r < sum.size(); ++r) {
      for (std::size_t c = 0; c < sum[r].size(); ++c) {
        sum[r][c] += cv.folds[f].confusion()[r][c];
      }
    }
  }
  EXPECT_EQ(cv.pooled.confusion(), sum);
  EXPECT_GT(cv.pooled.macroF1(), 0.5) << "the mixtures learn something on unseen blocks";
  EXPECT_THROW(crossValidate({blocks.front()}, map, cvOptions, settings), ParameterError);
}

TEST(CrossValidation, TheForestSeesEveryRadiusAndRepeatsItself) {
  const std::string mapPath = test::sharedFile("oakland/classes.csv");
  LIDARSCOPE_REQUIRE_SHARED(mapPath);
  std::vector<PointCloud> clouds;
  for (const char* block : {"aj", "ap"}) {
    const std::string path =
        test::sharedFile(std::string("oakland/oakland_part3_") + block + ".xyz_label_conf");
    LIDARSCOPE_REQUIRE_SHARED(path);
    clouds.push_back(io::readCloud(path).cloud);
  }
  const LabelMap map = LabelMap::read(mapPath);
  AnalysisSettings settings;
  settings.threads = 2;
  std::vector<FeatureRun> runs(clouds.size());
  std::vector<FeatureRun> wider;
  wider.reserve(clouds.size());
  std::vector<LabelledBlock> blocks;
  for (std::size_t b = 0; b < clouds.size(); ++b) {
    runs[b].run(clouds[b], settings);
    wider.push_back(runs[b].sharingGrid());
    AnalysisSettings atOne = settings;
    atOne.supportRadius = 1.0;
    wider.back().rerunSupport(atOne);
    blocks.push_back({&clouds[b], &runs[b], {&wider.back().features()}});
  }
  CvOptions options;
  options.classifier = ModelKind::Forest;
  options.training.features = {"linearity", "planarity", "scattering", "verticality"};
  options.forest.trees = 10;
  const CrossValidation first = crossValidate(blocks, map, options, settings);
  const CrossValidation second = crossValidate(blocks, map, options, settings);
  EXPECT_EQ(first.pooled.confusion(), second.pooled.confusion()) << "a seeded forest repeats";
  EXPECT_GT(first.pooled.macroF1(), 0.5);
  // The mixtures see one radius: further radii are refused, not ignored.
  options.classifier = ModelKind::Mixtures;
  EXPECT_THROW(crossValidate(blocks, map, options, settings), ParameterError);
}

}  // namespace
}  // namespace lidarscope::core
