#include "core/classify/ModelFeatures.h"

#include <cmath>

#include "core/common/Error.h"

namespace lidarscope::core {

namespace {
constexpr std::string_view kLogPrefix = "log_";
constexpr double kLogOffset = 1e-9;
constexpr std::string_view kSupportPoints = "support_points";
}  // namespace

ModelFeatures::ModelFeatures(std::vector<std::string> names) : m_names(std::move(names)) {
  if (m_names.empty()) {
    throw ParameterError("a classifier needs at least one feature");
  }
  for (const std::string& name : m_names) {
    std::string_view base = name;
    const bool log = base.substr(0, kLogPrefix.size()) == kLogPrefix;
    if (log) {
      base.remove_prefix(kLogPrefix.size());
    }
    bool found = base == kSupportPoints;
    if (found) {  // the support's point count: the density around the voxel
      m_features.push_back(Feature::Lambda0);
      m_log.push_back(log);
      m_supportPoints.push_back(true);
    }
    for (int f = 0; f < kFeatureCount && !found; ++f) {
      if (featureName(static_cast<Feature>(f)) == base) {
        m_features.push_back(static_cast<Feature>(f));
        m_log.push_back(log);
        m_supportPoints.push_back(false);
        found = true;
      }
    }
    if (!found) {
      throw ParameterError("unknown classifier feature '" + name + "'");
    }
  }
}

std::vector<std::string> ModelFeatures::defaultNames() {
  return {"log_saliency_scatter", "log_saliency_linear", "log_saliency_surface", "verticality"};
}

template <typename Store>
void ModelFeatures::evaluateInto(const EigenFeature& feature, Store&& store) const {
  // Every feature at once when the model reads several: their shared terms computed once.
  float all[kFeatureCount];
  const bool together = m_features.size() > 2;
  if (together) {
    featureValues(feature, all);
  }
  for (std::size_t i = 0; i < m_features.size(); ++i) {
    const auto f = m_features[i];
    const double value = m_supportPoints[i] ? static_cast<double>(feature.supportPoints)
                         : together         ? all[static_cast<int>(f)]
                                            : featureValue(feature, f);
    store(i, m_log[i] ? std::log(std::max(value, 0.0) + kLogOffset) : value);
  }
}

void ModelFeatures::evaluate(const EigenFeature& feature, Eigen::VectorXd& out) const {
  out.resize(dimension());
  evaluateInto(feature,
               [&](std::size_t i, double value) { out[static_cast<Eigen::Index>(i)] = value; });
}

void ModelFeatures::evaluate(const EigenFeature& feature, float* out) const {
  evaluateInto(feature, [&](std::size_t i, double value) { out[i] = static_cast<float>(value); });
}

}  // namespace lidarscope::core
