#pragma once
// A class per voxel (from any classifier), its confidence, and their export as point fields.

#include <cstdint>
#include <string>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/grid/VoxelGrid.h"

namespace lidarscope::core {

/// Label of voxels without features (too few support points): shown and exported as "unknown".
constexpr std::uint8_t kUnknownClass = 255;

struct VoxelClasses {
  std::vector<std::string> names;   ///< class index -> name
  std::vector<std::uint8_t> label;  ///< per voxel: class index or kUnknownClass
  std::vector<float>
      confidence;  ///< per voxel: posterior (GMM) or margin (thresholds), 0 for unknown

  std::string nameOf(std::uint8_t index) const {
    return index < names.size() ? names[index] : std::string("unknown");
  }
};

/// Adds (or overwrites) the per-point fields "class" (u8, kUnknownClass = unknown) and
/// "confidence" (f32) from the voxel of each point.
void attachClassesToPoints(const VoxelGrid& grid, const VoxelClasses& classes, PointCloud& cloud);
/// The same for classes indexed by pointToClass[p], or by p itself when it is null (per-point
/// classes, e.g. from features at a selected scale).
void attachClassesToPoints(const std::vector<std::uint32_t>* pointToClass,
                           const VoxelClasses& classes, PointCloud& cloud);

}  // namespace lidarscope::core
