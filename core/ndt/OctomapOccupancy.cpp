#include "core/ndt/OctomapOccupancy.h"

#include <octomap/OcTree.h>

#include <cmath>

#include "core/common/Error.h"

namespace lidarscope::core {

struct OctomapOccupancy::Tree {
  explicit Tree(double resolution) : tree(resolution) {}
  octomap::OcTree tree;
};

OctomapOccupancy::OctomapOccupancy(const PointCloud& cloud, const Eigen::Vector3d& sensor,
                                   double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw ParameterError("OctoMap: the resolution must be a positive number of metres");
  }
  m_tree = std::make_unique<Tree>(resolution);
  octomap::Pointcloud scan;
  scan.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    scan.push_back(cloud.x()[i], cloud.y()[i], cloud.z()[i]);
  }
  const octomap::point3d origin(static_cast<float>(sensor.x()), static_cast<float>(sensor.y()),
                                static_cast<float>(sensor.z()));
  m_tree->tree.insertPointCloud(scan, origin);
}

OctomapOccupancy::~OctomapOccupancy() = default;

double OctomapOccupancy::score(const Eigen::Vector3d& point) const {
  if (!point.allFinite()) {
    return 0.5;
  }
  const octomap::OcTreeNode* node = m_tree->tree.search(point.x(), point.y(), point.z());
  return node != nullptr ? node->getOccupancy() : 0.5;
}

std::size_t OctomapOccupancy::cellCount() const { return m_tree->tree.getNumLeafNodes(); }

std::size_t OctomapOccupancy::occupiedLeaves() const {
  std::size_t occupied = 0;
  for (auto it = m_tree->tree.begin_leafs(); it != m_tree->tree.end_leafs(); ++it) {
    occupied += m_tree->tree.isNodeOccupied(*it) ? 1 : 0;
  }
  return occupied;
}

}  // namespace lidarscope::core
