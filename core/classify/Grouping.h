#pragma once
// Lalonde et al.'s grouping: connected components of voxels of one class, joined when they are
// within `maxGapVoxels` (1: the 26 neighbours) and, for linear and surface classes, when their
// directions agree (|e0 . e0'| >= cos angle for linear, |e2 . e2'| for surface). Components
// smaller than minVoxels get id 0 ("no component").

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/classify/VoxelClasses.h"
#include "core/common/TaskContext.h"
#include "core/features/EigenFeatures.h"
#include "core/grid/VoxelGrid.h"

namespace lidarscope::core {

struct GroupingOptions {
  double angleDegrees = 20.0;  ///< 90 disables the direction test
  int maxGapVoxels = 1;        ///< 1..4
  std::size_t minVoxels = 5;
  /// False: linear voxels join whatever their e0 (the objects' grouping: a sparse wire's e0
  /// follow the scan lines across it); surfaces keep the test.
  bool linearDirections = true;
  void validate() const;
};

struct VoxelComponent {
  std::uint8_t classLabel = kUnknownClass;
  std::size_t voxels = 0;
  std::size_t points = 0;
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< extent, local frame, voxel boundaries
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Vector3f direction =
      Eigen::Vector3f::Zero();  ///< main e0 (linear) or e2 (surface); 0 otherwise
};

struct VoxelGrouping {
  std::vector<std::uint32_t> voxelComponent;  ///< per voxel: 0 none, else id (components[id - 1])
  std::vector<VoxelComponent> components;     ///< ids in order of their first voxel
};

void groupVoxels(const VoxelGrid& grid, const std::vector<EigenFeature>& features,
                 const VoxelClasses& classes, const GroupingOptions& options, VoxelGrouping& out,
                 TaskContext& task = TaskContext::none());

/// Adds (or overwrites) the per-point field "component" (u32, 0 = none).
void attachComponentsToPoints(const VoxelGrid& grid, const VoxelGrouping& grouping,
                              PointCloud& cloud);

}  // namespace lidarscope::core
