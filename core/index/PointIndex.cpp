#include "core/index/PointIndex.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>

#include "core/grid/RadixSort.h"
#include "core/index/DistanceKey.h"

namespace lidarscope::core {

namespace {
// nanoflann's dataset adaptor over the interleaved, Morton-ordered copy.
struct SortedPointsAdaptor {
  const std::vector<float>* points;
  std::size_t kdtree_get_point_count() const { return points->size() / 3; }
  float kdtree_get_pt(std::size_t index, std::size_t dim) const {
    return (*points)[3 * index + dim];
  }
  template <class Box>
  bool kdtree_get_bbox(Box& /*box*/) const {
    return false;  // let nanoflann compute it
  }
};

using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, SortedPointsAdaptor>,
                                        SortedPointsAdaptor, 3, std::uint32_t>;

// Collects what `pack` makes of each point within the radius: indices only (the distances are
// not needed, and pairs would double the memory), or distance keys (DistanceKey.h).
template <class Item, class Pack>
class RadiusCollector {
 public:
  RadiusCollector(float radiusSquared, std::vector<Item>& out, Pack pack)
      : m_radiusSquared(radiusSquared), m_out(out), m_pack(pack) {
    m_out.clear();
  }
  void init() {}
  void clear() { m_out.clear(); }
  std::size_t size() const { return m_out.size(); }
  bool full() const { return true; }
  bool addPoint(float distance, std::uint32_t index) {
    if (distance < m_radiusSquared) {
      m_out.push_back(m_pack(distance, index));
    }
    return true;
  }
  float worstDist() const { return m_radiusSquared; }

 private:
  float m_radiusSquared;
  std::vector<Item>& m_out;
  Pack m_pack;
};

// Spreads the low 10 bits of v to every third bit.
std::uint64_t spreadBits(std::uint64_t v) {
  v &= 0x3FF;
  v = (v | (v << 16)) & 0x30000FF;
  v = (v | (v << 8)) & 0x300F00F;
  v = (v | (v << 4)) & 0x30C30C3;
  v = (v | (v << 2)) & 0x9249249;
  return v;
}

// Cloud indices in Morton order of a 1024^3 lattice over the bounds (locality is all we need).
std::vector<std::uint32_t> mortonOrder(const PointCloud& cloud) {
  const std::size_t n = cloud.size();
  std::vector<std::uint32_t> order(n);
  if (n == 0) {
    return order;
  }
  const auto [xMin, xMax] = std::minmax_element(cloud.x().begin(), cloud.x().end());
  const auto [yMin, yMax] = std::minmax_element(cloud.y().begin(), cloud.y().end());
  const auto [zMin, zMax] = std::minmax_element(cloud.z().begin(), cloud.z().end());
  const float extent = std::max({*xMax - *xMin, *yMax - *yMin, *zMax - *zMin, 1e-6F});
  const float scale = 1023.0F / extent;
  std::vector<std::uint64_t> items(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto cell = [scale](float value, float low) {
      return static_cast<std::uint64_t>(std::clamp((value - low) * scale, 0.0F, 1023.0F));
    };
    const std::uint64_t key = spreadBits(cell(cloud.x()[i], *xMin)) |
                              (spreadBits(cell(cloud.y()[i], *yMin)) << 1) |
                              (spreadBits(cell(cloud.z()[i], *zMin)) << 2);
    items[i] = (key << 32) | i;
  }
  std::vector<std::uint64_t> scratch;
  radixSortByBits(items, scratch, 32, 30);
  for (std::size_t i = 0; i < n; ++i) {
    order[i] = static_cast<std::uint32_t>(items[i] & 0xFFFFFFFFU);
  }
  return order;
}
}  // namespace

struct PointIndex::Tree {
  SortedPointsAdaptor adaptor;
  KdTree tree;
  explicit Tree(const std::vector<float>& points)
      : adaptor{&points}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    tree.buildIndex();
  }
};

PointIndex::PointIndex(const PointCloud& cloud) : m_cloud(cloud), m_original(mortonOrder(cloud)) {
  m_points.resize(3 * m_original.size());
  for (std::size_t s = 0; s < m_original.size(); ++s) {
    const std::uint32_t i = m_original[s];
    m_points[3 * s] = cloud.x()[i];
    m_points[3 * s + 1] = cloud.y()[i];
    m_points[3 * s + 2] = cloud.z()[i];
  }
  m_tree = std::make_unique<Tree>(m_points);
}

PointIndex::~PointIndex() = default;

void PointIndex::radiusSorted(const Eigen::Vector3f& query, float radius,
                              std::vector<std::uint32_t>& positions) const {
  // <= radius: nanoflann's callback compares strictly, so pad by one ulp-ish relative step.
  RadiusCollector collector(radius * radius * (1.0F + 1e-6F), positions,
                            [](float /*distance*/, std::uint32_t index) { return index; });
  m_tree->tree.findNeighbors(collector, query.data(), nanoflann::SearchParams(32, 0.0F, false));
}

void PointIndex::radiusSortedByDistance(const Eigen::Vector3f& query, float radius,
                                        std::vector<std::uint32_t>& positions,
                                        std::vector<float>& squaredDistances) const {
  thread_local std::vector<std::uint64_t> keys;
  RadiusCollector collector(radius * radius * (1.0F + 1e-6F), keys, distanceKey);
  m_tree->tree.findNeighbors(collector, query.data(), nanoflann::SearchParams(32, 0.0F, false));
  std::sort(keys.begin(), keys.end());
  unpackDistanceKeys(keys, keys.size(), positions, squaredDistances);
}

void PointIndex::nearestSorted(const Eigen::Vector3f& query, std::size_t k,
                               std::vector<std::uint32_t>& positions,
                               std::vector<float>& squaredDistances, float boundSquared) const {
  // nanoflann's KNNResultSet keeps the list sorted by insertion: nearest first on return.
  k = std::min(k, size());
  positions.resize(k);
  squaredDistances.resize(k);
  if (k == 0) {
    return;
  }
  nanoflann::KNNResultSet<float, std::uint32_t, std::size_t> result(k);
  result.init(positions.data(), squaredDistances.data());
  // Its worst distance is the last slot until k points are in: start it at the bound. Nodes
  // farther than the bound hold none of the k nearest, so pruning them changes nothing; the
  // traversal order, and so the order among equal distances, is the tree's either way.
  if (std::isfinite(boundSquared)) {
    squaredDistances[k - 1] = boundSquared;
  }
  m_tree->tree.findNeighbors(result, query.data(), nanoflann::SearchParams());
  const std::size_t found = result.size();
  positions.resize(found);
  squaredDistances.resize(found);
}

void PointIndex::radius(const Eigen::Vector3f& query, float radius,
                        std::vector<std::uint32_t>& out) const {
  radiusSorted(query, radius, out);
  for (std::uint32_t& i : out) {
    i = m_original[i];
  }
}

void PointIndex::nearest(const Eigen::Vector3f& query, std::size_t k,
                         std::vector<std::uint32_t>& out) const {
  std::vector<float> distances;
  nearestSorted(query, k, out, distances);
  for (std::uint32_t& i : out) {
    i = m_original[i];
  }
}

}  // namespace lidarscope::core
