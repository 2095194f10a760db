#pragma once
// An octree over a cloud's points for view-dependent level of detail: the window draws, within a
// point budget, a prefix of each visible leaf (DetailSelection). Each leaf's points are in a
// shuffled order, so any prefix is an even sample of the leaf and a leaf drawn in full is every
// one of its points. The points themselves stay where they are: the hierarchy is a permutation
// of their indices (4 bytes a point) and a small node array.
//
// Built from Morton codes of the points in the root cube, radix-sorted: a node's children are
// then contiguous runs of its range. A node splits while it holds more than leafPoints points and
// the codes have levels left (about 12 for 10^8 points: the code shares 64 bits with the index).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/common/TaskContext.h"

namespace lidarscope::core {

struct HierarchyNode {
  Eigen::Vector3f low;      ///< the cell's lowest corner (local frame)
  float size = 0.0F;        ///< the cell's edge
  std::uint32_t begin = 0;  ///< this node's points are order()[begin, end)
  std::uint32_t end = 0;
  std::uint32_t firstChild = 0;  ///< children are nodes()[firstChild, firstChild + childCount)
  std::uint8_t childCount = 0;   ///< 0: a leaf
  std::uint8_t level = 0;        ///< 0: the root

  bool isLeaf() const { return childCount == 0; }
  std::uint32_t pointCount() const { return end - begin; }
};

class PointHierarchy {
 public:
  static constexpr std::uint32_t kLeafPoints = 4096;

  PointHierarchy() = default;
  /// Indexes every point of `cloud` (positions must be finite, as the readers guarantee).
  /// Reports progress as "hierarchy"; throws CancelledError when cancelled.
  explicit PointHierarchy(const PointCloud& cloud, TaskContext& task = TaskContext::none(),
                          std::uint32_t leafPoints = kLeafPoints);

  /// Breadth first: nodes()[0] is the root (when there are points); children are contiguous.
  const std::vector<HierarchyNode>& nodes() const { return m_nodes; }
  /// Cloud indices, leaf after leaf; within a leaf in shuffled order.
  const std::vector<std::uint32_t>& order() const { return m_order; }
  std::size_t pointCount() const { return m_order.size(); }
  std::size_t leafCount() const { return m_leaves; }
  int depth() const { return m_depth; }
  /// The index's own memory: the permutation and the nodes.
  std::size_t memoryBytes() const;

 private:
  std::vector<HierarchyNode> m_nodes;
  std::vector<std::uint32_t> m_order;
  std::size_t m_leaves = 0;
  int m_depth = 0;
};

}  // namespace lidarscope::core
