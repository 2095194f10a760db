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
  m_model = loadModel(model, analysis, settings);
}

core::VoxelClassifier ClassifierChoice::voxelClassifier(const core::ModelInputs* inputs) const {
  core::VoxelClassifier classifier;
  classifier.thresholds = m_thresholds;
  if (m_useThresholds) {
    return classifier;
  }
  classifier.mixtures = m_model->mixtures();
  classifier.forest = m_model->forest();
  classifier.inputs = inputs;
  classifier.usePriors = classifier.mixtures == nullptr || classifier.mixtures->usePriors;
  return classifier;
}

core::ModelInputs ClassifierChoice::modelInputs(const core::FeatureRun& run,
                                                core::TaskContext& task,
                                                const core::TileComponents* tile) const {
  return core::prepareModelInputs(run, m_useThresholds ? nullptr : m_model->forest(), task, tile);
}

const core::ForestModel* ClassifierChoice::forestReadingComponents() const {
  const core::ForestModel* forest = m_useThresholds ? nullptr : m_model->forest();
  return forest != nullptr && forest->readsComponentContext() ? forest : nullptr;
}

std::vector<double> ClassifierChoice::furtherRadii() const {
  return m_useThresholds ? std::vector<double>{} : m_model->furtherRadii();
}

const std::string& ClassifierChoice::scaleSelection() const {
  static const std::string kNone;
  return m_useThresholds ? kNone : m_model->scaleSelection();
}

core::ScaleParameters ClassifierChoice::scaleParameters(int threads) const {
  const core::MixtureModel& mixtures = *m_model->mixtures();
  core::ScaleParameters p;
  p.method = core::parseScaleMethod(mixtures.scaleSelection);
  p.mitra.sensorNoise = mixtures.sensorNoise;
  p.refineByPredictedError = mixtures.refineScales;
  p.kMax = mixtures.scaleKMax;
  p.fixedRadius = mixtures.supportRadius;
  p.threads = threads;
  return p;
}

void ClassifierChoice::classifyScales(const core::ScaleResult& scales, int threads,
                                      core::VoxelClasses& out, core::TaskContext& task) const {
  const core::MixtureModel& mixtures = *m_model->mixtures();
  core::classifyByMixtures(mixtures, scales.features, mixtures.usePriors, threads, out, task);
}

void ClassifierChoice::classifyPoints(const core::PointCloud& cloud,
                                      const core::AnalysisSettings& settings, core::FeatureRun& run,
                                      core::ScaleResult& scales, core::VoxelClasses& out,
                                      core::TaskContext& task) const {
  if (!scaleSelection().empty()) {
    scales = core::selectScales(cloud, scaleParameters(settings.threads), task);
    classifyScales(scales, settings.threads, out, task);
    return;
  }
  run.setFurtherRadii(furtherRadii());
  run.run(cloud, settings, task);
  const core::ModelInputs inputs = modelInputs(run, task);
  core::VoxelClasses voxels;
  core::classifyVoxels(run, voxelClassifier(&inputs), settings.threads, voxels, task);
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
  return m_model->describe() + " " + model.path();
}

}  // namespace lidarscope::app
