#include "core/ndt/NdtGrid.h"

#include <cmath>
#include <limits>

#include "core/common/Parallel.h"

namespace lidarscope::core {

NdtGrid::NdtGrid(const PointCloud& cloud, const NdtOptions& options, int threads, TaskContext& task)
    : m_grid((options.validate(), options.cellSize)) {
  m_grid.build(cloud, task);
  const std::size_t voxels = m_grid.voxelCount();
  // Cells per fixed chunk of voxels, joined in chunk order: deterministic, and no per-voxel
  // record for the many voxels below minPoints (a full per-voxel array would cost more in
  // first-touch page faults than the cells' computation).
  constexpr std::size_t kGrain = 4096;
  std::vector<std::vector<std::pair<std::uint32_t, NdtCell>>> chunks((voxels + kGrain - 1) /
                                                                     kGrain);
  parallelChunks(voxels, kGrain, threads, [&](std::size_t begin, std::size_t end) {
    task.checkCancelled();
    auto& made = chunks[begin / kGrain];
    for (std::size_t v = begin; v < end; ++v) {
      if (m_grid.count(v) < static_cast<std::uint64_t>(options.minPoints)) {
        continue;
      }
      if (auto cell = makeNdtCell(m_grid.moments(v), m_grid.centre(m_grid.key(v)), options)) {
        made.emplace_back(static_cast<std::uint32_t>(v), *cell);
      }
    }
  });
  m_cellOfVoxel.assign(voxels, -1);
  std::size_t total = 0;
  for (const auto& made : chunks) {
    total += made.size();
  }
  m_cells.reserve(total);
  for (const auto& made : chunks) {
    for (const auto& [voxel, cell] : made) {
      m_cellOfVoxel[voxel] = static_cast<std::int32_t>(m_cells.size());
      m_cells.push_back(cell);
    }
  }
  m_grid.find(
      VoxelKey{});  // builds the lookup index now: part of the build, not of the first query
}

std::array<std::int64_t, 3> NdtGrid::indexOf(const Eigen::Vector3d& point) const {
  const double size = m_grid.voxelSize();
  return {static_cast<std::int64_t>(std::floor(point.x() / size)),
          static_cast<std::int64_t>(std::floor(point.y() / size)),
          static_cast<std::int64_t>(std::floor(point.z() / size))};
}

Eigen::Vector3d NdtGrid::centreOf(std::int64_t i, std::int64_t j, std::int64_t k) const {
  return (Eigen::Vector3d(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k))
              .array() +
          0.5)
             .matrix() *
         m_grid.voxelSize();
}

const NdtCell* NdtGrid::cellAt(std::int64_t i, std::int64_t j, std::int64_t k) const {
  constexpr std::int64_t range = VoxelKey::kRange;
  if (i < -range || i >= range || j < -range || j >= range || k < -range || k >= range) {
    return nullptr;
  }
  const auto voxel = m_grid.find(VoxelKey{
      static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), static_cast<std::int32_t>(k)});
  if (!voxel || m_cellOfVoxel[*voxel] < 0) {
    return nullptr;
  }
  return &m_cells[static_cast<std::size_t>(m_cellOfVoxel[*voxel])];
}

double NdtGrid::score(const Eigen::Vector3d& point) const {
  if (!point.allFinite()) {
    return 0.0;
  }
  const auto index = indexOf(point);
  const NdtCell* cell = cellAt(index[0], index[1], index[2]);
  return cell != nullptr ? cell->score(point) : 0.0;
}

std::array<NdtInterpolated::Neighbour, 8> NdtInterpolated::neighbours(
    const Eigen::Vector3d& point) const {
  // The cell centres at or below the point in each axis, and the fraction of the way to the next.
  const double size = m_grid.cellSize();
  std::array<std::int64_t, 3> low{};
  double t[3];
  for (int a = 0; a < 3; ++a) {
    const double u = point[a] / size - 0.5;
    low[a] = static_cast<std::int64_t>(std::floor(u));
    t[a] = u - static_cast<double>(low[a]);
  }
  std::array<Neighbour, 8> out{};
  for (int corner = 0; corner < 8; ++corner) {
    double w = 1.0;
    std::array<std::int64_t, 3> index = low;
    for (int a = 0; a < 3; ++a) {
      const bool up = ((corner >> a) & 1) != 0;
      index[a] += up ? 1 : 0;
      w *= up ? t[a] : 1.0 - t[a];
    }
    out[static_cast<std::size_t>(corner)] = {index, w};
  }
  return out;
}

double NdtInterpolated::score(const Eigen::Vector3d& point) const {
  if (!point.allFinite()) {
    return 0.0;
  }
  double sum = 0.0;
  for (const Neighbour& n : neighbours(point)) {
    if (n.weight > 0.0) {
      if (const NdtCell* cell = m_grid.cellAt(n.index[0], n.index[1], n.index[2])) {
        sum += n.weight * cell->score(point);
      }
    }
  }
  return sum;
}

}  // namespace lidarscope::core
