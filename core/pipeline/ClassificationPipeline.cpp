#include "core/pipeline/ClassificationPipeline.h"

#include "core/cloud/GatheredField.h"
#include "core/common/Error.h"

namespace lidarscope::core {

void classifyVoxels(const FeatureRun& run, const VoxelClassifier& classifier, int threads,
                    VoxelClasses& out, TaskContext& task) {
  if (classifier.model == nullptr) {
    classifyByThresholds(run.features(), classifier.thresholds, threads, out);
    return;
  }
  if (!classifier.model->scaleSelection.empty()) {
    throw ParameterError("this model classifies points at " + classifier.model->scaleSelection +
                         " scales, not voxel features");
  }
  classifyByMixtures(*classifier.model, run.features(), classifier.usePriors, threads, out, task);
}

void classifyGroupAndAttach(const FeatureRun& run, const VoxelClassifier& classifier,
                            const GroupingOptions* grouping, int threads, PointCloud& cloud,
                            ClassifiedVoxels& out, TaskContext& task, FieldStorage storage) {
  if (cloud.size() != run.grid().pointCount()) {
    throw ParameterError("the cloud is not the feature run's cloud (" +
                         std::to_string(cloud.size()) + " points, the run has " +
                         std::to_string(run.grid().pointCount()) + ")");
  }
  classifyVoxels(run, classifier, threads, out.classes, task);
  task.checkCancelled();
  const bool computed = storage == FieldStorage::Computed;
  if (computed) {
    // Copies of the per-voxel results (5 bytes a voxel) outlive `out`, which the caller reuses.
    cloud.putField(
        gatheredField("class", std::make_shared<const std::vector<std::uint8_t>>(out.classes.label),
                      run.sharedPointVoxel()));
    cloud.putField(gatheredField("confidence",
                                 std::make_shared<const std::vector<float>>(out.classes.confidence),
                                 run.sharedPointVoxel()));
  } else {
    attachClassesToPoints(run.grid(), out.classes, cloud);
  }
  if (grouping != nullptr) {
    groupVoxels(run.grid(), run.features(), out.classes, *grouping, out.grouping, task);
    if (computed) {
      cloud.putField(gatheredField(
          "component",
          std::make_shared<const std::vector<std::uint32_t>>(out.grouping.voxelComponent),
          run.sharedPointVoxel()));
    } else {
      attachComponentsToPoints(run.grid(), out.grouping, cloud);
    }
  } else {
    out.grouping = VoxelGrouping{};
  }
}

}  // namespace lidarscope::core
