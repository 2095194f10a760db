#pragma once
// A classifier model file of any kind: Lalonde et al.'s Gaussian mixtures (one radius) or a random
// forest over the features at several radii. What the CLI's classify and eval, the window and
// playback hold, so that each handles every kind; the file's "format" key says which it is.

#include <string>
#include <variant>
#include <vector>

#include "core/classify/ForestModel.h"
#include "core/classify/MixtureClassifier.h"

namespace lidarscope::core {

enum class ModelKind { Mixtures, Forest };

/// "mixtures" or "forest" (what train --classifier takes).
std::string modelKindName(ModelKind kind);
/// Throws ParameterError for another name.
ModelKind parseModelKind(const std::string& name);

class ClassifierModel {
 public:
  ClassifierModel(MixtureModel mixtures) : m_model(std::move(mixtures)) {}  // NOLINT: a model
  ClassifierModel(ForestModel forest) : m_model(std::move(forest)) {}       // NOLINT: a model

  /// Reads either kind. Throws IoError naming the file and what is wrong.
  static ClassifierModel load(const std::string& path);
  void save(const std::string& path) const;

  ModelKind kind() const {
    return std::holds_alternative<ForestModel>(m_model) ? ModelKind::Forest : ModelKind::Mixtures;
  }
  /// Null unless the model is of that kind.
  const MixtureModel* mixtures() const { return std::get_if<MixtureModel>(&m_model); }
  MixtureModel* mixtures() { return std::get_if<MixtureModel>(&m_model); }
  const ForestModel* forest() const { return std::get_if<ForestModel>(&m_model); }

  const std::vector<std::string>& classNames() const;
  /// Every feature in a row's order (a forest's context features after those at its radii).
  std::vector<std::string> features() const;
  /// The support radii its features are taken at; the first is the analysis's radius.
  std::vector<double> radii() const;
  /// radii() after the first: what FeatureRun::setFurtherRadii takes (empty for mixtures).
  std::vector<double> furtherRadii() const;
  /// Per-point scale selection the features come from ("" for voxel supports; mixtures only).
  const std::string& scaleSelection() const;
  std::vector<std::string> mismatches(const AnalysisSettings& settings) const;
  AnalysisSettings trainedSettings(AnalysisSettings base = {}) const;
  /// "mixtures (MAP)", "random forest, 100 trees at 0.2/0.4/0.8/1.6 m".
  std::string describe() const;

 private:
  std::variant<MixtureModel, ForestModel> m_model;
};

}  // namespace lidarscope::core
