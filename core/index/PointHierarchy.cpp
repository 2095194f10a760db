#include "core/index/PointHierarchy.h"

#include <algorithm>
#include <limits>
#include <random>
#include <string>

#include "core/common/Error.h"
#include "core/common/Parallel.h"
#include "core/grid/RadixSort.h"

namespace lidarscope::core {

namespace {

/// Spreads the low 21 bits of v to every third bit (bit i to bit 3i).
std::uint64_t spreadBits(std::uint64_t v) {
  v &= 0x1fffffU;
  v = (v | v << 32U) & 0x1f00000000ffffU;
  v = (v | v << 16U) & 0x1f0000ff0000ffU;
  v = (v | v << 8U) & 0x100f00f00f00f00fU;
  v = (v | v << 4U) & 0x10c30c30c30c30c3U;
  v = (v | v << 2U) & 0x1249249249249249U;
  return v;
}

struct RootCube {
  Eigen::Vector3f low = Eigen::Vector3f::Zero();
  float size = 1.0F;
};

RootCube rootCube(const PointCloud& cloud) {
  const std::size_t count = cloud.size();
  constexpr std::size_t kGrain = 1U << 20U;
  const std::size_t chunks = (count + kGrain - 1) / kGrain;
  std::vector<Eigen::Vector3f> lows(chunks, Eigen::Vector3f::Constant(1e30F));
  std::vector<Eigen::Vector3f> highs(chunks, Eigen::Vector3f::Constant(-1e30F));
  parallelChunks(count, kGrain, 0, [&](std::size_t begin, std::size_t end) {
    Eigen::Vector3f low = lows[begin / kGrain];
    Eigen::Vector3f high = highs[begin / kGrain];
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector3f p(cloud.x()[i], cloud.y()[i], cloud.z()[i]);
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
    lows[begin / kGrain] = low;
    highs[begin / kGrain] = high;
  });
  RootCube cube;
  if (chunks == 0) {
    return cube;
  }
  Eigen::Vector3f low = lows.front();
  Eigen::Vector3f high = highs.front();
  for (std::size_t c = 1; c < chunks; ++c) {
    low = low.cwiseMin(lows[c]);
    high = high.cwiseMax(highs[c]);
  }
  cube.low = low;
  const float extent = (high - low).maxCoeff();
  // A little wider than the points, so that the highest one still quantizes inside.
  cube.size = extent > 0.0F ? extent * 1.0001F : 1.0F;
  return cube;
}

}  // namespace

PointHierarchy::PointHierarchy(const PointCloud& cloud, TaskContext& task,
                               std::uint32_t leafPoints) {
  const std::size_t count = cloud.size();
  if (count == 0) {
    return;
  }
  if (count > std::numeric_limits<std::uint32_t>::max()) {
    throw ParameterError("the view's hierarchy indexes at most 2^32 points, the cloud has " +
                         std::to_string(count));
  }
  leafPoints = std::max<std::uint32_t>(1, leafPoints);
  task.reportProgress(0.0, "hierarchy");
  const RootCube cube = rootCube(cloud);
  // Item = Morton code above the point index, so that one 64-bit radix sort orders both.
  const int indexBits = std::max(1, bitsFor(count));
  const int levels = std::min(21, (64 - indexBits) / 3);
  const std::uint64_t indexMask = (std::uint64_t{1} << indexBits) - 1;
  const float cellsPerMetre = static_cast<float>(1U << static_cast<unsigned>(levels)) / cube.size;
  const auto lastCell = static_cast<float>((1U << static_cast<unsigned>(levels)) - 1);
  std::vector<std::uint64_t> items(count);
  parallelChunks(count, 1U << 16U, 0, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const auto cell = [&](float value, float low) {
        return static_cast<std::uint64_t>(
            std::clamp((value - low) * cellsPerMetre, 0.0F, lastCell));
      };
      const std::uint64_t code = spreadBits(cell(cloud.x()[i], cube.low.x())) |
                                 spreadBits(cell(cloud.y()[i], cube.low.y())) << 1U |
                                 spreadBits(cell(cloud.z()[i], cube.low.z())) << 2U;
      items[i] = code << static_cast<unsigned>(indexBits) | i;
    }
  });
  task.checkCancelled();
  task.reportProgress(0.2, "hierarchy");
  {
    std::vector<std::uint64_t> scratch;
    radixSortByBits(items, scratch, indexBits, 3 * levels);
  }
  task.checkCancelled();
  task.reportProgress(0.7, "hierarchy");

  // Breadth first: a node's children are the runs of its range that share the next octant digit.
  HierarchyNode root;
  root.low = cube.low;
  root.size = cube.size;
  root.end = static_cast<std::uint32_t>(count);
  m_nodes.push_back(root);
  for (std::size_t n = 0; n < m_nodes.size(); ++n) {
    const HierarchyNode node = m_nodes[n];
    m_depth = std::max(m_depth, static_cast<int>(node.level));
    if (node.pointCount() <= leafPoints || node.level >= levels) {
      ++m_leaves;
      continue;
    }
    const unsigned shift = static_cast<unsigned>(indexBits + 3 * (levels - node.level - 1));
    const auto digitOf = [shift](std::uint64_t item) { return (item >> shift) & 7U; };
    const float childSize = node.size * 0.5F;
    const auto first = static_cast<std::uint32_t>(m_nodes.size());
    std::uint32_t begin = node.begin;
    for (std::uint64_t digit = 0; digit < 8 && begin < node.end; ++digit) {
      const auto end = static_cast<std::uint32_t>(
          std::partition_point(items.begin() + begin, items.begin() + node.end,
                               [&](std::uint64_t item) { return digitOf(item) <= digit; }) -
          items.begin());
      if (end == begin) {
        continue;
      }
      HierarchyNode child;
      child.low = node.low + childSize * Eigen::Vector3f(static_cast<float>(digit & 1U),
                                                         static_cast<float>((digit >> 1U) & 1U),
                                                         static_cast<float>((digit >> 2U) & 1U));
      child.size = childSize;
      child.begin = begin;
      child.end = end;
      child.level = static_cast<std::uint8_t>(node.level + 1);
      m_nodes.push_back(child);
      begin = end;
    }
    m_nodes[n].firstChild = first;
    m_nodes[n].childCount = static_cast<std::uint8_t>(m_nodes.size() - first);
  }
  task.checkCancelled();

  m_order.resize(count);
  parallelChunks(count, 1U << 16U, 0, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      m_order[i] = static_cast<std::uint32_t>(items[i] & indexMask);
    }
  });
  std::vector<std::uint64_t>().swap(items);
  task.reportProgress(0.85, "hierarchy");
  // Shuffled leaves: a prefix is an even sample. Seeded by position, so the order repeats.
  std::vector<std::uint32_t> leaves;
  leaves.reserve(m_leaves);
  for (std::uint32_t n = 0; n < m_nodes.size(); ++n) {
    if (m_nodes[n].isLeaf()) {
      leaves.push_back(n);
    }
  }
  parallelChunks(leaves.size(), 64, 0, [&](std::size_t begin, std::size_t end) {
    for (std::size_t l = begin; l < end; ++l) {
      const HierarchyNode& leaf = m_nodes[leaves[l]];
      std::minstd_rand random(leaf.begin + 1U);
      std::shuffle(m_order.begin() + leaf.begin, m_order.begin() + leaf.end, random);
    }
  });
  task.reportProgress(1.0, "hierarchy");
}

std::size_t PointHierarchy::memoryBytes() const {
  return m_order.capacity() * sizeof(std::uint32_t) + m_nodes.capacity() * sizeof(HierarchyNode);
}

}  // namespace lidarscope::core
