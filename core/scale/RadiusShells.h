#pragma once
// One query point's neighbours up to the largest of a list of radii, binned by that list: the
// moments within each radius come from one tree query and no sort (Demantke's selection tries
// every radius; sorting thousands of neighbours per point would dominate).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/grid/Moments.h"
#include "core/index/PointIndex.h"

namespace lidarscope::core {

class RadiusShells {
 public:
  /// Neighbours of the point at sorted `position` within radii.back(); radii ascending.
  void gather(const PointIndex& index, std::uint32_t position, const std::vector<double>& radii);
  /// Moments (relative to the query point) of the neighbours within radii[shell].
  const Moments& within(std::size_t shell) const { return m_within[shell]; }

 private:
  std::vector<std::uint32_t> m_positions;
  std::vector<Moments> m_within;
};

}  // namespace lidarscope::core
