#pragma once
// The use case the CLI's classify and the window share: label the voxels of a feature run with a
// classifier, group them into components when asked, and attach class, confidence (and component)
// to the cloud's points. One home, so both front ends give the same fields for the same inputs.

#include <memory>
#include <optional>
#include <vector>

#include "core/classify/ForestModel.h"
#include "core/classify/Grouping.h"
#include "core/classify/MixtureClassifier.h"
#include "core/classify/ThresholdClassifier.h"
#include "core/classify/VoxelClasses.h"
#include "core/common/TaskContext.h"
#include "core/pipeline/FeaturePipeline.h"

namespace lidarscope::core {

/// What a model reads about a run's voxels beyond the run's own features: a forest's features at
/// its further radii (on the run's grid) and the voxels' column context.
struct ModelInputs {
  std::vector<double> radii;  ///< the lengths of `further`
  std::vector<std::shared_ptr<const std::vector<EigenFeature>>> further;  ///< per radius
  std::optional<VoxelContext> context;
  ColumnContextOptions contextOptions;  ///< how `context` was computed

  /// Whether these are the inputs `forest` reads (its further radii and context).
  bool fit(const ForestModel& forest) const;
  /// What a forest reads of `run`'s voxels with these inputs.
  ForestInputs forestInputs(const FeatureRun& run) const;
};

/// The features of `run`'s grid at `furtherRadii` (those the run computed when they are its
/// furtherRadii(), else computed now) and, when `context` is given, the column context so
/// computed (with `tile`: a batch tile's, VoxelContext::compute). Throws ParameterError for a run
/// computed in tiles without these further radii.
ModelInputs prepareModelInputs(const FeatureRun& run, const std::vector<double>& furtherRadii,
                               const ColumnContextOptions* context,
                               TaskContext& task = TaskContext::none(),
                               const TileComponents* tile = nullptr);
/// The inputs `forest` needs on `run` (nothing for a null forest).
ModelInputs prepareModelInputs(const FeatureRun& run, const ForestModel* forest,
                               TaskContext& task = TaskContext::none(),
                               const TileComponents* tile = nullptr);

/// Which classifier labels voxels: a mixture model (with or without its priors), a random forest
/// (with its inputs), or Lalonde et al.'s saliency thresholds when there is no model.
struct VoxelClassifier {
  const MixtureModel* mixtures = nullptr;  ///< not owned
  const ForestModel* forest = nullptr;     ///< not owned; both null: the thresholds
  const ModelInputs* inputs = nullptr;     ///< the forest's (prepareModelInputs), not owned
  bool usePriors = true;
  SaliencyThresholds thresholds;
};

/// Classes of every voxel of `run`. Throws ParameterError for a model whose features come from
/// per-point scale selection (it classifies points, not voxels), or a forest without its inputs.
void classifyVoxels(const FeatureRun& run, const VoxelClassifier& classifier, int threads,
                    VoxelClasses& out, TaskContext& task = TaskContext::none());

struct ClassifiedVoxels {
  VoxelClasses classes;
  VoxelGrouping grouping;  ///< empty unless grouping was asked for
};

/// classifyVoxels, then groupVoxels when `grouping` is not null, then the per-point fields:
/// `class` and `confidence` (and `component`) on `cloud`, which must be the run's cloud, as
/// columns or as computed fields that read the voxels' results (the window: no column a field).
/// Returns the voxels' results; computed fields share them (no copy) and keep them alive.
std::shared_ptr<const ClassifiedVoxels> classifyGroupAndAttach(
    const FeatureRun& run, const VoxelClassifier& classifier, const GroupingOptions* grouping,
    int threads, PointCloud& cloud, TaskContext& task = TaskContext::none(),
    FieldStorage storage = FieldStorage::Columns);

}  // namespace lidarscope::core
