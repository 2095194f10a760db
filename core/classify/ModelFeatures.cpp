#include "core/classify/ModelFeatures.h"

#include <cmath>

#include "core/common/Error.h"

namespace lidarscope::core {

namespace {
constexpr std::string_view kLogPrefix = "log_";
constexpr double kLogOffset = 1e-9;
constexpr std::string_view kSupportPoints = "support_points";
constexpr std::string_view kSupportRatio = "support_ratio";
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
    bool found = base == kSupportPoints || base == kSupportRatio;
    if (found) {
      m_features.push_back(Feature::Lambda0);
      m_log.push_back(log);
      m_sources.push_back(base == kSupportPoints ? Source::SupportPoints : Source::SupportRatio);
      m_needsReference = m_needsReference || base == kSupportRatio;
    }
    for (int f = 0; f < kFeatureCount && !found; ++f) {
      if (featureName(static_cast<Feature>(f)) == base) {
        m_features.push_back(static_cast<Feature>(f));
        m_log.push_back(log);
        m_sources.push_back(Source::Eigen);
        found = true;
      }
    }
    if (!found) {
      throw ParameterError("unknown classifier feature '" + name + "'");
    }
  }
}

std::vector<std::string> ModelFeatures::defaultNames() {
  return {"log_saliency_scatter", "log_saliency_linear", "log_saliency_surface", "verticality",
          "log_support_points"};
}

template <typename Store>
void ModelFeatures::evaluateInto(const EigenFeature& feature, const EigenFeature* reference,
                                 Store&& store) const {
  // Every feature at once when the model reads several: their shared terms computed once.
  float all[kFeatureCount];
  const bool together = m_features.size() > 2;
  if (together) {
    featureValues(feature, all);
  }
  for (std::size_t i = 0; i < m_features.size(); ++i) {
    const auto f = m_features[i];
    double value = 0.0;
    switch (m_sources[i]) {
      case Source::Eigen:
        value = together ? all[static_cast<int>(f)] : featureValue(feature, f);
        break;
      case Source::SupportPoints:
        value = static_cast<double>(feature.supportPoints);
        break;
      case Source::SupportRatio:
        if (reference == nullptr) {
          throw ParameterError("support_ratio needs the support at a reference radius");
        }
        value = (feature.supportPoints + 1.0) / (reference->supportPoints + 1.0);
        break;
    }
    store(i, m_log[i] ? std::log(std::max(value, 0.0) + kLogOffset) : value);
  }
}

void ModelFeatures::evaluate(const EigenFeature& feature, Eigen::VectorXd& out) const {
  out.resize(dimension());
  evaluateInto(feature, nullptr,
               [&](std::size_t i, double value) { out[static_cast<Eigen::Index>(i)] = value; });
}

void ModelFeatures::evaluate(const EigenFeature& feature, float* out,
                             const EigenFeature* reference) const {
  evaluateInto(feature, reference,
               [&](std::size_t i, double value) { out[i] = static_cast<float>(value); });
}

}  // namespace lidarscope::core
