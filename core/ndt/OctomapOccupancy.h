#pragma once
// The occupancy reference of the ICRA 2011 evaluation: an OctoMap OcTree (liboctomap) built by
// inserting the scan with ray casting from the sensor origin, default sensor model (hit 0.7,
// miss 0.4, clamping 0.12 / 0.97). The score is the leaf's occupancy probability, 0.5 where the
// map knows nothing. octomap's headers stay in the .cpp.

#include <Eigen/Core>
#include <memory>

#include "core/ndt/OccupancyModel.h"

namespace lidarscope::core {

class OctomapOccupancy : public OccupancyModel {
 public:
  /// `sensor` in the cloud's local frame. Throws ParameterError for a bad resolution.
  OctomapOccupancy(const PointCloud& cloud, const Eigen::Vector3d& sensor, double resolution);
  ~OctomapOccupancy() override;

  double score(const Eigen::Vector3d& point) const override;
  std::size_t cellCount() const override;
  /// Leaves whose probability is above 0.5.
  std::size_t occupiedLeaves() const;

 private:
  struct Tree;
  std::unique_ptr<Tree> m_tree;
};

}  // namespace lidarscope::core
