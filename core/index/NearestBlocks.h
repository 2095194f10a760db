#pragma once
// Exact k-nearest queries for consecutive points of a PointIndex's Morton order, sharing one
// candidate gather per block of nearby points. Scale selection asks for the 100 nearest of every
// point in turn; a tree query per point spent about half its time keeping nanoflann's k-list
// sorted. Here one radius query around a block of up to 32 consecutive points gathers candidates
// for all of them; each point then takes the distances to the candidates, keeps those inside the
// ball that the gather is guaranteed to cover for it, and selects and sorts the k smallest. When
// that ball holds fewer than k, the answer is not guaranteed and the caller asks the tree instead.
//
// Distances are computed as nanoflann computes them (float, dx^2 + dy^2 + dz^2 in that order), so
// the lists equal the tree's, except that points at exactly the k-th distance are taken by
// position (the tree takes them in its traversal order).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/index/PointIndex.h"

namespace lidarscope::core {

class NearestBlocks {
 public:
  /// The k nearest of the point at sorted `position` (itself included), nearest first, with their
  /// squared distances; `reach` is a guess of the k-th distance (a neighbour's). False when the
  /// block's gather cannot guarantee them: the outputs are then unspecified.
  bool nearest(const PointIndex& index, std::uint32_t position, std::size_t k, float reach,
               std::vector<std::uint32_t>& positions, std::vector<float>& squaredDistances);

 private:
  void gatherBlock(const PointIndex& index, std::uint32_t position, float reach);
  /// Sorts m_keys, whose squared distances are at most rhoSquared.
  void sortKeys(float rhoSquared);

  const PointIndex* m_index = nullptr;
  std::uint32_t m_begin = 0;  // block: sorted positions [m_begin, m_end)
  std::uint32_t m_end = 0;
  Eigen::Vector3f m_centre = Eigen::Vector3f::Zero();
  float m_radius = 0.0F;  // every point within this of the centre is a candidate
  std::vector<std::uint32_t> m_candidates;
  std::vector<float> m_x, m_y, m_z;  // candidates' coordinates, for a vectorised distance loop
  std::vector<float> m_distance;
  std::vector<std::uint64_t>
      m_keys;  // (distance bits, position) of the candidates in a point's ball
  std::vector<std::uint64_t> m_sorted;
  std::vector<std::uint32_t> m_bucketOf;
  std::vector<std::uint32_t> m_bucketStart;
};

}  // namespace lidarscope::core
