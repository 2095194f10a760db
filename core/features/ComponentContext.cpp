#include "core/features/ComponentContext.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/Error.h"
#include "core/common/TaskContext.h"
#include "core/grid/ConnectedVoxels.h"

namespace lidarscope::core {

namespace {
__extension__ using Int128 = __int128;

std::int64_t checkedSum(std::int64_t a, std::int64_t b, std::int64_t c = 0) {
  std::int64_t out = 0;
  if (__builtin_add_overflow(a, b, &out) || __builtin_add_overflow(out, c, &out)) {
    throw ParameterError("a component is too large to sum its voxels exactly in 64 bits");
  }
  return out;
}

std::int64_t checkedProduct(std::int64_t a, std::int64_t b) {
  std::int64_t out = 0;
  if (__builtin_mul_overflow(a, b, &out)) {
    throw ParameterError("a component is too large to sum its voxels exactly in 64 bits");
  }
  return out;
}

std::string keyText(const VoxelKey& key) {
  return "(" + std::to_string(key.i) + ", " + std::to_string(key.j) + ", " + std::to_string(key.k) +
         ")";
}
}  // namespace

void ComponentSums::add(const VoxelKey& key) {
  if (count == 0) {
    low = key;
    high = key;
  }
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

void ComponentSums::merge(const ComponentSums& other) {
  if (other.count == 0) {
    return;
  }
  if (count == 0) {
    *this = other;
    return;
  }
  low = {std::min(low.i, other.low.i), std::min(low.j, other.low.j), std::min(low.k, other.low.k)};
  high = {std::max(high.i, other.high.i), std::max(high.j, other.high.j),
          std::max(high.k, other.high.k)};
  // The other part's sums moved to this origin: sum (d + s) = sum d + n s, and
  // sum (d_a + s_a)(d_b + s_b) = sum d_a d_b + s_a sum d_b + s_b sum d_a + n s_a s_b.
  const std::int64_t shift[3] = {other.origin.i - origin.i, other.origin.j - origin.j,
                                 other.origin.k - origin.k};
  int s = 0;
  for (int a = 0; a < 3; ++a) {
    for (int b = a; b < 3; ++b) {
      const std::int64_t cross = checkedSum(
          checkedProduct(shift[a], other.first[b]), checkedProduct(shift[b], other.first[a]),
          checkedProduct(other.count, checkedProduct(shift[a], shift[b])));
      second[s] = checkedSum(second[s], other.second[s], cross);
      ++s;
    }
  }
  for (int a = 0; a < 3; ++a) {
    first[a] = checkedSum(first[a], other.first[a], checkedProduct(other.count, shift[a]));
  }
  count = checkedSum(count, other.count);
}

ComponentShape ComponentSums::shape(double voxelSize) const {
  ComponentShape out;
  if (count == 0) {
    return out;
  }
  out.verticalExtent = static_cast<float>((high.k - low.k + 1) * voxelSize);
  const double dx = (high.i - low.i + 1) * voxelSize;
  const double dy = (high.j - low.j + 1) * voxelSize;
  out.horizontalExtent = static_cast<float>(std::hypot(dx, dy));
  // n^2 times the scatter, exactly: n sum d_a d_b - sum d_a sum d_b does not change when the
  // origin moves, so every part's origin and every tiling gives the same scatter.
  Eigen::Matrix3d scatter;
  const double squaredCount = static_cast<double>(count) * static_cast<double>(count);
  int s = 0;
  for (int a = 0; a < 3; ++a) {
    for (int b = a; b < 3; ++b) {
      const Int128 centred =
          static_cast<Int128>(count) * second[s++] - static_cast<Int128>(first[a]) * first[b];
      scatter(a, b) = static_cast<double>(centred) / squaredCount;
      scatter(b, a) = scatter(a, b);
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  if (solver.eigenvalues()(2) > 0.0) {
    out.verticality = static_cast<float>(std::fabs(solver.eigenvectors().col(2).z()));
  }
  return out;
}

TileVoxels TileVoxels::ofCore(double minX, double minY, double maxX, double maxY,
                              double voxelSize) {
  // On a border between voxels, no voxel holds points of two tiles' cores, and the tiles on
  // either side count each voxel once between them.
  const auto voxelBorder = [voxelSize](double border) {
    const double voxels = border / voxelSize;
    const double nearest = std::round(voxels);
    if (std::fabs(voxels - nearest) > 1e-6 * std::max(1.0, std::fabs(voxels))) {
      throw ParameterError("the tile border at " + std::to_string(border) +
                           " m of the grid's frame cuts voxels of " + std::to_string(voxelSize) +
                           " m: components join across tiles whose borders lie between voxels "
                           "(a tile size and a frame origin that are multiples of the voxel)");
    }
    return static_cast<std::int32_t>(nearest);
  };
  return {voxelBorder(minX), voxelBorder(maxX) - 1, voxelBorder(minY), voxelBorder(maxY) - 1};
}

void describeComponents(const VoxelGrid& grid, const std::vector<std::uint8_t>& standing,
                        float* out, std::size_t stride, const TileComponents* tile) {
  const std::size_t count = grid.voxelCount();
  const auto member = [&](std::size_t v) {
    return standing[v] != 0 && (tile == nullptr || tile->voxels.inCoreOrRing(grid.key(v)));
  };
  DisjointSets sets(count);
  joinNeighbourVoxels(
      grid, 1, member, [](std::size_t, std::size_t) { return true; }, sets, TaskContext::none(),
      "components");
  // A root is its component's first voxel, so one pass in voxel order numbers the components.
  std::vector<std::uint32_t> component(count, 0);
  std::vector<ComponentSums> sums;
  std::vector<VoxelKey> roots;
  std::vector<std::uint8_t> crossesBorder;
  for (std::size_t v = 0; v < count; ++v) {
    if (!member(v)) {
      continue;
    }
    const std::uint32_t root = sets.find(static_cast<std::uint32_t>(v));
    const VoxelKey& key = grid.key(v);
    if (root == v) {
      sums.emplace_back(key);
      roots.push_back(key);
      crossesBorder.push_back(0);
      component[v] = static_cast<std::uint32_t>(sums.size());
    } else {
      component[v] = component[root];
    }
    const std::size_t c = component[v] - 1;
    if (tile == nullptr || tile->voxels.inCore(key)) {
      sums[c].add(key);
    } else {
      crossesBorder[c] = 1;
    }
  }
  std::vector<ComponentShape> shapes(sums.size());
  for (std::size_t c = 0; c < sums.size(); ++c) {
    if (crossesBorder[c] == 0 || tile->joined == nullptr) {
      shapes[c] = sums[c].shape(grid.voxelSize());
      continue;
    }
    const auto joined = tile->joined->find(roots[c]);
    if (joined == tile->joined->end()) {
      throw ParameterError("the component at voxel " + keyText(roots[c]) +
                           " crosses the tile's border but is not in the joined components: "
                           "were they joined from these tiles, with these settings?");
    }
    shapes[c] = joined->second;
  }
  if (tile != nullptr && tile->parts != nullptr) {
    std::vector<std::size_t> partOf(sums.size(), 0);
    for (std::size_t c = 0; c < sums.size(); ++c) {
      if (crossesBorder[c] != 0) {
        partOf[c] = tile->parts->size() + 1;
        tile->parts->push_back({roots[c], sums[c], {}});
      }
    }
    for (std::size_t v = 0; v < count; ++v) {
      if (component[v] != 0 && partOf[component[v] - 1] != 0 &&
          tile->voxels.onBorderBand(grid.key(v))) {
        (*tile->parts)[partOf[component[v] - 1] - 1].band.push_back(grid.key(v));
      }
    }
  }
  for (std::size_t v = 0; v < count; ++v) {
    const ComponentShape shape = component[v] == 0 ? ComponentShape{} : shapes[component[v] - 1];
    out[v * stride + 0] = shape.verticalExtent;
    out[v * stride + 1] = shape.horizontalExtent;
    out[v * stride + 2] = shape.verticality;
  }
}

}  // namespace lidarscope::core
