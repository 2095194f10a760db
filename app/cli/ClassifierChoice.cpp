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
    if (std::sscanf(thresholds.c_str(), "%lf%c%lf", &linear, &comma, &surface) != 3 ||
        comma != ',') {
      throw core::ParameterError("--thresholds wants LINEARITY,PLANARITY such as 0.6,0.4, got '" +
                                 thresholds + "'");
    }
    m_thresholds = {linear, surface};
    m_thresholds.validate();
    return;
  }
  m_mixtures = loadModel(model, analysis, settings);
}

core::VoxelClassifier ClassifierChoice::voxelClassifier() const {
  core::VoxelClassifier classifier;
  classifier.model = m_useThresholds ? nullptr : &m_mixtures;
  classifier.usePriors = m_mixtures.usePriors;
  classifier.thresholds = m_thresholds;
  return classifier;
}

void ClassifierChoice::classify(const core::FeatureRun& run, int threads,
                                core::VoxelClasses& out) const {
  core::classifyVoxels(run, voxelClassifier(), threads, out);
}

core::ScaleParameters ClassifierChoice::scaleParameters(int threads) const {
  core::ScaleParameters p;
  p.method = core::parseScaleMethod(m_mixtures.scaleSelection);
  p.mitra.sensorNoise = m_mixtures.sensorNoise;
  p.refineByPredictedError = m_mixtures.refineScales;
  p.kMax = m_mixtures.scaleKMax;
  p.fixedRadius = m_mixtures.supportRadius;
  p.threads = threads;
  return p;
}

void ClassifierChoice::classifyPoints(const core::PointCloud& cloud,
                                      const core::AnalysisSettings& settings, core::FeatureRun& run,
                                      core::ScaleResult& scales, core::VoxelClasses& out,
                                      core::TaskContext& task) const {
  if (!m_useThresholds && !scaleSelection().empty()) {
    scales = core::selectScales(cloud, scaleParameters(settings.threads), task);
    core::classifyByMixtures(m_mixtures, scales.features, m_mixtures.usePriors, settings.threads,
                             out, task);
    return;
  }
  run.run(cloud, settings, task);
  core::VoxelClasses voxels;
  classify(run, settings.threads, voxels);
  out.names = voxels.names;
  const auto& pointVoxel = run.grid().pointVoxel();
  out.label.resize(cloud.size());
  out.confidence.resize(cloud.size());
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    out.label[p] = voxels.label[pointVoxel[p]];
    out.confidence[p] = voxels.confidence[pointVoxel[p]];
  }
}

std::string ClassifierChoice::describe() const {
  if (m_useThresholds) {
    return "thresholds " + thresholds;
  }
  return "mixtures " + (model.model.empty() ? defaultModelPath() : model.model) +
         (m_mixtures.usePriors ? " (MAP)" : " (ML)") +
         (scaleSelection().empty() ? "" : ", features at " + scaleSelection() + " scales");
}

}  // namespace lidarscope::app
