#include "core/pipeline/ClassificationPipeline.h"

#include <algorithm>
#include <type_traits>

#include "core/cloud/GatheredField.h"
#include "core/common/Error.h"

namespace lidarscope::core {

ModelInputs prepareModelInputs(const FeatureRun& run, const std::vector<double>& furtherRadii,
                               const ColumnContextOptions* context, TaskContext& task,
                               const TileComponents* tile) {
  ModelInputs inputs;
  inputs.radii = furtherRadii;
  if (run.furtherRadii() == furtherRadii && run.furtherFeatures(0) != nullptr) {
    for (std::size_t k = 0; k < furtherRadii.size(); ++k) {
      inputs.further.push_back(run.furtherFeatures(k));
    }
  } else if (!furtherRadii.empty()) {
    inputs.further = featuresAtRadii(run, furtherRadii, task);
  }
  if (context != nullptr) {
    inputs.context.emplace();
    inputs.context->compute(run.grid(), *context, tile);
    inputs.contextOptions = *context;
  }
  return inputs;
}

ModelInputs prepareModelInputs(const FeatureRun& run, const ForestModel* forest, TaskContext& task,
                               const TileComponents* tile) {
  if (forest == nullptr) {
    return {};
  }
  return prepareModelInputs(run, forest->furtherRadii(),
                            forest->contextFeatures.empty() ? nullptr : &forest->context, task,
                            tile);
}

ForestInputs ModelInputs::forestInputs(const FeatureRun& run) const {
  FeaturesByRadius byRadius = {&run.features()};
  for (const auto& features : further) {
    byRadius.push_back(features.get());
  }
  return {byRadius, context ? &*context : nullptr};
}

bool ModelInputs::fit(const ForestModel& forest) const {
  const bool contextFits =
      forest.contextFeatures.empty() || (context && contextOptions == forest.context);
  return contextFits && radii.size() + 1 == forest.radii.size() &&
         std::equal(radii.begin(), radii.end(), forest.radii.begin() + 1);
}

void classifyVoxels(const FeatureRun& run, const VoxelClassifier& classifier, int threads,
                    VoxelClasses& out, TaskContext& task) {
  if (classifier.forest != nullptr) {
    if (classifier.inputs == nullptr) {
      throw ParameterError("the forest needs its inputs (further radii, column context)");
    }
    classifyByForest(*classifier.forest, classifier.inputs->forestInputs(run), threads, out, task);
    return;
  }
  if (classifier.mixtures == nullptr) {
    classifyByThresholds(run.features(), classifier.thresholds, threads, out);
    return;
  }
  if (!classifier.mixtures->scaleSelection.empty()) {
    throw ParameterError("this model classifies points at " + classifier.mixtures->scaleSelection +
                         " scales, not voxel features");
  }
  classifyByMixtures(*classifier.mixtures, run.features(), classifier.usePriors, threads, out,
                     task);
}

std::shared_ptr<const ClassifiedVoxels> classifyGroupAndAttach(
    const FeatureRun& run, const VoxelClassifier& classifier, const GroupingOptions* grouping,
    int threads, PointCloud& cloud, TaskContext& task, FieldStorage storage) {
  if (cloud.size() != run.grid().pointCount()) {
    throw ParameterError("the cloud is not the feature run's cloud (" +
                         std::to_string(cloud.size()) + " points, the run has " +
                         std::to_string(run.grid().pointCount()) + ")");
  }
  auto out = std::make_shared<ClassifiedVoxels>();
  classifyVoxels(run, classifier, threads, out->classes, task);
  task.checkCancelled();
  if (grouping != nullptr) {
    groupVoxels(run.grid(), run.features(), out->classes, *grouping, out->grouping, task);
  }
  task.checkCancelled();
  if (storage == FieldStorage::Computed) {
    // Each field points into `out` and owns a share of it.
    const auto shared = [&out](const auto& member) {
      using Vector = std::remove_reference_t<decltype(member)>;
      return std::shared_ptr<const Vector>(out, &member);
    };
    cloud.putField(gatheredField(cloud.resultName("class"), shared(out->classes.label),
                                 run.sharedPointVoxel()));
    cloud.putField(gatheredField(cloud.resultName("confidence"), shared(out->classes.confidence),
                                 run.sharedPointVoxel()));
    if (grouping != nullptr) {
      cloud.putField(gatheredField(cloud.resultName("component"),
                                   shared(out->grouping.voxelComponent), run.sharedPointVoxel()));
    }
  } else {
    attachClassesToPoints(run.grid(), out->classes, cloud);
    if (grouping != nullptr) {
      attachComponentsToPoints(run.grid(), out->grouping, cloud);
    }
  }
  return out;
}

}  // namespace lidarscope::core
