#include "core/features/ComponentContext.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/common/TaskContext.h"
#include "core/grid/ConnectedVoxels.h"

namespace lidarscope::core {

namespace {
// Integer sums of the voxel keys relative to the component's first voxel: exact, so the shape
// does not depend on where the grid's origin is or in which order the voxels come.
struct ComponentSums {
  VoxelKey origin;
  VoxelKey low;
  VoxelKey high;
  std::int64_t count = 0;
  std::int64_t first[3] = {0, 0, 0};
  std::int64_t second[6] = {0, 0, 0, 0, 0, 0};  ///< ii ij ik jj jk kk

  void add(const VoxelKey& key) {
    low = {std::min(low.i, key.i), std::min(low.j, key.j), std::min(low.k, key.k)};
    high = {std::max(high.i, key.i), std::max(high.j, key.j), std::max(high.k, key.k)};
    const std::int64_t d[3] = {key.i - origin.i, key.j - origin.j, key.k - origin.k};
    ++count;
    int s = 0;
    for (int a = 0; a < 3; ++a) {
      first[a] += d[a];
      for (int b = a; b < 3; ++b) {
        second[s++] += d[a] * d[b];
      }
    }
  }

  ComponentShape shape(double voxel) const {
    ComponentShape out;
    out.verticalExtent = static_cast<float>((high.k - low.k + 1) * voxel);
    const double dx = (high.i - low.i + 1) * voxel;
    const double dy = (high.j - low.j + 1) * voxel;
    out.horizontalExtent = static_cast<float>(std::hypot(dx, dy));
    Eigen::Matrix3d scatter;
    const auto n = static_cast<double>(count);
    int s = 0;
    for (int a = 0; a < 3; ++a) {
      for (int b = a; b < 3; ++b) {
        scatter(a, b) = static_cast<double>(second[s++]) / n -
                        static_cast<double>(first[a]) / n * static_cast<double>(first[b]) / n;
        scatter(b, a) = scatter(a, b);
      }
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
    if (solver.eigenvalues()(2) > 0.0) {
      out.verticality = static_cast<float>(std::fabs(solver.eigenvectors().col(2).z()));
    }
    return out;
  }
};
}  // namespace

void describeComponents(const VoxelGrid& grid, const std::vector<std::uint8_t>& standing,
                        float* out, std::size_t stride) {
  const std::size_t count = grid.voxelCount();
  DisjointSets sets(count);
  joinNeighbourVoxels(
      grid, 1, [&](std::size_t v) { return standing[v] != 0; },
      [](std::size_t, std::size_t) { return true; }, sets, TaskContext::none(), "components");
  // A root is its component's first voxel, so one pass in voxel order numbers the components.
  std::vector<std::uint32_t> component(count, 0);
  std::vector<ComponentSums> sums;
  for (std::size_t v = 0; v < count; ++v) {
    if (standing[v] == 0) {
      continue;
    }
    const std::uint32_t root = sets.find(static_cast<std::uint32_t>(v));
    if (root == v) {
      const VoxelKey& key = grid.key(v);
      sums.push_back({key, key, key});
      component[v] = static_cast<std::uint32_t>(sums.size());
    } else {
      component[v] = component[root];
    }
    sums[component[v] - 1].add(grid.key(v));
  }
  std::vector<ComponentShape> shapes(sums.size());
  for (std::size_t c = 0; c < sums.size(); ++c) {
    shapes[c] = sums[c].shape(grid.voxelSize());
  }
  for (std::size_t v = 0; v < count; ++v) {
    const ComponentShape shape = component[v] == 0 ? ComponentShape{} : shapes[component[v] - 1];
    out[v * stride + 0] = shape.verticalExtent;
    out[v * stride + 1] = shape.horizontalExtent;
    out[v * stride + 2] = shape.verticality;
  }
}

}  // namespace lidarscope::core
