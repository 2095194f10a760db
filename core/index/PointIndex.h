#pragma once
// A k-d tree over a cloud's (local, float) positions for exact per-point neighbourhoods: radius
// and k-nearest queries. nanoflann does the tree; this wraps it so that the rest of the core
// never sees its templates. Used by the cube-vs-sphere analysis and by scale selection.
//
// The tree reads a private copy of the positions, interleaved and in Morton (Z-curve) order:
// a leaf's points then share cache lines instead of costing three misses each in the cloud's
// structure-of-arrays. Callers that loop
// over every point do best to visit them in that order too (sortedPosition / originalIndex).

#include <Eigen/Core>
#include <cstdint>
#include <limits>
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

  // The same queries in sorted positions (0..size-1 in Morton order), for hot loops.
  /// The k nearest, nearest first, with their squared distances. `boundSquared`, when finite,
  /// must be at least the squared distance of the k-th nearest (e.g. from a nearby query's
  /// neighbours): the search then prunes with it from the start. The answer is the same.
  void nearestSorted(const Eigen::Vector3f& query, std::size_t k,
                     std::vector<std::uint32_t>& positions, std::vector<float>& squaredDistances,
                     float boundSquared = std::numeric_limits<float>::infinity()) const;
  /// Within `radius`, nearest first (ties by position), with their squared distances.
  void radiusSortedByDistance(const Eigen::Vector3f& query, float radius,
                              std::vector<std::uint32_t>& positions,
                              std::vector<float>& squaredDistances) const;
  /// Within `radius`, unsorted.
  void radiusSorted(const Eigen::Vector3f& query, float radius,
                    std::vector<std::uint32_t>& positions) const;
  Eigen::Vector3f sortedPoint(std::uint32_t position) const {
    return Eigen::Vector3f::Map(&m_points[3 * static_cast<std::size_t>(position)]);
  }
  std::uint32_t originalIndex(std::uint32_t position) const { return m_original[position]; }

  std::size_t size() const noexcept { return m_original.size(); }
  const PointCloud& cloud() const noexcept { return m_cloud; }

 private:
  struct Tree;
  const PointCloud& m_cloud;
  std::vector<float> m_points;            // x y z per sorted position
  std::vector<std::uint32_t> m_original;  // sorted position -> cloud index
  std::unique_ptr<Tree> m_tree;
};

}  // namespace lidarscope::core
