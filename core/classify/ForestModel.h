#pragma once
// A random forest over the model features at several support radii (the eigen features of the
// same voxel at 0.2, 0.4, 0.8 and 1.6 m side by side: a pole 30 cm thick is a surface at 0.4 m and
// a line at 1.6 m) and the voxel's column context (height above the local ground, ...), once.
// Saved as versioned JSON with what it needs to be used correctly: features, radii, context
// options, voxel size, minimum support, class names, and the flattened trees.

#include <cstdint>
#include <string>
#include <vector>

#include "core/classify/ModelFeatures.h"
#include "core/classify/RandomForest.h"
#include "core/classify/VoxelClasses.h"
#include "core/common/TaskContext.h"
#include "core/features/ColumnContext.h"
#include "core/features/EigenFeatures.h"
#include "core/settings/AnalysisSettings.h"

namespace lidarscope::core {

struct ForestModel {
  static constexpr int kFormatVersion = 1;
  std::vector<std::string> classNames;
  std::vector<std::string> features;  ///< ModelFeatures names, taken at every radius
  std::vector<double> radii;          ///< support radii, the first the analysis's own
  /// ContextFeature names, after the radii's features in a row (once: they have no radius).
  std::vector<std::string> contextFeatures;
  ColumnContextOptions context;
  double voxelSize = 0.1;
  int minSupportPoints = 5;
  ForestOptions options;  ///< how the forest was grown (kept for the record)
  std::size_t trainingSamples = 0;
  RandomForest forest;

  /// The features the forest peer uses (../shared/peers/classify_sklearn_forest.py: the eleven
  /// eigen features and the log of the support's point count), the log support ratio, and the
  /// three column and three component context features (leave-one-block-out on Oakland,
  /// docs/benchmarks.md).
  static std::vector<std::string> defaultFeatures();
  /// 0.2, 0.4, 0.8 and 1.6 m: from a pole's width to a tree crown's (leave-one-block-out on
  /// Oakland, docs/benchmarks.md). 0.4 m first: the analysis's own radius stays the mixtures'
  /// and the paper's.
  static std::vector<double> defaultRadii();

  /// radii after the first (the analysis's own): the radii a run adds for the forest.
  std::vector<double> furtherRadii() const {
    return radii.empty() ? radii : std::vector<double>(radii.begin() + 1, radii.end());
  }

  /// Whether a context feature it reads is the component's (tiles join them: ComponentJoin.h).
  bool readsComponentContext() const;

  /// Features per row: features.size() at each radius, then the context features.
  int rowWidth() const {
    return static_cast<int>(features.size() * radii.size() + contextFeatures.size());
  }

  /// Writes atomically. Throws IoError.
  void save(const std::string& path) const;
  /// Throws IoError naming the file and what is wrong.
  static ForestModel load(const std::string& path);
  static ForestModel parse(const std::string& text, const std::string& path);

  /// Ways in which `settings` differ from the training settings (voxel, first radius, minimum
  /// support); empty when they match.
  std::vector<std::string> mismatches(const AnalysisSettings& settings) const;
  AnalysisSettings trainedSettings(AnalysisSettings base = {}) const;
};

/// What a forest reads about one grid's voxels.
struct ForestInputs {
  FeaturesByRadius radii;
  /// The voxels' column context; may be null for a model without context features.
  const VoxelContext* context = nullptr;
};

/// `names` (train --features) split into eigen features (ModelFeatures names) and context
/// features, each list in the given order.
void splitForestFeatures(const std::vector<std::string>& names, std::vector<std::string>& eigen,
                         std::vector<std::string>& context);

/// Whether voxel v has features at some radius (a voxel too sparse at the smallest radius still
/// has a support at the larger ones): the voxels a forest classifies and trains on.
bool validAtAnyRadius(const FeaturesByRadius& radii, std::size_t v);

/// A forest's row of each voxel: the model features at each radius side by side (zeros where the
/// support at a radius holds too few points), then the context features.
class ForestRows {
 public:
  /// Throws ParameterError naming an unknown feature, or inputs that do not fit the model.
  ForestRows(const ForestModel& model, const ForestInputs& inputs);
  int width() const { return m_width; }
  std::size_t voxelCount() const { return m_inputs.radii.front()->size(); }
  /// Fills width() values at `out`.
  void row(std::size_t voxel, float* out) const;

 private:
  ForestInputs m_inputs;
  ModelFeatures m_features;
  std::vector<ContextFeature> m_context;
  std::size_t m_referenceRadius = 0;  ///< the largest radius: support_ratio's reference
  int m_width;
};

/// Classifies every voxel valid at some radius (parallel, deterministic); the others are
/// kUnknownClass. Throws ParameterError when the inputs do not match the model's.
void classifyByForest(const ForestModel& model, const ForestInputs& inputs, int threads,
                      VoxelClasses& out, TaskContext& task = TaskContext::none());

}  // namespace lidarscope::core
