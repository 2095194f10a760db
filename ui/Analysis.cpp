#include "ui/Analysis.h"

#include "core/common/Error.h"
#include "core/pipeline/ClassificationPipeline.h"
#include "ui/render/FilesBeside.h"

namespace lidarscope::ui {

LoadedCloud loadCloud(const std::string& path, core::TaskContext& task) {
  core::io::ReadResult read = core::io::readCloud(path, {}, task);
  LoadedCloud loaded;
  loaded.path = path;
  loaded.droppedNonFinite = read.report.droppedNonFinite;
  loaded.cloud = std::make_shared<const core::PointCloud>(std::move(read.cloud));
  if (loaded.cloud->findField("label") != nullptr) {
    loaded.labelNames = labelTableBeside(path);
    loaded.labelColors = labelColorsBeside(path);
  }
  return loaded;
}

std::optional<core::LabelMap> labelTableBeside(const std::string& cloudPath) {
  for (const std::string& table : filesBeside(cloudPath, {"classes.csv"})) {
    try {
      return core::LabelMap::read(table, "name");
    } catch (const std::exception&) {
      // Not a code/name table: the next one, or bare codes in the legend.
    }
  }
  return std::nullopt;
}

Analysis analyse(const LoadedCloud& loaded, const core::AnalysisSettings& settings,
                 const ClassifierSettings& classifier, const core::ClassifierModel* model,
                 core::TaskContext& task, const Analysis* previous) {
  if (!loaded.cloud) {
    throw core::ParameterError("no cloud loaded");
  }
  Analysis analysis;
  analysis.settings = settings;
  if (previous != nullptr && canReuseGrid(*previous, settings)) {
    analysis.run = std::make_shared<core::FeatureRun>(previous->run->sharingGrid());
    analysis.run->rerunSupport(settings, task);
  } else {
    analysis.run = std::make_shared<core::FeatureRun>();
    const bool severalRadii = classifier.useModel && model != nullptr && model->radii().size() > 1;
    if (loaded.cloud->size() > kTiledComputePoints && !severalRadii) {
      // One tile's grid and sums at a time, as the one-shot commands do: the same features, a
      // fraction of the memory; a new radius then recomputes from the points.
      analysis.run->setTiling(core::kOneShotPointsPerTile);
      analysis.run->setBufferPolicy(core::BufferPolicy::Release);
    }
    analysis.run->run(*loaded.cloud, settings, task);
  }
  task.checkCancelled();
  // The shown cloud reads the loaded one's fields instead of copying them.
  analysis.cloud =
      std::make_shared<core::PointCloud>(core::PointCloud::sharingFields(loaded.cloud));
  // Computed fields: the features stay per voxel (4 bytes a point for the voxel index the grid
  // has anyway), each colouring or export reads them through it.
  analysis.run->attachToPoints(*analysis.cloud, core::FieldStorage::Computed);
  task.checkCancelled();
  if (classifier.useModel && model != nullptr && model->forest() != nullptr) {
    analysis.modelInputs = std::make_shared<const core::ModelInputs>(
        core::prepareModelInputs(*analysis.run, model->forest(), task));
  }
  reclassify(analysis, classifier, model);
  return analysis;
}

const core::VoxelClasses& Analysis::classes() const {
  static const core::ClassifiedVoxels none;
  return classified ? classified->classes : none.classes;
}

const core::VoxelGrouping& Analysis::grouping() const {
  static const core::ClassifiedVoxels none;
  return classified ? classified->grouping : none.grouping;
}

bool canReuseGrid(const Analysis& previous, const core::AnalysisSettings& settings) {
  return previous.run && previous.run->grid().voxelSize() == settings.voxelSize &&
         previous.run->grid().voxelCount() > 0 && previous.run->grid().hasMoments();
}

void reclassify(Analysis& analysis, const ClassifierSettings& classifier,
                const core::ClassifierModel* model) {
  if (!analysis.run || !analysis.cloud) {
    return;
  }
  if (classifier.useModel && model == nullptr) {
    throw core::ParameterError("no classification model loaded");
  }
  core::VoxelClassifier voxelClassifier;
  if (classifier.useModel) {
    voxelClassifier.mixtures = model->mixtures();
    voxelClassifier.forest = model->forest();
  }
  if (voxelClassifier.forest != nullptr &&
      (!analysis.modelInputs || !analysis.modelInputs->fit(*voxelClassifier.forest))) {
    // A forest loaded after Compute: its radii on the analysis's grid, once.
    analysis.modelInputs = std::make_shared<const core::ModelInputs>(
        core::prepareModelInputs(*analysis.run, voxelClassifier.forest));
  }
  voxelClassifier.inputs = analysis.modelInputs.get();
  voxelClassifier.usePriors = classifier.usePriors;
  voxelClassifier.thresholds = classifier.thresholds;
  analysis.classified = core::classifyGroupAndAttach(
      *analysis.run, voxelClassifier, &classifier.grouping, analysis.settings.threads,
      *analysis.cloud, core::TaskContext::none(), core::FieldStorage::Computed);
}

/// The names of `by`'s category codes in the legend: the dataset's own label table for `label`.
CategoryNamer categoryNamer(const LoadedCloud* loaded, const std::string& by) {
  if (by != "label" || loaded == nullptr || !loaded->labelNames) {
    return {};
  }
  const core::LabelMap& table = *loaded->labelNames;
  return [&table](std::int64_t code) {
    const auto index = table.classOf(code);
    return index ? table.classes()[static_cast<std::size_t>(*index)] : std::string();
  };
}

/// The colours of `by`'s category codes: the dataset's own colour table for `label`.
CategoryColorer categoryColorer(const LoadedCloud* loaded, const std::string& by) {
  if (by != "label" || loaded == nullptr || !loaded->labelColors) {
    return {};
  }
  const LabelColors& table = *loaded->labelColors;
  return [&table](std::int64_t code) -> std::optional<Rgb> {
    const auto found = table.find(code);
    return found != table.end() ? std::optional<Rgb>(found->second) : std::nullopt;
  };
}

}  // namespace lidarscope::ui
