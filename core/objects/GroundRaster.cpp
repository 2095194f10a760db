#include "core/objects/GroundRaster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lidarscope::core {

namespace {
/// Whether any of v's 26 neighbours is occupied.
bool supported(const VoxelGrid& grid, std::size_t v) {
  const VoxelKey& key = grid.key(v);
  for (int dk = -1; dk <= 1; ++dk) {
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if ((di != 0 || dj != 0 || dk != 0) && grid.find({key.i + di, key.j + dj, key.k + dk})) {
          return true;
        }
      }
    }
  }
  return false;
}
}  // namespace

GroundRaster::GroundRaster(const VoxelGrid& grid, double cellSize) : m_cellSize(cellSize) {
  if (grid.voxelCount() == 0) {
    return;
  }
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  for (std::size_t v = 0; v < grid.voxelCount(); ++v) {
    const Eigen::Vector3d c = grid.centre(grid.key(v));
    low = low.cwiseMin(c.head<2>());
    high = high.cwiseMax(c.head<2>());
  }
  m_origin = (low / cellSize).array().floor().matrix() * cellSize;
  m_columns = static_cast<int>(std::floor((high.x() - m_origin.x()) / cellSize)) + 1;
  m_rows = static_cast<int>(std::floor((high.y() - m_origin.y()) / cellSize)) + 1;
  const std::size_t cells = static_cast<std::size_t>(m_columns) * static_cast<std::size_t>(m_rows);
  std::vector<float> lowest(cells, std::numeric_limits<float>::quiet_NaN());
  for (std::size_t v = 0; v < grid.voxelCount(); ++v) {
    const Eigen::Vector3d c = grid.centre(grid.key(v));
    float& cellLow = lowest[cellOf(c.x(), c.y())];
    if ((std::isnan(cellLow) || c.z() < cellLow) && supported(grid, v)) {
      cellLow = static_cast<float>(c.z());
    }
  }
  m_ground.assign(cells, std::numeric_limits<float>::quiet_NaN());
  for (int row = 0; row < m_rows; ++row) {
    for (int column = 0; column < m_columns; ++column) {
      float ground = std::numeric_limits<float>::quiet_NaN();
      for (int r = std::max(0, row - 1); r <= std::min(m_rows - 1, row + 1); ++r) {
        for (int c = std::max(0, column - 1); c <= std::min(m_columns - 1, column + 1); ++c) {
          const float near = lowest[cell(c, r)];
          if (!std::isnan(near) && (std::isnan(ground) || near < ground)) {
            ground = near;
          }
        }
      }
      m_ground[cell(column, row)] = ground;
    }
  }
}

std::size_t GroundRaster::cellOf(double x, double y) const {
  const int column =
      std::clamp(static_cast<int>(std::floor((x - m_origin.x()) / m_cellSize)), 0, m_columns - 1);
  const int row =
      std::clamp(static_cast<int>(std::floor((y - m_origin.y()) / m_cellSize)), 0, m_rows - 1);
  return cell(column, row);
}

}  // namespace lidarscope::core
