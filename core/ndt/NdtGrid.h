#pragma once
// NDT-Grid: one Gaussian per occupied cell of a regular grid; a point scores against the cell that
// holds it. The cells come from the project's voxel grid (one radix-sorted pass, exact moments).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/common/TaskContext.h"
#include "core/grid/VoxelGrid.h"
#include "core/ndt/NdtCell.h"
#include "core/ndt/OccupancyModel.h"

namespace lidarscope::core {

class NdtGrid : public OccupancyModel {
 public:
  /// Builds the cells of `cloud` (parallel over cells). Throws ParameterError for bad options.
  NdtGrid(const PointCloud& cloud, const NdtOptions& options, int threads = 0,
          TaskContext& task = TaskContext::none());

  double score(const Eigen::Vector3d& point) const override;
  std::size_t cellCount() const override { return m_cells.size(); }

  /// The cell with grid index (i, j, k), if it has a Gaussian.
  const NdtCell* cellAt(std::int64_t i, std::int64_t j, std::int64_t k) const;
  /// Grid index of the cell holding a local point (floor(x / cell size)).
  std::array<std::int64_t, 3> indexOf(const Eigen::Vector3d& point) const;
  /// Centre of cell (i, j, k), local frame.
  Eigen::Vector3d centreOf(std::int64_t i, std::int64_t j, std::int64_t k) const;
  double cellSize() const noexcept { return m_grid.voxelSize(); }
  const std::vector<NdtCell>& cells() const noexcept { return m_cells; }

 private:
  VoxelGrid m_grid;
  std::vector<NdtCell> m_cells;             // cells with a Gaussian
  std::vector<std::int32_t> m_cellOfVoxel;  // voxel -> m_cells index or -1
};

/// NDT-Interpolated: s(x) = sum over the 8 cells whose centres surround x of w_c p_c(x), with
/// trilinear weights (sum 1); cells without a Gaussian contribute 0. At a cell centre it is the
/// grid's score.
class NdtInterpolated : public OccupancyModel {
 public:
  NdtInterpolated(const PointCloud& cloud, const NdtOptions& options, int threads = 0,
                  TaskContext& task = TaskContext::none())
      : m_grid(cloud, options, threads, task) {}

  double score(const Eigen::Vector3d& point) const override;
  std::size_t cellCount() const override { return m_grid.cellCount(); }
  const NdtGrid& grid() const noexcept { return m_grid; }

  /// The 8 surrounding cells' indices and weights (for tests and the renderer).
  struct Neighbour {
    std::array<std::int64_t, 3> index;
    double weight;
  };
  std::array<Neighbour, 8> neighbours(const Eigen::Vector3d& point) const;

 private:
  NdtGrid m_grid;
};

}  // namespace lidarscope::core
