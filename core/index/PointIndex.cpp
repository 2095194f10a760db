#include "core/index/PointIndex.h"

#include <nanoflann.hpp>

namespace lidarscope::core {

namespace {
// nanoflann's dataset adaptor over the structure-of-arrays positions.
struct CloudAdaptor {
  const PointCloud* cloud;
  std::size_t kdtree_get_point_count() const { return cloud->size(); }
  float kdtree_get_pt(std::size_t index, std::size_t dim) const {
    return dim == 0 ? cloud->x()[index] : (dim == 1 ? cloud->y()[index] : cloud->z()[index]);
  }
  template <class Box>
  bool kdtree_get_bbox(Box& /*box*/) const {
    return false;  // let nanoflann compute it
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>,
                                                   CloudAdaptor, 3, std::uint32_t>;

// Collects indices only (the distances are not needed and the pairs vector doubles the memory).
class IndexCollector {
 public:
  IndexCollector(float radiusSquared, std::vector<std::uint32_t>& out)
      : m_radiusSquared(radiusSquared), m_out(out) {
    m_out.clear();
  }
  void init() {}
  void clear() { m_out.clear(); }
  std::size_t size() const { return m_out.size(); }
  bool full() const { return true; }
  bool addPoint(float distance, std::uint32_t index) {
    if (distance < m_radiusSquared) {
      m_out.push_back(index);
    }
    return true;
  }
  float worstDist() const { return m_radiusSquared; }

 private:
  float m_radiusSquared;
  std::vector<std::uint32_t>& m_out;
};
}  // namespace

struct PointIndex::Tree {
  CloudAdaptor adaptor;
  KdTree tree;
  explicit Tree(const PointCloud& cloud)
      : adaptor{&cloud}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    tree.buildIndex();
  }
};

PointIndex::PointIndex(const PointCloud& cloud) : m_cloud(cloud), m_tree(std::make_unique<Tree>(cloud)) {}

PointIndex::~PointIndex() = default;

void PointIndex::radius(const Eigen::Vector3f& query, float radius, std::vector<std::uint32_t>& out) const {
  // <= radius: nanoflann's callback compares strictly, so pad by one ulp-ish relative step.
  IndexCollector collector(radius * radius * (1.0F + 1e-6F), out);
  m_tree->tree.findNeighbors(collector, query.data(), nanoflann::SearchParams(32, 0.0F, false));
}

void PointIndex::nearest(const Eigen::Vector3f& query, std::size_t k, std::vector<std::uint32_t>& out) const {
  k = std::min(k, m_cloud.size());
  out.resize(k);
  std::vector<float> distances(k);
  const std::size_t found = m_tree->tree.knnSearch(query.data(), k, out.data(), distances.data());
  out.resize(found);
}

}  // namespace lidarscope::core
