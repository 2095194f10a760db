#pragma once
// Context features that need no labels, from the voxel columns of a coarse horizontal grid: how
// high a voxel stands above the local ground, and what the column it stands in looks like. A wire
// is high above the ground in a column with nothing below it; a pole's column reaches from the
// ground to its top; a facade's and a tree's columns are tall too but differ at the smaller radii.
// Definitions (docs/algorithms.md, "Column context"): cells of cellSize metres on x and y; a
// cell's bottom and top are its lowest and highest occupied voxels; the local ground of a cell is
// the lowest bottom among the cells within groundReach cells of it (a square of 5 x 5 m by
// default: the street beside a car or a facade's foot).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/features/ComponentContext.h"
#include "core/grid/VoxelGrid.h"

namespace lidarscope::core {

enum class ContextFeature {
  HeightAboveGround,  ///< voxel centre minus the local ground (m)
  ColumnExtent,       ///< the cell's top minus its bottom (m)
  BelowColumnTop,     ///< the cell's top minus the voxel centre (m)
  /// The shape of the voxel's component above the ground (ComponentContext.h); 0 on the ground.
  ComponentVerticalExtent,    ///< its top minus its bottom (m)
  ComponentHorizontalExtent,  ///< the diagonal of its horizontal bounding box (m)
  ComponentVerticality,       ///< |z| of its principal axis
};
inline constexpr int kContextFeatureCount = 6;
/// Whether `feature` reads the voxel's component, which a tiled run joins across tiles.
inline bool isComponentFeature(ContextFeature feature) {
  return feature >= ContextFeature::ComponentVerticalExtent;
}

std::string_view contextFeatureName(ContextFeature feature);
/// The feature of `name` ("height_above_ground", ...), none for another name.
std::optional<ContextFeature> parseContextFeature(std::string_view name);

struct ColumnContextOptions {
  double cellSize = 1.0;
  int groundReach = 2;
  /// Voxels standing more than this above the local ground form the components (m): above a
  /// curb, below a car's roof.
  double objectHeight = 0.5;

  /// Throws ParameterError for a cell that is not a positive length, or a negative reach.
  void validate() const;
  bool operator==(const ColumnContextOptions& other) const {
    return cellSize == other.cellSize && groundReach == other.groundReach &&
           objectHeight == other.objectHeight;
  }
  bool operator!=(const ColumnContextOptions& other) const { return !(*this == other); }
};

/// Every context feature of every voxel of one grid.
class VoxelContext {
 public:
  /// Fills the features of `grid`'s voxels (keys only: a tiled run's grid will do). `tile`: the
  /// grid is one tile's of a batch, whose components join across tiles (describeComponents).
  void compute(const VoxelGrid& grid, const ColumnContextOptions& options = {},
               const TileComponents* tile = nullptr);
  std::size_t voxelCount() const { return m_values.size() / kContextFeatureCount; }
  float value(std::size_t voxel, ContextFeature feature) const {
    return m_values[voxel * kContextFeatureCount + static_cast<std::size_t>(feature)];
  }

 private:
  std::vector<float> m_values;  ///< voxel v's features at [v * kContextFeatureCount, ...)
};

}  // namespace lidarscope::core
