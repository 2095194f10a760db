#pragma once
// What the window shows, as plain data a worker can build and the GUI thread can swap in: the
// loaded cloud, and an analysis of it (features, classes, components, the per-point fields).
// Building a new Analysis never touches the current one, so a cancelled run loses nothing.

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "core/classify/ClassifierModel.h"
#include "core/classify/Grouping.h"
#include "core/classify/LabelMap.h"
#include "core/classify/ThresholdClassifier.h"
#include "core/io/CloudIo.h"
#include "core/pipeline/ClassificationPipeline.h"
#include "core/pipeline/FeaturePipeline.h"
#include "ui/render/LabelColors.h"
#include "ui/render/PointColoring.h"

namespace lidarscope::ui {

struct LoadedCloud {
  std::string path;
  std::shared_ptr<const core::PointCloud> cloud;  ///< as read: positions and the file's fields
  std::size_t droppedNonFinite = 0;
  /// Names of the `label` codes, from the dataset's own table beside the cloud (a file whose name
  /// ends in classes.csv, with code and name columns), when there is one.
  std::optional<core::LabelMap> labelNames;
  /// The dataset's own colour per `label` code, from a table beside the cloud (*colors.tsv).
  std::optional<LabelColors> labelColors;
  /// The table's other class columns (Oakland's oakland5 and geometric): each is a per-point field
  /// "label_" + column of class indices (255 for ignore), coloured and named by its classes.
  std::map<std::string, core::LabelMap> labelGroupings;
};

struct ClassifierSettings {
  bool useModel = true;   ///< the loaded model, else the thresholds
  bool usePriors = true;  ///< the mixtures' MAP rule, else maximum likelihood
  core::SaliencyThresholds thresholds;
  core::GroupingOptions grouping;
};

/// Above this many points Compute builds the grid in tiles (FeatureRun::setTiling): the window
/// then holds the features, not the grid's moments, and a new radius recomputes the grid.
inline constexpr std::size_t kTiledComputePoints = 4000000;

struct Analysis {
  core::AnalysisSettings settings;
  std::shared_ptr<core::FeatureRun> run;
  /// What a forest reads beyond the run (its further radii, the column context); null until a
  /// forest classifies.
  std::shared_ptr<const core::ModelInputs> modelInputs;
  /// Classes and components per voxel; the cloud's class, confidence and component fields read
  /// these very vectors.
  std::shared_ptr<const core::ClassifiedVoxels> classified;
  /// The classified results, empty before the first classification.
  const core::VoxelClasses& classes() const;
  const core::VoxelGrouping& grouping() const;
  /// The loaded cloud plus features, class, confidence, component.
  std::shared_ptr<core::PointCloud> cloud;
};

/// The names of `by`'s category codes in the legend: the dataset's own label table for `label`,
/// the kinds' names for `object_kind` (none otherwise, or without a loaded cloud).
CategoryNamer categoryNamer(const LoadedCloud* loaded, const std::string& by);
/// The colours of `by`'s category codes: the dataset's own colour table for `label`, the
/// objects' models' colours for `object_kind`.
CategoryColorer categoryColorer(const LoadedCloud* loaded, const std::string& by);

/// Reads the cloud, and the label table beside it if there is one.
LoadedCloud loadCloud(const std::string& path, core::TaskContext& task);
/// The code names of the first readable *classes.csv (with a `name` column) in `cloudPath`'s
/// folder, in name order; nullopt when there is none.
std::optional<core::LabelMap> labelTableBeside(const std::string& cloudPath);
/// Every class column of that table besides code and name (Oakland's oakland5, geometric), by
/// column name; empty when there is none.
std::map<std::string, core::LabelMap> labelGroupingsBeside(const std::string& cloudPath);

/// Features, classes and components of `loaded` (worker thread). `model` may be null when the
/// thresholds are used.
Analysis analyse(const LoadedCloud& loaded, const core::AnalysisSettings& settings,
                 const ClassifierSettings& classifier, const core::ClassifierModel* model,
                 core::TaskContext& task, const Analysis* previous = nullptr);

/// True when `previous` (of the same cloud) has the grid `settings` need, moments included: only
/// the support and what follows are recomputed (a new radius, method or minimum support).
bool canReuseGrid(const Analysis& previous, const core::AnalysisSettings& settings);

/// New classes and components from the same features (a threshold moved): milliseconds, no
/// features recomputed (but a forest's further radii and context the first time it classifies
/// this analysis). Updates the class, confidence and component fields in place.
void reclassify(Analysis& analysis, const ClassifierSettings& classifier,
                const core::ClassifierModel* model);

}  // namespace lidarscope::ui
