#include "core/pipeline/CrossValidation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/classify/ModelFeatures.h"
#include "core/classify/VoxelClasses.h"
#include "core/common/Error.h"

namespace lidarscope::core {

namespace {
double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Voxel v's forest row: the model features at each radius side by side (zeros where the
/// support at a radius holds too few points).
void forestRow(const LabelledBlock& block, const ModelFeatures& features, std::uint32_t v,
               Eigen::VectorXd& scratch, float* out) {
  const auto dimension = static_cast<std::size_t>(features.dimension());
  const auto one = [&](const EigenFeature& feature, float* at) {
    if (!feature.valid) {
      std::fill_n(at, dimension, 0.0F);
      return;
    }
    features.evaluate(feature, scratch);
    for (std::size_t i = 0; i < dimension; ++i) {
      at[i] = static_cast<float>(scratch[static_cast<Eigen::Index>(i)]);
    }
  };
  one(block.run->features()[v], out);
  for (std::size_t k = 0; k < block.moreRadii.size(); ++k) {
    one((*block.moreRadii[k])[v], out + (k + 1) * dimension);
  }
}

/// A voxel the forest classifies: one with features at some radius (a voxel too sparse at the
/// smallest radius still has a support at the larger ones).
bool anyRadiusValid(const LabelledBlock& block, std::uint32_t v) {
  if (block.run->features()[v].valid) {
    return true;
  }
  for (const auto* radius : block.moreRadii) {
    if ((*radius)[v].valid) {
      return true;
    }
  }
  return false;
}

/// The forest of `blocks`: each labelled point with a valid voxel is a sample of its class (as
/// for the mixtures), each class capped by a stride.
RandomForest trainForest(const std::vector<LabelledBlock>& blocks, const LabelMap& map,
                         const CvOptions& options) {
  const ModelFeatures features(options.training.features);
  const std::size_t classes = map.classes().size();
  // (block, point) of every usable labelled point, by class.
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> byClass(classes);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const PointCloud& cloud = *blocks[b].cloud;
    const PointField* labels = cloud.findField(options.training.labelField);
    if (labels == nullptr) {
      throw ParameterError("a training block has no '" + options.training.labelField + "' field");
    }
    const auto& pointVoxel = blocks[b].run->grid().pointVoxel();
    for (std::size_t p = 0; p < cloud.size(); ++p) {
      const std::optional<int> label =
          map.classOf(static_cast<std::int64_t>(std::llround(labels->valueAsDouble(p))));
      if (label && anyRadiusValid(blocks[b], pointVoxel[p])) {
        byClass[static_cast<std::size_t>(*label)].emplace_back(static_cast<std::uint32_t>(b),
                                                               static_cast<std::uint32_t>(p));
      }
    }
  }
  const std::size_t width =
      static_cast<std::size_t>(features.dimension()) * (1 + blocks.front().moreRadii.size());
  std::vector<float> rows;
  std::vector<int> labels;
  Eigen::VectorXd scratch;
  for (std::size_t c = 0; c < classes; ++c) {
    const auto& samples = byClass[c];
    const std::size_t count = std::min(samples.size(), options.forest.maxSamplesPerClass);
    for (std::size_t s = 0; s < count; ++s) {
      const auto [b, p] = samples[s * samples.size() / count];
      rows.resize(rows.size() + width);
      forestRow(blocks[b], features, blocks[b].run->grid().pointVoxel()[p], scratch,
                rows.data() + rows.size() - width);
      labels.push_back(static_cast<int>(c));
    }
  }
  RandomForest forest;
  forest.train(rows, static_cast<int>(width), labels, static_cast<int>(classes), options.forest);
  return forest;
}

void classifyByForest(const RandomForest& forest, const LabelledBlock& block,
                      const ModelFeatures& features, const std::vector<std::string>& names,
                      VoxelClasses& out) {
  const std::vector<EigenFeature>& voxels = block.run->features();
  out.names = names;
  out.label.assign(voxels.size(), kUnknownClass);
  out.confidence.assign(voxels.size(), 0.0F);
  const auto width = static_cast<std::size_t>(forest.dimension());
  std::vector<std::uint32_t> valid;
  for (std::size_t v = 0; v < voxels.size(); ++v) {
    if (anyRadiusValid(block, static_cast<std::uint32_t>(v))) {
      valid.push_back(static_cast<std::uint32_t>(v));
    }
  }
  std::vector<float> rows(valid.size() * width);
  Eigen::VectorXd scratch;
  for (std::size_t i = 0; i < valid.size(); ++i) {
    forestRow(block, features, valid[i], scratch, rows.data() + i * width);
  }
  std::vector<std::uint8_t> labels(valid.size());
  std::vector<float> confidence(valid.size());
  forest.predict(rows.data(), valid.size(), labels.data(), confidence.data());
  for (std::size_t i = 0; i < valid.size(); ++i) {
    out.label[valid[i]] = labels[i];
    out.confidence[valid[i]] = confidence[i];
  }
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
  if (options.classifier == CvClassifier::Mixtures && !blocks.front().moreRadii.empty()) {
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
  const ModelFeatures features(options.training.features);
  CrossValidation result{{}, Evaluation(map.classes()), 0.0, 0.0};
  auto start = std::chrono::steady_clock::now();
  RandomForest forest;
  MixtureModel model;
  if (options.classifier == CvClassifier::Forest) {
    forest = trainForest(training, map, options);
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
    if (options.classifier == CvClassifier::Forest) {
      classifyByForest(forest, test, features, map.classes(), classes);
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

}  // namespace lidarscope::core
