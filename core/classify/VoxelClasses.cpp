#include "core/classify/VoxelClasses.h"

#include "core/common/Error.h"

namespace lidarscope::core {

void attachClassesToPoints(const VoxelGrid& grid, const VoxelClasses& classes, PointCloud& cloud) {
  const auto& pointVoxel = grid.pointVoxel();
  if (pointVoxel.size() != cloud.size() || classes.label.size() != grid.voxelCount()) {
    throw ParameterError("the classes were computed for another cloud");
  }
  for (const char* name : {"class", "confidence"}) {
    if (cloud.findField(name) != nullptr) {
      cloud.removeField(name);
    }
  }
  auto* label = cloud.fieldOrAdd("class", ScalarType::UInt8).data<std::uint8_t>();
  auto* confidence = cloud.fieldOrAdd("confidence", ScalarType::Float32).data<float>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    label[p] = classes.label[pointVoxel[p]];
    confidence[p] = classes.confidence[pointVoxel[p]];
  }
}

}  // namespace lidarscope::core
