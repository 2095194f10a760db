#pragma once
// The feature vector a classifier sees: a list of names, each a Feature (featureName()),
// "support_points" (the support's point count, the density around the voxel) or "support_ratio"
// (that count over the count at a larger reference radius, + 1 each: a density that a scan's
// pattern and range scale alike at both radii, so the ratio keeps the local dimension and drops
// the scanner), or "log_" + one of those for log(max(value, 0) + 1e-9) (the saliencies span
// decades).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/features/EigenFeatures.h"

namespace lidarscope::core {

class ModelFeatures {
 public:
  /// Throws ParameterError naming an unknown feature.
  explicit ModelFeatures(std::vector<std::string> names);
  /// Lalonde et al.'s three saliencies (in log) plus verticality, which separates poles from wires
  /// and facades from ground (Oakland, train an, validate am: macro-F1 0.617 -> 0.646), plus the
  /// log of the support's point count, which tells a thin line from a sparse surface
  /// (leave-one-block-out with 5 components: 0.729 -> 0.761, docs/benchmarks.md).
  static std::vector<std::string> defaultNames();

  const std::vector<std::string>& names() const { return m_names; }
  int dimension() const { return static_cast<int>(m_names.size()); }
  /// Whether a feature reads the support at a reference radius (support_ratio): a forest's,
  /// which sees several radii; a one-radius model has none.
  bool needsReference() const { return m_needsReference; }
  /// Fills `out` (resized to dimension()).
  void evaluate(const EigenFeature& feature, Eigen::VectorXd& out) const;
  /// The same, rounded to float, at out[0 .. dimension()); `reference` is the same voxel's
  /// feature at the reference radius (needed when needsReference()).
  void evaluate(const EigenFeature& feature, float* out,
                const EigenFeature* reference = nullptr) const;

 private:
  enum class Source : std::uint8_t { Eigen, SupportPoints, SupportRatio };
  template <typename Store>
  void evaluateInto(const EigenFeature& feature, const EigenFeature* reference,
                    Store&& store) const;

  std::vector<std::string> m_names;
  std::vector<Feature> m_features;
  std::vector<bool> m_log;
  std::vector<Source> m_sources;
  bool m_needsReference = false;
};

}  // namespace lidarscope::core
