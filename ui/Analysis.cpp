#include "ui/Analysis.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/Error.h"
#include "core/objects/Objects.h"
#include "core/pipeline/ClassificationPipeline.h"
#include "ui/render/FilesBeside.h"
#include "ui/render/ObjectLayer.h"

namespace lidarscope::ui {

LoadedCloud loadCloud(const std::string& path, core::TaskContext& task) {
  core::io::ReadResult read = core::io::readCloud(path, {}, task);
  LoadedCloud loaded;
  loaded.path = path;
  loaded.droppedNonFinite = read.report.droppedNonFinite;
  if (read.cloud.findField("label") != nullptr) {
    loaded.labelNames = labelTableBeside(path);
    loaded.labelColors = labelColorsBeside(path);
    loaded.labelGroupings = labelGroupingsBeside(path);
    // Every field first: adding one may move the others, the label among them.
    for (const auto& entry : loaded.labelGroupings) {
      read.cloud.addField("label_" + entry.first, core::ScalarType::UInt8);
    }
    const core::PointField& labels = read.cloud.field("label");
    for (const auto& [column, map] : loaded.labelGroupings) {
      std::uint8_t* classes = read.cloud.field("label_" + column).data<std::uint8_t>();
      for (std::size_t p = 0; p < read.cloud.size(); ++p) {
        const auto index = map.classOf(std::llround(labels.valueAsDouble(p)));
        classes[p] = index ? static_cast<std::uint8_t>(*index) : core::kUnknownClass;
      }
    }
  }
  loaded.cloud = std::make_shared<const core::PointCloud>(std::move(read.cloud));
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
    if (classifier.useModel && model != nullptr) {
      analysis.run->setFurtherRadii(model->furtherRadii());
    }
    if (loaded.cloud->size() > kTiledComputePoints) {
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

std::map<std::string, core::LabelMap> labelGroupingsBeside(const std::string& cloudPath) {
  std::map<std::string, core::LabelMap> groupings;
  for (const std::string& table : filesBeside(cloudPath, {"classes.csv"})) {
    std::ifstream in(table);
    std::string header;
    if (!std::getline(in, header)) {
      continue;
    }
    std::stringstream columns(header);
    std::getline(columns, header, ',');  // the code
    for (std::string column; std::getline(columns, column, ',');) {
      if (!column.empty() && column.back() == '\r') {
        column.pop_back();
      }
      try {
        if (column != "name" && !column.empty()) {
          groupings.emplace(column, core::LabelMap::read(table, column));
        }
      } catch (const std::exception&) {
        // Not a class column (no integer codes, ...): the others still count.
      }
    }
    if (!groupings.empty()) {
      return groupings;
    }
  }
  return groupings;
}

/// The names of `by`'s category codes in the legend: the dataset's own label table for `label`,
/// a class column's classes for its `label_` field.
CategoryNamer categoryNamer(const LoadedCloud* loaded, const std::string& by) {
  if (by == "object_kind") {
    return [](std::int64_t kind) {
      return std::string(core::objectKindName(static_cast<core::ObjectKind>(kind)));
    };
  }
  if (loaded != nullptr && by.rfind("label_", 0) == 0) {
    const auto grouping = loaded->labelGroupings.find(by.substr(6));
    if (grouping != loaded->labelGroupings.end()) {
      const std::vector<std::string>& names = grouping->second.classes();
      return [&names](std::int64_t index) {
        return index >= 0 && static_cast<std::size_t>(index) < names.size()
                   ? names[static_cast<std::size_t>(index)]
                   : std::string("ignore");
      };
    }
  }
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
  if (by == "object_kind") {
    return [](std::int64_t kind) -> std::optional<Rgb> {
      return objectKindColour(static_cast<core::ObjectKind>(kind));
    };
  }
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
