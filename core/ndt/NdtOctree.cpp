#include "core/ndt/NdtOctree.h"

#include <algorithm>
#include <cmath>

#include "core/common/Error.h"
#include "core/grid/Moments.h"
#include "core/grid/VoxelKey.h"

namespace lidarscope::core {

namespace {
std::uint64_t rootKey(const Eigen::Vector3d& point, double rootSize) {
  const auto cell = [rootSize](double v) {
    return static_cast<std::int32_t>(std::clamp(std::floor(v / rootSize), -double(VoxelKey::kRange),
                                                double(VoxelKey::kRange - 1)));
  };
  return VoxelKey{cell(point.x()), cell(point.y()), cell(point.z())}.packed();
}
}  // namespace

NdtOctree::NdtOctree(const PointCloud& cloud, const NdtOptions& options, int /*threads*/,
                     TaskContext& task)
    : m_rootSize(options.octreeRootSize) {
  options.validate();
  // Points grouped by root cell: sort indices by packed root key.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    keyed[i] = {rootKey(cloud.localPoint(i).cast<double>(), m_rootSize),
                static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> indices(keyed.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    indices[i] = keyed[i].second;
  }
  for (std::size_t begin = 0; begin < keyed.size();) {
    task.checkCancelled();
    std::size_t end = begin;
    while (end < keyed.size() && keyed[end].first == keyed[begin].first) {
      ++end;
    }
    const VoxelKey key = VoxelKey::unpack(keyed[begin].first);
    Node root;
    root.low = Eigen::Vector3d(key.i, key.j, key.k) * m_rootSize;
    root.size = m_rootSize;
    m_roots.emplace_back(keyed[begin].first, static_cast<std::int32_t>(m_nodes.size()));
    m_nodes.push_back(root);
    split(m_nodes.size() - 1, indices, begin, end, cloud, options);
    begin = end;
  }
}

void NdtOctree::split(std::size_t node, std::vector<std::uint32_t>& indices, std::size_t begin,
                      std::size_t end, const PointCloud& cloud, const NdtOptions& options) {
  const std::size_t count = end - begin;
  // Split while over the point budget and above the smallest size (with a little slack so that
  // 4 m / 2^k lands on the requested cell size despite rounding).
  if (count > static_cast<std::size_t>(options.octreeMaxPoints) &&
      m_nodes[node].size > options.cellSize * (1.0 + 1e-9)) {
    const Node parent = m_nodes[node];
    const double half = parent.size / 2.0;
    const Eigen::Vector3d middle = parent.low + Eigen::Vector3d::Constant(half);
    const auto first = static_cast<std::int32_t>(m_nodes.size());
    m_nodes[node].firstChild = first;
    for (int octant = 0; octant < 8; ++octant) {
      Node child;
      child.size = half;
      child.depth = parent.depth + 1;
      child.low = parent.low + Eigen::Vector3d((octant & 1) ? half : 0.0, (octant & 2) ? half : 0.0,
                                               (octant & 4) ? half : 0.0);
      m_nodes.push_back(child);
    }
    const auto octantOf = [&](std::uint32_t i) {
      const Eigen::Vector3f p = cloud.localPoint(i);
      return (p.x() >= middle.x() ? 1 : 0) | (p.y() >= middle.y() ? 2 : 0) |
             (p.z() >= middle.z() ? 4 : 0);
    };
    // Partition the range into the 8 octants (stable counting sort), then recurse.
    std::vector<std::uint32_t> sorted(count);
    std::size_t starts[9] = {0};
    for (std::size_t s = begin; s < end; ++s) {
      ++starts[octantOf(indices[s]) + 1];
    }
    for (int o = 0; o < 8; ++o) {
      starts[o + 1] += starts[o];
    }
    std::size_t cursor[8];
    std::copy(starts, starts + 8, cursor);
    for (std::size_t s = begin; s < end; ++s) {
      sorted[cursor[octantOf(indices[s])]++] = indices[s];
    }
    std::copy(sorted.begin(), sorted.end(), indices.begin() + static_cast<std::ptrdiff_t>(begin));
    for (int o = 0; o < 8; ++o) {
      if (starts[o + 1] > starts[o]) {
        split(static_cast<std::size_t>(first + o), indices, begin + starts[o],
              begin + starts[o + 1], cloud, options);
      }
    }
    return;
  }
  const Eigen::Vector3d reference =
      m_nodes[node].low + Eigen::Vector3d::Constant(m_nodes[node].size / 2.0);
  Moments moments;
  for (std::size_t s = begin; s < end; ++s) {
    moments.add(cloud.localPoint(indices[s]).cast<double>() - reference);
  }
  if (const auto cell = makeNdtCell(moments, reference, options)) {
    m_nodes[node].cell = static_cast<std::int32_t>(m_cells.size());
    m_cells.push_back(*cell);
    m_cellSizes.push_back(m_nodes[node].size);
  }
}

const NdtOctree::Node* NdtOctree::leafOf(const Eigen::Vector3d& point) const {
  const std::uint64_t key = rootKey(point, m_rootSize);
  const auto found =
      std::lower_bound(m_roots.begin(), m_roots.end(), std::make_pair(key, std::int32_t{-1}));
  if (found == m_roots.end() || found->first != key) {
    return nullptr;
  }
  const Node* node = &m_nodes[static_cast<std::size_t>(found->second)];
  while (node->firstChild >= 0) {
    const Eigen::Vector3d middle = node->low + Eigen::Vector3d::Constant(node->size / 2.0);
    const int octant = (point.x() >= middle.x() ? 1 : 0) | (point.y() >= middle.y() ? 2 : 0) |
                       (point.z() >= middle.z() ? 4 : 0);
    node = &m_nodes[static_cast<std::size_t>(node->firstChild + octant)];
  }
  return node;
}

double NdtOctree::score(const Eigen::Vector3d& point) const {
  if (!point.allFinite()) {
    return 0.0;
  }
  const Node* leaf = leafOf(point);
  return leaf != nullptr && leaf->cell >= 0
             ? m_cells[static_cast<std::size_t>(leaf->cell)].score(point)
             : 0.0;
}

std::vector<std::size_t> NdtOctree::leavesPerDepth() const {
  std::vector<std::size_t> counts;
  for (const Node& node : m_nodes) {
    if (node.firstChild < 0) {
      counts.resize(std::max<std::size_t>(counts.size(), static_cast<std::size_t>(node.depth) + 1),
                    0);
      ++counts[static_cast<std::size_t>(node.depth)];
    }
  }
  return counts;
}

}  // namespace lidarscope::core
