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

}  // namespace lidarscope::core
