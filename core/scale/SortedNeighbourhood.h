#pragma once
// One query point's neighbours sorted by distance, so that the covariance, density and curvature
// of the k nearest are cheap for every k. Scale selection tries many k per point (an iteration,
// an argmin over a range): one tree query and one sort per point, instead of one query per
// candidate scale. Sums over the first k are kept at a cursor that moves forward (the k an
// iteration or a range scan visits mostly grow), restarting from 0 only when k shrinks; a full
// prefix table of moments per k cost a quarter of the run time in stores alone.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/grid/Moments.h"
#include "core/index/NearestBlocks.h"
#include "core/index/PointIndex.h"

namespace lidarscope::core {

class SortedNeighbourhood {
 public:
  /// The `maxCount` nearest points of the index's point at sorted `position` (itself included).
  void gatherNearest(const PointIndex& index, std::uint32_t position, std::size_t maxCount);
  /// Every point within `radius` of the point at sorted `position` (itself included).
  void gatherWithin(const PointIndex& index, std::uint32_t position, float radius);
  /// Makes sure the list holds every neighbour within `radius` or at least the `maxCount` nearest,
  /// whichever is fewer, by radius queries that start from a density guess (no-op when it does).
  /// Cheaper than a k-nearest query for large k: nanoflann's k-list insertion is O(k) per point.
  void extendTo(const PointIndex& index, std::uint32_t position, double radius,
                std::size_t maxCount);
  /// The list holds every neighbour closer than this (countWithin is exact up to it).
  double completeRadius() const noexcept { return m_completeRadius; }

  /// Neighbours gathered (k ranges over 1..size()).
  std::size_t size() const noexcept { return m_position.size(); }
  /// Distance of the k-th nearest (k >= 1).
  double distance(std::size_t k) const;
  /// How many neighbours lie within `radius` (at most size()).
  std::size_t countWithin(double radius) const;
  /// Neighbours' sorted positions in the index, nearest first.
  const std::vector<std::uint32_t>& positions() const noexcept { return m_position; }
  /// Neighbours relative to the query point, nearest first.
  const std::vector<Eigen::Vector3f>& offsets() const noexcept { return m_offset; }
  /// The query point (local frame).
  const Eigen::Vector3d& queryPoint() const noexcept { return m_query; }

  /// Moments of the k nearest relative to the query point (covariance() is unbiased, k >= 2).
  const Moments& moments(std::size_t k) { return advanceTo(k).moments; }
  Eigen::Matrix3d covariance(std::size_t k) { return moments(k).covariance(); }
  /// Mean of the k nearest, relative to the query point.
  Eigen::Vector3d mean(std::size_t k) { return moments(k).mean(); }
  /// Mean squared distance of the k nearest to the query point.
  double meanSquaredDistance(std::size_t k) {
    return advanceTo(k).squared / static_cast<double>(k);
  }
  /// Variance of the squared distances of the k nearest (the spread of rho^2 in curvature fits).
  double squaredDistanceVariance(std::size_t k);
  /// Surface density of the k nearest: k / (pi r_k^2), points per m^2.
  double density(std::size_t k) const;

 private:
  struct RunningSums {
    std::size_t k = 0;
    Moments moments;
    double squared = 0.0;  // sum |d|^2
    double fourth = 0.0;   // sum |d|^4
  };
  /// Fills m_offset for m_position (nearest first) and resets the cursor.
  void prepare(const PointIndex& index, const Eigen::Vector3f& query);
  const RunningSums& advanceTo(std::size_t k);

  Eigen::Vector3d m_query = Eigen::Vector3d::Zero();
  double m_completeRadius = 0.0;
  std::vector<std::uint32_t> m_position;
  std::vector<float> m_squared;         // squared distances, ascending
  const PointIndex* m_index = nullptr;  // of the last gather (its distances bound the next query)
  std::vector<Eigen::Vector3f> m_offset;
  RunningSums m_cursor;
  NearestBlocks m_blocks;  // k-nearest lists of consecutive points from one gather
};

}  // namespace lidarscope::core
