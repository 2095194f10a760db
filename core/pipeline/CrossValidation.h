#pragma once
// Leave-one-block-out cross-validation of a voxel classifier: each labelled block is held out
// once, the classifier trained on all the others and scored on it: the Gaussian mixtures
// (TrainingSet, the training options given), or a random forest on the features at one or more
// radii. Blocks are neighbouring pieces of one survey (Oakland's seven part3 blocks), so
// a score is for ground the model has not seen, and the folds together say how much a choice of
// features or components depends on the block it was trained on.

#include <optional>
#include <vector>

#include "core/classify/ClassifierModel.h"
#include "core/classify/Evaluation.h"
#include "core/classify/LabelMap.h"
#include "core/classify/RandomForest.h"
#include "core/classify/Training.h"
#include "core/pipeline/ClassificationPipeline.h"
#include "core/pipeline/FeaturePipeline.h"

namespace lidarscope::core {

/// A labelled cloud with its features (a FeatureRun on it, kept for the folds) and, for the
/// forest, the same voxels' features at further radii (on its grid) and their column context.
struct LabelledBlock {
  const PointCloud* cloud = nullptr;
  const FeatureRun* run = nullptr;
  std::vector<const std::vector<EigenFeature>*> moreRadii;
  const VoxelContext* context = nullptr;
};

struct CvOptions {
  ModelKind classifier = ModelKind::Mixtures;
  /// The features (named as for the mixtures) and, for the mixtures, how they are fitted. The
  /// forest sees these features at the run's radius and at each of moreRadii, side by side, and
  /// the context features among them once.
  TrainingOptions training;
  ForestOptions forest;
  /// The forest's radii (the run's, then each of moreRadii's), recorded in its model; empty: the
  /// settings' radius for all.
  std::vector<double> radii;
  ColumnContextOptions context;  ///< forest: how the blocks' context was computed
  bool usePriors = true;         ///< mixtures: MAP, else ML
};

struct CrossValidation {
  std::vector<Evaluation> folds;  ///< fold b: trained without block b, scored on it
  Evaluation pooled;              ///< every fold's points in one confusion matrix
  double trainSeconds = 0.0;      ///< all folds' fitting
  double classifySeconds = 0.0;   ///< all folds' classification of the held-out voxels
};

/// Trains once on `training` and scores each of `tests` (folds[i] for tests[i]): one protocol
/// fixed by hand, such as training on Oakland's part3_an and scoring the other blocks.
CrossValidation trainAndScore(const std::vector<LabelledBlock>& training,
                              const std::vector<LabelledBlock>& tests, const LabelMap& map,
                              const CvOptions& options, const AnalysisSettings& settings,
                              TaskContext& task = TaskContext::none());

/// Throws ParameterError for fewer than two blocks, or as TrainingSet does (a class with too few
/// samples in some fold's training blocks).
CrossValidation crossValidate(const std::vector<LabelledBlock>& blocks, const LabelMap& map,
                              const CvOptions& options, const AnalysisSettings& settings,
                              TaskContext& task = TaskContext::none());

/// A labelled cloud's features as `options` train on them: the run at the settings and, for the
/// forest, its further radii and column context. What each block of `eval --cv`, `train` and the
/// window's training holds while the folds run.
struct BlockFeatures {
  FeatureRun run;
  ModelInputs inputs;

  void compute(const PointCloud& cloud, const CvOptions& options, const AnalysisSettings& settings,
               TaskContext& task = TaskContext::none());
  /// `cloud` (the one computed, which must outlive the block) with these features.
  LabelledBlock block(const PointCloud& cloud) const;
};

/// A model trained on one labelled cloud, and the leave-one-strip-out scores of the same training
/// on the cloud cut into strips (stripsOf): what the window's Train shows before the model is
/// used.
struct CloudTraining {
  std::optional<ClassifierModel> model;
  CrossValidation cv;
};

/// Trains options.classifier on every labelled point of `cloud` (label field
/// options.training.labelField) and cross-validates it over `strips` strips. A forest takes its
/// radii from options.radii (the first must be settings.supportRadius) and its context from
/// options.context. Throws ParameterError as crossValidate and the training do.
CloudTraining trainOnCloud(const PointCloud& cloud, const LabelMap& map, const CvOptions& options,
                           const AnalysisSettings& settings, std::size_t strips,
                           TaskContext& task = TaskContext::none());

}  // namespace lidarscope::core
