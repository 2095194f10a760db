#pragma once
// Sparse voxel grid of sufficient statistics (algorithms.md §1), the structure every later stage
// (support sums, features, playback) reads.

#include <absl/container/flat_hash_map.h>

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/common/TaskContext.h"
#include "core/grid/Moments.h"
#include "core/grid/VoxelKey.h"

namespace lidarscope::core {

/// Occupied voxels in creation order, each with its key and the moments of its points relative to
/// the voxel's centre; a hash map from key to voxel index; and, for points inserted through
/// insertCloud / insertPoints, the voxel index of every point.
///
/// Coordinates are the cloud's local frame (PointCloud::origin() removed); voxel (i, j, k) spans
/// [i v, (i + 1) v) on x and so on. Voxel indices are stable: a voxel emptied by removal keeps its
/// slot with n = 0. Memory: sizeof(Moments) + 8 bytes of key per voxel plus the hash map (about
/// 16 bytes per voxel at its load factor) and 4 bytes per point. Not thread-safe for mutation.
class VoxelGrid {
 public:
  /// Throws ParameterError unless voxelSize is positive and finite.
  explicit VoxelGrid(double voxelSize);

  double voxelSize() const noexcept { return m_voxelSize; }
  std::size_t voxelCount() const noexcept { return m_keys.size(); }
  std::size_t pointCount() const noexcept { return m_pointVoxel.size(); }

  /// Clears the grid and inserts every point of cloud (batch voxelisation).
  void build(const PointCloud& cloud, TaskContext& task = TaskContext::none());
  /// Appends points (a batch of a stream); point indices continue from pointCount(). Returns the
  /// index of the first voxel created by this call (voxels from there on are new).
  std::size_t insertPoints(const float* x, const float* y, const float* z, std::size_t count,
                           TaskContext& task = TaskContext::none());
  /// Subtracts one earlier-inserted point's contribution from its voxel. The point keeps its
  /// voxel index; removing a point twice is the caller's error.
  void removePoint(std::size_t pointIndex, const Eigen::Vector3f& position);

  const VoxelKey& key(std::size_t voxel) const noexcept { return m_keys[voxel]; }
  const Moments& moments(std::size_t voxel) const noexcept { return m_moments[voxel]; }
  const std::vector<VoxelKey>& keys() const noexcept { return m_keys; }
  const std::vector<Moments>& allMoments() const noexcept { return m_moments; }
  /// Voxel index of every inserted point.
  const std::vector<std::uint32_t>& pointVoxel() const noexcept { return m_pointVoxel; }

  std::optional<std::uint32_t> find(const VoxelKey& key) const;
  /// Key of the voxel holding a local-frame position; throws ParameterError outside the key range
  /// (+-2^20 voxels) or for NaN.
  VoxelKey keyOf(const Eigen::Vector3f& position) const;
  Eigen::Vector3d centre(const VoxelKey& key) const {
    return (Eigen::Vector3d(key.i, key.j, key.k).array() + 0.5).matrix() * m_voxelSize;
  }
  /// Mean and unbiased covariance of voxel's points in the local frame.
  Eigen::Vector3d mean(std::size_t voxel) const;
  Eigen::Matrix3d covariance(std::size_t voxel) const { return m_moments[voxel].covariance(); }

  /// Bytes held per occupied voxel (records plus hash map), for the benchmarks.
  double bytesPerVoxel() const;

 private:
  std::uint32_t voxelFor(const VoxelKey& key);

  double m_voxelSize;
  double m_inverseVoxelSize;
  std::vector<VoxelKey> m_keys;
  std::vector<Moments> m_moments;
  std::vector<std::uint32_t> m_pointVoxel;
  absl::flat_hash_map<std::uint64_t, std::uint32_t> m_index;
};

}  // namespace lidarscope::core
