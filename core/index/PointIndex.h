#pragma once
// A k-d tree over a cloud's (local, float) positions for exact per-point neighbourhoods: radius
// and k-nearest queries. nanoflann does the tree; this wraps it so that the rest of the core
// never sees its templates. Used by the cube-vs-sphere analysis and by scale selection.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/cloud/PointCloud.h"

namespace lidarscope::core {

class PointIndex {
 public:
  /// Builds the tree (O(n log n)); the cloud must outlive the index and keep its positions.
  explicit PointIndex(const PointCloud& cloud);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  /// Indices of the points within `radius` of `query` (local frame), unsorted. `out` is reused.
  void radius(const Eigen::Vector3f& query, float radius, std::vector<std::uint32_t>& out) const;
  /// The k nearest points of `query`, nearest first (fewer when the cloud is smaller).
  void nearest(const Eigen::Vector3f& query, std::size_t k, std::vector<std::uint32_t>& out) const;

  const PointCloud& cloud() const noexcept { return m_cloud; }

 private:
  struct Tree;
  const PointCloud& m_cloud;
  std::unique_ptr<Tree> m_tree;
};

}  // namespace lidarscope::core
