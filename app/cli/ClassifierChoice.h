#pragma once
// classify and eval share this: the Oakland-trained mixture model by default, a model file, or the
// threshold classifier (--thresholds LINEAR,SURFACE).

#include <string>

#include "app/cli/ModelOptions.h"
#include "core/classify/ThresholdClassifier.h"
#include "core/pipeline/ClassificationPipeline.h"
#include "core/pipeline/FeaturePipeline.h"
#include "core/scale/ScaleSelection.h"

namespace lidarscope::app {

struct ClassifierChoice {
  ModelOptions model;
  std::string thresholds;  ///< "0.6,0.4"; empty: the mixture model

  /// Settles the settings (a model's own unless overridden) and prepares the classifier.
  void prepare(const AnalysisOptions& analysis, core::AnalysisSettings& settings);
  void classify(const core::FeatureRun& run, int threads, core::VoxelClasses& out) const;
  /// The chosen classifier for the voxel use case (core/pipeline/ClassificationPipeline).
  core::VoxelClassifier voxelClassifier() const;
  std::string describe() const;

  const core::MixtureModel& mixtures() const { return m_mixtures; }
  bool usesPriors() const { return m_mixtures.usePriors; }
  /// The per-point scale selection the model was trained on ("" for voxel-support models).
  const std::string& scaleSelection() const { return m_mixtures.scaleSelection; }
  /// Scale parameters that reproduce the model's training features.
  core::ScaleParameters scaleParameters(int threads) const;
  /// One class per point, whatever features the model needs (voxel support computed into `run`,
  /// or per-point scales into `scales`); `out` is indexed by point.
  void classifyPoints(const core::PointCloud& cloud, const core::AnalysisSettings& settings,
                      core::FeatureRun& run, core::ScaleResult& scales, core::VoxelClasses& out,
                      core::TaskContext& task) const;

 private:
  bool m_useThresholds = false;
  core::SaliencyThresholds m_thresholds;
  core::MixtureModel m_mixtures;
};

void addClassifierFlags(CLI::App& command, ClassifierChoice& choice);

}  // namespace lidarscope::app
