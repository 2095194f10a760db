#pragma once
// The ground under the objects and the obstacle map: square cells holding the lowest voxel
// centre among the cell and its eight neighbours, counting only voxels with an occupied
// neighbour (a lone return metres below the road, a reflection, is not the ground). It follows a
// sloped street cell by cell, where the column context's 5 m reach reads a 15 % slope as 0.4 m.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/grid/VoxelGrid.h"

namespace lidarscope::core {

class GroundRaster {
 public:
  /// Cells of `cellSize` over `grid`'s voxels (grid frame).
  GroundRaster(const VoxelGrid& grid, double cellSize);

  double cellSize() const { return m_cellSize; }
  const Eigen::Vector2d& origin() const { return m_origin; }  ///< the lower-left corner
  int columns() const { return m_columns; }
  int rows() const { return m_rows; }  ///< row 0 at the lowest y
  std::size_t cell(int column, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(m_columns) +
           static_cast<std::size_t>(column);
  }
  /// The cell holding (x, y); the point must lie within the grid's voxels' extent.
  std::size_t cellOf(double x, double y) const;
  /// The ground height of a cell; NaN where no supported voxel is near.
  float ground(std::size_t cell) const { return m_ground[cell]; }
  const std::vector<float>& grounds() const { return m_ground; }

 private:
  double m_cellSize;
  Eigen::Vector2d m_origin = Eigen::Vector2d::Zero();
  int m_columns = 0;
  int m_rows = 0;
  std::vector<float> m_ground;
};

}  // namespace lidarscope::core
