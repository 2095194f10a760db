#include "core/pipeline/CrossValidation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/classify/ForestTraining.h"
#include "core/classify/VoxelClasses.h"
#include "core/cloud/CloudSubset.h"
#include "core/common/Error.h"

namespace lidarscope::core {

namespace {
double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The block's features at every radius (its run's first) and its context.
ForestInputs inputsOf(const LabelledBlock& block) {
  FeaturesByRadius radii = {&block.run->features()};
  radii.insert(radii.end(), block.moreRadii.begin(), block.moreRadii.end());
  return {radii, block.context};
}

ForestModel trainForest(const std::vector<LabelledBlock>& blocks, const LabelMap& map,
                        const CvOptions& options, const AnalysisSettings& settings) {
  ForestTrainingSet set(map, options.training.features, options.training.labelField);
  for (const LabelledBlock& block : blocks) {
    set.add(*block.cloud, inputsOf(block), block.run->grid().pointVoxel());
  }
  std::vector<double> radii = options.radii;
  if (radii.empty()) {
    radii.assign(1 + blocks.front().moreRadii.size(), settings.supportRadius);
  }
  return set.fit(settings, radii, options.forest, options.context);
}
}  // namespace

namespace {
void checkBlocks(const std::vector<LabelledBlock>& blocks, const CvOptions& options) {
  for (const LabelledBlock& block : blocks) {
    if (block.moreRadii.size() != blocks.front().moreRadii.size()) {
      throw ParameterError("every block needs its features at the same radii");
    }
    for (const auto* radius : block.moreRadii) {
      if (radius->size() != block.run->features().size()) {
        throw ParameterError("the features at further radii are of another grid");
      }
    }
  }
  if (options.classifier == ModelKind::Mixtures && !blocks.front().moreRadii.empty()) {
    throw ParameterError("the mixtures see one radius: further radii are the forest's");
  }
}

/// Adds every count of `from` to `to` (same classes).
void addCounts(const Evaluation& from, Evaluation& to) {
  const auto& confusion = from.confusion();
  for (std::size_t truth = 0; truth < confusion.size(); ++truth) {
    for (std::size_t predicted = 0; predicted < confusion[truth].size(); ++predicted) {
      to.count(truth, predicted, confusion[truth][predicted]);
    }
  }
}
}  // namespace

CrossValidation trainAndScore(const std::vector<LabelledBlock>& training,
                              const std::vector<LabelledBlock>& tests, const LabelMap& map,
                              const CvOptions& options, const AnalysisSettings& settings,
                              TaskContext& task) {
  if (training.empty() || tests.empty()) {
    throw ParameterError("training needs labelled blocks to train on and to score");
  }
  std::vector<LabelledBlock> all = training;
  all.insert(all.end(), tests.begin(), tests.end());
  checkBlocks(all, options);
  CrossValidation result{{}, Evaluation(map.classes()), 0.0, 0.0};
  auto start = std::chrono::steady_clock::now();
  ForestModel forest;
  MixtureModel model;
  if (options.classifier == ModelKind::Forest) {
    forest = trainForest(training, map, options, settings);
  } else {
    TrainingSet set(map, options.training);
    for (const LabelledBlock& block : training) {
      set.add(*block.cloud, block.run->features(), block.run->grid().pointVoxel());
    }
    model = set.fit(settings, task);
  }
  result.trainSeconds = secondsSince(start);
  VoxelClasses classes;
  for (const LabelledBlock& test : tests) {
    task.checkCancelled();
    start = std::chrono::steady_clock::now();
    if (options.classifier == ModelKind::Forest) {
      classifyByForest(forest, inputsOf(test), settings.threads, classes, task);
    } else {
      classifyByMixtures(model, test.run->features(), options.usePriors, settings.threads, classes,
                         task);
    }
    result.classifySeconds += secondsSince(start);
    Evaluation scored(map.classes());
    scored.add(*test.cloud, test.run->grid(), classes, map, options.training.labelField);
    addCounts(scored, result.pooled);
    result.folds.push_back(std::move(scored));
  }
  return result;
}

CrossValidation crossValidate(const std::vector<LabelledBlock>& blocks, const LabelMap& map,
                              const CvOptions& options, const AnalysisSettings& settings,
                              TaskContext& task) {
  if (blocks.size() < 2) {
    throw ParameterError("cross-validation needs at least two labelled blocks, got " +
                         std::to_string(blocks.size()));
  }
  checkBlocks(blocks, options);
  CrossValidation result{{}, Evaluation(map.classes()), 0.0, 0.0};
  for (std::size_t heldOut = 0; heldOut < blocks.size(); ++heldOut) {
    task.reportProgress(static_cast<double>(heldOut) / static_cast<double>(blocks.size()),
                        "cross-validation");
    std::vector<LabelledBlock> others = blocks;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(heldOut));
    CrossValidation fold = trainAndScore(others, {blocks[heldOut]}, map, options, settings, task);
    result.trainSeconds += fold.trainSeconds;
    result.classifySeconds += fold.classifySeconds;
    addCounts(fold.pooled, result.pooled);
    result.folds.push_back(std::move(fold.folds.front()));
  }
  task.reportProgress(1.0, "cross-validation");
  return result;
}

void BlockFeatures::compute(const PointCloud& cloud, const CvOptions& options,
                            const AnalysisSettings& settings, TaskContext& task) {
  const bool forest = options.classifier == ModelKind::Forest;
  const std::vector<double> further =
      !forest || options.radii.empty()
          ? std::vector<double>{}
          : std::vector<double>(options.radii.begin() + 1, options.radii.end());
  run.setFurtherRadii(further);
  run.run(cloud, settings, task);
  if (forest) {
    inputs = prepareModelInputs(run, further, &options.context, task);
  }
}

LabelledBlock BlockFeatures::block(const PointCloud& cloud) const {
  const FeaturesByRadius all = inputs.forestInputs(run).radii;
  return {&cloud, &run, {all.begin() + 1, all.end()}, inputs.context ? &*inputs.context : nullptr};
}

CloudTraining trainOnCloud(const PointCloud& cloud, const LabelMap& map, const CvOptions& given,
                           const AnalysisSettings& settings, std::size_t strips,
                           TaskContext& task) {
  CvOptions options = given;
  if (options.classifier == ModelKind::Forest && options.radii.empty()) {
    options.radii = {settings.supportRadius};
  }
  if (options.classifier == ModelKind::Forest && options.radii.front() != settings.supportRadius) {
    throw ParameterError("the forest's first radius must be the analysis radius");
  }
  const std::vector<PointCloud> parts = stripsOf(cloud, strips, {options.training.labelField});
  std::vector<BlockFeatures> features(parts.size());
  std::vector<LabelledBlock> blocks;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    features[p].compute(parts[p], options, settings, task);
    blocks.push_back(features[p].block(parts[p]));
  }
  CloudTraining result{std::nullopt, crossValidate(blocks, map, options, settings, task)};
  BlockFeatures whole;
  whole.compute(cloud, options, settings, task);
  const std::vector<LabelledBlock> all = {whole.block(cloud)};
  if (options.classifier == ModelKind::Forest) {
    result.model = trainForest(all, map, options, settings);
  } else {
    TrainingSet set(map, options.training);
    set.add(cloud, whole.run.features(), whole.run.grid().pointVoxel());
    MixtureModel model = set.fit(settings, task);
    model.usePriors = options.usePriors;
    result.model = std::move(model);
  }
  return result;
}

}  // namespace lidarscope::core
