#pragma once
// classify and eval share this: the bundled model by default, a model file of any kind (mixtures,
// forest), or the threshold classifier (--thresholds LINEAR,SURFACE).

#include <optional>
#include <string>
#include <vector>

#include "app/cli/ModelOptions.h"
#include "core/classify/ClassifierModel.h"
#include "core/classify/ThresholdClassifier.h"
#include "core/pipeline/ClassificationPipeline.h"
#include "core/pipeline/FeaturePipeline.h"
#include "core/scale/ScaleSelection.h"

namespace lidarscope::app {

struct ClassifierChoice {
  ModelOptions model;
  std::string thresholds;  ///< "0.6,0.4"; empty: the model

  /// Settles the settings (a model's own unless overridden) and prepares the classifier.
  void prepare(const AnalysisOptions& analysis, core::AnalysisSettings& settings);
  /// The chosen classifier for the voxel use case (core/pipeline/ClassificationPipeline); a
  /// forest reads `inputs` (modelInputs() of the run).
  core::VoxelClassifier voxelClassifier(const core::ModelInputs* inputs = nullptr) const;
  /// What the model needs on `run` beyond its features (a forest's further radii and context;
  /// `tile`: the run is a batch tile's, core::prepareModelInputs).
  core::ModelInputs modelInputs(const core::FeatureRun& run, core::TaskContext& task,
                                const core::TileComponents* tile = nullptr) const;
  std::string describe() const;

  /// The model's forest when it reads the component context (a batch's tiles join it), else null.
  const core::ForestModel* forestReadingComponents() const;
  /// The model (null for the thresholds).
  const core::ClassifierModel* classifierModel() const { return m_model ? &*m_model : nullptr; }
  /// The radii the model's features need beyond the analysis radius (a forest's further radii;
  /// empty for the mixtures and thresholds): FeatureRun::setFurtherRadii.
  std::vector<double> furtherRadii() const;
  /// The per-point scale selection the model was trained on ("" for voxel-support models).
  const std::string& scaleSelection() const;
  /// Scale parameters that reproduce the model's training features (mixtures only).
  core::ScaleParameters scaleParameters(int threads) const;
  /// Per-point classes of a model trained at selected scales, from `scales` (selectScales of
  /// scaleParameters()).
  void classifyScales(const core::ScaleResult& scales, int threads, core::VoxelClasses& out,
                      core::TaskContext& task) const;
  /// One class per point, whatever features the model needs (voxel support computed into `run`
  /// and its further radii, or per-point scales into `scales`); `out` is indexed by point.
  void classifyPoints(const core::PointCloud& cloud, const core::AnalysisSettings& settings,
                      core::FeatureRun& run, core::ScaleResult& scales, core::VoxelClasses& out,
                      core::TaskContext& task) const;

 private:
  bool m_useThresholds = false;
  core::SaliencyThresholds m_thresholds;
  std::optional<core::ClassifierModel> m_model;
};

void addClassifierFlags(CLI::App& command, ClassifierChoice& choice);

}  // namespace lidarscope::app
