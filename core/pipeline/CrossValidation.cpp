#include "core/pipeline/CrossValidation.h"

#include <chrono>

#include "core/common/Error.h"

namespace lidarscope::core {

namespace {
double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

CrossValidation crossValidate(const std::vector<LabelledBlock>& blocks, const LabelMap& map,
                              const TrainingOptions& options, const AnalysisSettings& settings,
                              bool usePriors, TaskContext& task) {
  if (blocks.size() < 2) {
    throw ParameterError("cross-validation needs at least two labelled blocks, got " +
                         std::to_string(blocks.size()));
  }
  CrossValidation result{{}, Evaluation(map.classes()), 0.0, 0.0};
  VoxelClasses classes;
  for (std::size_t heldOut = 0; heldOut < blocks.size(); ++heldOut) {
    task.checkCancelled();
    task.reportProgress(static_cast<double>(heldOut) / static_cast<double>(blocks.size()),
                        "cross-validation");
    auto start = std::chrono::steady_clock::now();
    TrainingSet training(map, options);
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      if (b != heldOut) {
        training.add(*blocks[b].cloud, blocks[b].run->features(),
                     blocks[b].run->grid().pointVoxel());
      }
    }
    const MixtureModel model = training.fit(settings, task);
    result.trainSeconds += secondsSince(start);
    start = std::chrono::steady_clock::now();
    const LabelledBlock& test = blocks[heldOut];
    classifyByMixtures(model, test.run->features(), usePriors, settings.threads, classes, task);
    result.classifySeconds += secondsSince(start);
    Evaluation fold(map.classes());
    fold.add(*test.cloud, test.run->grid(), classes, map, options.labelField);
    result.pooled.add(*test.cloud, test.run->grid(), classes, map, options.labelField);
    result.folds.push_back(std::move(fold));
  }
  task.reportProgress(1.0, "cross-validation");
  return result;
}

}  // namespace lidarscope::core
