#include "app/cli/ClassifierChoice.h"

#include <cstdio>

#include "core/common/Error.h"

namespace lidarscope::app {

void addClassifierFlags(CLI::App& command, ClassifierChoice& choice) {
  addModelFlags(command, choice.model);
  command.add_option("--thresholds", choice.thresholds,
                     "Threshold classifier instead of a model: LINEARITY,PLANARITY (e.g. 0.6,0.4)");
}

void ClassifierChoice::prepare(const AnalysisOptions& analysis, core::AnalysisSettings& settings) {
  m_useThresholds = !thresholds.empty();
  if (m_useThresholds) {
    double linear = 0.0;
    double surface = 0.0;
    char comma = 0;
    if (std::sscanf(thresholds.c_str(), "%lf%c%lf", &linear, &comma, &surface) != 3 || comma != ',') {
      throw core::ParameterError("--thresholds wants LINEARITY,PLANARITY such as 0.6,0.4, got '" + thresholds + "'");
    }
    m_thresholds = {linear, surface};
    m_thresholds.validate();
    return;
  }
  m_mixtures = loadModel(model, analysis, settings);
}

void ClassifierChoice::classify(const core::FeatureRun& run, int threads, core::VoxelClasses& out) const {
  if (m_useThresholds) {
    core::classifyByThresholds(run.features(), m_thresholds, threads, out);
  } else {
    core::classifyByMixtures(m_mixtures, run.features(), m_mixtures.usePriors, threads, out);
  }
}

std::string ClassifierChoice::describe() const {
  if (m_useThresholds) {
    return "thresholds " + thresholds;
  }
  return "mixtures " + (model.model.empty() ? defaultModelPath() : model.model) + (m_mixtures.usePriors ? " (MAP)" : " (ML)");
}

}  // namespace lidarscope::app
