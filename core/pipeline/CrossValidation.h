#pragma once
// Leave-one-block-out cross-validation of the mixture classifier: each labelled block is held out
// once, the mixtures trained on all the others (TrainingSet, the training options given) and
// scored on it. Blocks are neighbouring pieces of one survey (Oakland's seven part3 blocks), so
// a score is for ground the model has not seen, and the folds together say how much a choice of
// features or components depends on the block it was trained on.

#include <vector>

#include "core/classify/Evaluation.h"
#include "core/classify/LabelMap.h"
#include "core/classify/Training.h"
#include "core/pipeline/FeaturePipeline.h"

namespace lidarscope::core {

/// A labelled cloud with its features (a FeatureRun on it, kept for the folds).
struct LabelledBlock {
  const PointCloud* cloud = nullptr;
  const FeatureRun* run = nullptr;
};

struct CrossValidation {
  std::vector<Evaluation> folds;  ///< fold b: trained without block b, scored on it
  Evaluation pooled;              ///< every fold's points in one confusion matrix
  double trainSeconds = 0.0;      ///< all folds' fitting
  double classifySeconds = 0.0;   ///< all folds' classification of the held-out voxels
};

/// Throws ParameterError for fewer than two blocks, or as TrainingSet does (a class with too few
/// samples in some fold's training blocks).
CrossValidation crossValidate(const std::vector<LabelledBlock>& blocks, const LabelMap& map,
                              const TrainingOptions& options, const AnalysisSettings& settings,
                              bool usePriors, TaskContext& task = TaskContext::none());

}  // namespace lidarscope::core
