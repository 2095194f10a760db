#include "core/scale/RadiusShells.h"

#include <algorithm>
#include <cmath>

namespace lidarscope::core {

void RadiusShells::gather(const PointIndex& index, std::uint32_t position,
                          const std::vector<double>& radii) {
  const Eigen::Vector3f query = index.sortedPoint(position);
  index.radiusSorted(query, static_cast<float>(radii.back()), m_positions);
  m_within.assign(radii.size(), Moments{});
  for (std::uint32_t s : m_positions) {
    const Eigen::Vector3f offset = index.sortedPoint(s) - query;
    const double distance = std::sqrt(static_cast<double>(offset.squaredNorm()));
    // The innermost radius that holds it (the tree already guaranteed the outermost).
    const auto shell = static_cast<std::size_t>(
        std::lower_bound(radii.begin(), radii.end(), distance) - radii.begin());
    m_within[std::min(shell, radii.size() - 1)].add(offset.cast<double>());
  }
  for (std::size_t shell = 1; shell < radii.size(); ++shell) {
    m_within[shell] += m_within[shell - 1];
  }
}

}  // namespace lidarscope::core
