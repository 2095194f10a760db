#include "core/grid/VoxelGrid.h"

#include <cmath>
#include <string>

#include "core/common/Error.h"

namespace lidarscope::core {

VoxelGrid::VoxelGrid(double voxelSize) : m_voxelSize(voxelSize), m_inverseVoxelSize(1.0 / voxelSize) {
  if (!(voxelSize > 0.0) || !std::isfinite(voxelSize)) {
    throw ParameterError("voxel size must be a positive number of metres (got " +
                         std::to_string(voxelSize) + ")");
  }
}

VoxelKey VoxelGrid::keyOf(const Eigen::Vector3f& position) const {
  VoxelKey key;
  std::int32_t* out[3] = {&key.i, &key.j, &key.k};
  for (int axis = 0; axis < 3; ++axis) {
    const double cell = std::floor(static_cast<double>(position[axis]) * m_inverseVoxelSize);
    if (!(cell >= -VoxelKey::kRange && cell < VoxelKey::kRange)) {
      throw ParameterError("point at " + std::to_string(position[axis]) + " m on " +
                           std::string(1, char('x' + axis)) + " lies outside the voxel grid's " +
                           "range of +-2^20 voxels of " + std::to_string(m_voxelSize) +
                           " m: use a larger voxel size");
    }
    *out[axis] = static_cast<std::int32_t>(cell);
  }
  return key;
}

std::optional<std::uint32_t> VoxelGrid::find(const VoxelKey& key) const {
  const auto it = m_index.find(key.packed());
  if (it == m_index.end()) {
    return std::nullopt;
  }
  return it->second;
}

std::uint32_t VoxelGrid::voxelFor(const VoxelKey& key) {
  const auto [it, inserted] = m_index.try_emplace(key.packed(), static_cast<std::uint32_t>(m_keys.size()));
  if (inserted) {
    m_keys.push_back(key);
    m_moments.emplace_back();
  }
  return it->second;
}

void VoxelGrid::build(const PointCloud& cloud, TaskContext& task) {
  m_keys.clear();
  m_moments.clear();
  m_pointVoxel.clear();
  m_index.clear();
  // Lidar clouds hold several points per occupied voxel: reserve for one voxel per 4 points.
  m_index.reserve(cloud.size() / 4 + 16);
  m_keys.reserve(cloud.size() / 4 + 16);
  m_moments.reserve(cloud.size() / 4 + 16);
  insertPoints(cloud.x().data(), cloud.y().data(), cloud.z().data(), cloud.size(), task);
}

std::size_t VoxelGrid::insertPoints(const float* x, const float* y, const float* z,
                                    std::size_t count, TaskContext& task) {
  const std::size_t firstNewVoxel = m_keys.size();
  const std::size_t firstPoint = m_pointVoxel.size();
  if (firstPoint + count > UINT32_MAX) {
    throw ParameterError("the voxel grid indexes at most 2^32 - 1 points");
  }
  m_pointVoxel.resize(firstPoint + count);
  // Consecutive lidar points usually share a voxel: remember the last one to skip the hash.
  std::uint64_t lastPacked = ~0ULL;
  std::uint32_t lastVoxel = 0;
  constexpr std::size_t kBlock = 1 << 16;
  for (std::size_t start = 0; start < count; start += kBlock) {
    task.checkCancelled();
    task.reportProgress(static_cast<double>(start) / static_cast<double>(count), "voxelize");
    const std::size_t end = std::min(count, start + kBlock);
    for (std::size_t p = start; p < end; ++p) {
      const Eigen::Vector3f position(x[p], y[p], z[p]);
      const VoxelKey key = keyOf(position);
      const std::uint64_t packed = key.packed();
      if (packed != lastPacked) {
        lastVoxel = voxelFor(key);
        lastPacked = packed;
      }
      m_pointVoxel[firstPoint + p] = lastVoxel;
      m_moments[lastVoxel].add(position.cast<double>() - centre(key));
    }
  }
  task.reportProgress(1.0, "voxelize");
  return firstNewVoxel;
}

void VoxelGrid::removePoint(std::size_t pointIndex, const Eigen::Vector3f& position) {
  const std::uint32_t voxel = m_pointVoxel.at(pointIndex);
  m_moments[voxel].remove(position.cast<double>() - centre(m_keys[voxel]));
}

Eigen::Vector3d VoxelGrid::mean(std::size_t voxel) const {
  return centre(m_keys[voxel]) + m_moments[voxel].mean();
}

double VoxelGrid::bytesPerVoxel() const {
  if (m_keys.empty()) {
    return 0.0;
  }
  const double records = static_cast<double>(sizeof(VoxelKey) + sizeof(Moments));
  const double hash = static_cast<double>(m_index.capacity()) *
                      static_cast<double>(sizeof(std::pair<std::uint64_t, std::uint32_t>) + 1) /
                      static_cast<double>(m_keys.size());
  return records + hash;
}

}  // namespace lidarscope::core
