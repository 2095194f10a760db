#pragma once
// The feature vector a classifier sees: a list of names, each a Feature (featureName()) or
// "support_points" (the support's point count, the density around the voxel), or "log_" + one of
// those for log(max(value, 0) + 1e-9) (the saliencies span decades).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/features/EigenFeatures.h"

namespace lidarscope::core {

class ModelFeatures {
 public:
  /// Throws ParameterError naming an unknown feature.
  explicit ModelFeatures(std::vector<std::string> names);
  /// Lalonde et al.'s three saliencies (in log) plus verticality, which separates poles from wires
  /// and facades from ground: on Oakland (train an, validate am) macro-F1 0.617 -> 0.646.
  static std::vector<std::string> defaultNames();

  const std::vector<std::string>& names() const { return m_names; }
  int dimension() const { return static_cast<int>(m_names.size()); }
  /// Fills `out` (resized to dimension()).
  void evaluate(const EigenFeature& feature, Eigen::VectorXd& out) const;
  /// The same, rounded to float, at out[0 .. dimension()).
  void evaluate(const EigenFeature& feature, float* out) const;

 private:
  template <typename Store>
  void evaluateInto(const EigenFeature& feature, Store&& store) const;

  std::vector<std::string> m_names;
  std::vector<Feature> m_features;
  std::vector<bool> m_log;
  std::vector<bool> m_supportPoints;  ///< the entry is the support's point count
};

}  // namespace lidarscope::core
