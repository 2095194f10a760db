#include "core/ndt/OccupancyModel.h"

#include "core/common/Parallel.h"

namespace lidarscope::core {

std::vector<double> OccupancyModel::scoreAll(const std::vector<Eigen::Vector3d>& points,
                                             int threads) const {
  std::vector<double> scores(points.size());
  parallelChunks(points.size(), 4096, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      scores[i] = score(points[i]);
    }
  });
  return scores;
}

PointCloud subsetOf(const PointCloud& cloud, const std::vector<std::uint32_t>& indices) {
  PointCloud subset;
  subset.setOrigin(cloud.origin());
  const std::size_t n = indices.empty() ? cloud.size() : indices.size();
  subset.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t i = indices.empty() ? s : indices[s];
    subset.x()[s] = cloud.x()[i];
    subset.y()[s] = cloud.y()[i];
    subset.z()[s] = cloud.z()[i];
  }
  subset.sensorOrigin = cloud.sensorOrigin;
  return subset;
}

}  // namespace lidarscope::core
