#pragma once
// classify and eval share this: the Oakland-trained mixture model by default, a model file, or the
// threshold classifier (--thresholds LINEAR,SURFACE).

#include <string>

#include "app/cli/ModelOptions.h"
#include "core/classify/ThresholdClassifier.h"
#include "core/pipeline/FeaturePipeline.h"

namespace lidarscope::app {

struct ClassifierChoice {
  ModelOptions model;
  std::string thresholds;  ///< "0.6,0.4"; empty: the mixture model

  /// Settles the settings (a model's own unless overridden) and prepares the classifier.
  void prepare(const AnalysisOptions& analysis, core::AnalysisSettings& settings);
  void classify(const core::FeatureRun& run, int threads, core::VoxelClasses& out) const;
  std::string describe() const;

 private:
  bool m_useThresholds = false;
  core::SaliencyThresholds m_thresholds;
  core::MixtureModel m_mixtures;
};

void addClassifierFlags(CLI::App& command, ClassifierChoice& choice);

}  // namespace lidarscope::app
