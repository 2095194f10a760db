#pragma once
// What the ICRA 2011 evaluation scores: any map that says how occupied a point is, in [0, 1].
// NDT-Grid, NDT-Interpolated, NDT-Octree and the OctoMap reference implement it.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/cloud/PointCloud.h"

namespace lidarscope::core {

class OccupancyModel {
 public:
  virtual ~OccupancyModel() = default;
  /// Occupancy score of a local-frame point (NDT: unnormalised Gaussian; OctoMap: probability).
  virtual double score(const Eigen::Vector3d& point) const = 0;
  /// Cells (or leaves) that carry a score, for the report.
  virtual std::size_t cellCount() const = 0;

  /// score() of every point, in parallel (deterministic: each point independent).
  std::vector<double> scoreAll(const std::vector<Eigen::Vector3d>& points, int threads) const;
};

}  // namespace lidarscope::core
