#pragma once
// NDT-Octree (perception_oru's oc_tree rule): root cells of octreeRootSize metres; a leaf keeps its
// points until it holds more than octreeMaxPoints and is larger than the smallest cell size, then
// splits into 8. Leaves with enough points carry a Gaussian; a point scores against its leaf.

#include <Eigen/Core>
#include <vector>

#include "core/common/TaskContext.h"
#include "core/ndt/NdtCell.h"
#include "core/ndt/OccupancyModel.h"

namespace lidarscope::core {

class NdtOctree : public OccupancyModel {
 public:
  NdtOctree(const PointCloud& cloud, const NdtOptions& options, int threads = 0,
            TaskContext& task = TaskContext::none());

  double score(const Eigen::Vector3d& point) const override;
  std::size_t cellCount() const override { return m_cells.size(); }

  const std::vector<NdtCell>& cells() const noexcept { return m_cells; }
  /// Edge of each cell's leaf (same order as cells()), metres.
  const std::vector<double>& cellSizes() const noexcept { return m_cellSizes; }
  /// Leaves at each depth (0 = root size), for the report.
  std::vector<std::size_t> leavesPerDepth() const;

 private:
  struct Node {
    Eigen::Vector3d low;  // corner, local frame
    double size = 0.0;
    std::int32_t firstChild = -1;  // 8 consecutive nodes, or -1 for a leaf
    std::int32_t cell = -1;        // index into m_cells for a leaf with a Gaussian
    std::int32_t depth = 0;
  };
  void split(std::size_t node, std::vector<std::uint32_t>& indices, std::size_t begin,
             std::size_t end, const PointCloud& cloud, const NdtOptions& options);
  const Node* leafOf(const Eigen::Vector3d& point) const;

  std::vector<Node> m_nodes;
  std::vector<NdtCell> m_cells;
  std::vector<double> m_cellSizes;
  double m_rootSize = 4.0;
  std::vector<std::pair<std::uint64_t, std::int32_t>> m_roots;  // packed root key -> node, sorted
};

}  // namespace lidarscope::core
