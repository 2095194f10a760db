#pragma once
// Connected components of a grid's voxels: the one home of the union-find over voxel neighbours
// that Lalonde et al.'s grouping and the component context both use.

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <optional>
#include <vector>

#include "core/common/TaskContext.h"
#include "core/grid/NeighbourSweep.h"
#include "core/grid/VoxelGrid.h"

namespace lidarscope::core {

/// Union-find with path halving; the smaller index becomes the root, so roots are deterministic
/// (a component's root is its first voxel).
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t count) : m_parent(count) {
    std::iota(m_parent.begin(), m_parent.end(), 0U);
  }
  std::uint32_t find(std::uint32_t v) {
    while (m_parent[v] != v) {
      m_parent[v] = m_parent[m_parent[v]];
      v = m_parent[v];
    }
    return v;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) {
      m_parent[std::max(a, b)] = std::min(a, b);
    }
  }

 private:
  std::vector<std::uint32_t> m_parent;
};

/// Joins in `sets` every pair of member voxels at most `maxGapVoxels` apart on each axis that
/// `joinable(v, w)` accepts (each pair asked once, v < w in grid order). `member(v)` says which
/// voxels take part; the others stay alone.
template <typename Member, typename Joinable>
void joinNeighbourVoxels(const VoxelGrid& grid, int maxGapVoxels, Member&& member,
                         Joinable&& joinable, DisjointSets& sets, TaskContext& task,
                         const char* stage) {
  const std::size_t count = grid.voxelCount();
  const std::vector<VoxelKey> offsets = NeighbourSweep::forwardHalf(maxGapVoxels);
  const auto joinAll = [&](auto&& neighbour) {
    for (std::size_t v = 0; v < count; ++v) {
      if ((v & 0xFFFF) == 0) {
        task.checkCancelled();
        task.reportProgress(static_cast<double>(v) / static_cast<double>(count), stage);
      }
      if (!member(v)) {
        continue;
      }
      for (std::size_t o = 0; o < offsets.size(); ++o) {
        const std::optional<std::uint32_t> other = neighbour(v, o);
        if (other && member(*other) && joinable(v, static_cast<std::size_t>(*other))) {
          sets.join(static_cast<std::uint32_t>(v), *other);
        }
      }
    }
  };
  if (grid.keysSorted()) {
    NeighbourSweep sweep(grid, offsets);
    joinAll([&](std::size_t v, std::size_t o) { return sweep.find(v, o); });
  } else {
    joinAll([&](std::size_t v, std::size_t o) {
      const VoxelKey& key = grid.key(v);
      const VoxelKey& d = offsets[o];
      return grid.find({key.i + d.i, key.j + d.j, key.k + d.k});
    });
  }
}

}  // namespace lidarscope::core
