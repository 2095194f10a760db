#include "core/classify/VoxelClasses.h"

#include "core/common/Error.h"

namespace lidarscope::core {

void attachClassesToPoints(const VoxelGrid& grid, const VoxelClasses& classes, PointCloud& cloud) {
  if (grid.pointVoxel().size() != cloud.size() || classes.label.size() != grid.voxelCount()) {
    throw ParameterError("the classes were computed for another cloud");
  }
  attachClassesToPoints(&grid.pointVoxel(), classes, cloud);
}

void attachClassesToPoints(const std::vector<std::uint32_t>* pointToClass,
                           const VoxelClasses& classes, PointCloud& cloud) {
  if ((pointToClass == nullptr && classes.label.size() != cloud.size()) ||
      (pointToClass != nullptr && pointToClass->size() != cloud.size())) {
    throw ParameterError("the classes were computed for another cloud");
  }
  const auto at = [pointToClass](std::size_t p) {
    return pointToClass != nullptr ? (*pointToClass)[p] : p;
  };
  // Under names the input's own fields do not have: an earlier result is replaced, never the
  // file's.
  const std::string labelName = cloud.resultName("class");
  const std::string confidenceName = cloud.resultName("confidence");
  for (const std::string& name : {labelName, confidenceName}) {
    if (cloud.findField(name) != nullptr) {
      cloud.removeField(name);
    }
  }
  auto* label = cloud.fieldOrAdd(labelName, ScalarType::UInt8).data<std::uint8_t>();
  auto* confidence = cloud.fieldOrAdd(confidenceName, ScalarType::Float32).data<float>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    label[p] = classes.label[at(p)];
    confidence[p] = classes.confidence[at(p)];
  }
}

}  // namespace lidarscope::core
