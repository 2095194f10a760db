#include "core/scale/SortedNeighbourhood.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lidarscope::core {

void SortedNeighbourhood::gatherNearest(const PointIndex& index, std::uint32_t position,
                                        std::size_t maxCount) {
  const Eigen::Vector3f query = index.sortedPoint(position);
  // The previous query's k-th distance guesses this one's (the points come in Morton order, so it
  // was near): the block gather answers with it when it can guarantee the answer.
  if (m_index == &index && maxCount > 0 && m_squared.size() >= maxCount &&
      m_blocks.nearest(index, position, maxCount, std::sqrt(m_squared[maxCount - 1]), m_position,
                       m_squared)) {
    prepare(index, query);
    m_completeRadius = distance(size());
    return;
  }
  // Warm start: the previous query (the points come in Morton order, so it is near) had at least
  // maxCount neighbours within sqrt(m_squared[maxCount - 1]); by the triangle inequality they lie
  // within that plus the step from it, which bounds this query's maxCount-th nearest.
  float bound = std::numeric_limits<float>::infinity();
  if (m_index == &index && m_squared.size() >= maxCount && maxCount > 0) {
    const float reach = std::sqrt(m_squared[maxCount - 1]) + (query - m_query.cast<float>()).norm();
    // Slightly over: nanoflann keeps only points strictly nearer than its worst distance.
    bound = reach * reach * (1.0F + 1e-5F) + std::numeric_limits<float>::min();
  }
  m_index = &index;
  index.nearestSorted(query, maxCount, m_position, m_squared, bound);  // nearest first
  if (m_position.size() == maxCount) {
    // The tree orders equal distances by its traversal, the blocks by position, and lattice data
    // (the Oakland blocks' 1 cm grid) ties often: everything within the k-th distance again,
    // sorted by (distance, position), so that both paths give one list and a single point's probe
    // equals the whole selection.
    // (Padded a little: the k found lie strictly inside, whatever the rounding of the root.)
    index.radiusSortedByDistance(query, std::sqrt(m_squared.back()) * (1.0F + 1e-5F), m_position,
                                 m_squared);
    m_position.resize(maxCount);
    m_squared.resize(maxCount);
  }
  prepare(index, query);
  // Everything nearer than the farthest returned is in the list (all of the cloud if it is
  // smaller).
  m_completeRadius = m_position.size() < maxCount ? std::numeric_limits<double>::infinity()
                                                  : (m_squared.empty() ? 0.0 : distance(size()));
}

void SortedNeighbourhood::gatherWithin(const PointIndex& index, std::uint32_t position,
                                       float radius) {
  const Eigen::Vector3f query = index.sortedPoint(position);
  index.radiusSortedByDistance(query, radius, m_position, m_squared);
  prepare(index, query);
  m_completeRadius = radius;
}

void SortedNeighbourhood::extendTo(const PointIndex& index, std::uint32_t position, double radius,
                                   std::size_t maxCount) {
  maxCount = std::min(maxCount, index.size());
  if (size() >= maxCount || m_completeRadius >= radius) {
    return;
  }
  // Radius for maxCount at the density seen so far, 20 % over; grown until enough.
  double guess = radius;
  if (!m_squared.empty() && m_squared.back() > 0.0F) {
    guess = distance(size()) *
            std::sqrt(static_cast<double>(maxCount) / static_cast<double>(size())) * 1.2;
  }
  double r = std::min(radius, guess);
  for (int attempt = 0; attempt < 64; ++attempt) {
    gatherWithin(index, position, static_cast<float>(r));
    if (size() >= maxCount || r >= radius || size() == index.size()) {
      return;
    }
    r = std::min(radius, r * 1.5);
  }
}

void SortedNeighbourhood::prepare(const PointIndex& index, const Eigen::Vector3f& query) {
  m_query = query.cast<double>();
  m_offset.resize(m_position.size());
  for (std::size_t k = 0; k < m_position.size(); ++k) {
    m_offset[k] = index.sortedPoint(m_position[k]) - query;
  }
  m_cursor = RunningSums{};
}

double SortedNeighbourhood::distance(std::size_t k) const {
  return std::sqrt(static_cast<double>(m_squared[k - 1]));
}

std::size_t SortedNeighbourhood::countWithin(double radius) const {
  const auto squared = static_cast<float>(radius * radius);
  return static_cast<std::size_t>(std::upper_bound(m_squared.begin(), m_squared.end(), squared) -
                                  m_squared.begin());
}

const SortedNeighbourhood::RunningSums& SortedNeighbourhood::advanceTo(std::size_t k) {
  if (k < m_cursor.k) {
    m_cursor = RunningSums{};
  }
  for (std::size_t i = m_cursor.k; i < k; ++i) {
    const Eigen::Vector3d d = m_offset[i].cast<double>();
    const double d2 = d.squaredNorm();
    m_cursor.moments.add(d);
    m_cursor.squared += d2;
    m_cursor.fourth += d2 * d2;
  }
  m_cursor.k = k;
  return m_cursor;
}

double SortedNeighbourhood::squaredDistanceVariance(std::size_t k) {
  const RunningSums& sums = advanceTo(k);
  const double n = static_cast<double>(k);
  const double mean = sums.squared / n;
  return std::max(0.0, sums.fourth / n - mean * mean);
}

double SortedNeighbourhood::density(std::size_t k) const {
  const double r = distance(k);
  return r > 0.0 ? static_cast<double>(k) / (M_PI * r * r) : 0.0;
}

}  // namespace lidarscope::core
