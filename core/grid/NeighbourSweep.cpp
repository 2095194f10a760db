#include "core/grid/NeighbourSweep.h"

#include <stdexcept>

namespace lidarscope::core {

NeighbourSweep::NeighbourSweep(const VoxelGrid& grid, std::vector<VoxelKey> offsets)
    : m_keys(grid.keys()), m_offsets(std::move(offsets)), m_cursors(m_offsets.size(), 0) {
  if (!grid.keysSorted()) {
    throw std::logic_error("NeighbourSweep needs a grid numbered in (k, j, i) order");
  }
}

std::vector<VoxelKey> NeighbourSweep::forwardHalf(int reach) {
  std::vector<VoxelKey> offsets;
  for (int dk = 0; dk <= reach; ++dk) {
    for (int dj = dk == 0 ? 0 : -reach; dj <= reach; ++dj) {
      for (int di = (dk == 0 && dj == 0) ? 1 : -reach; di <= reach; ++di) {
        offsets.push_back({di, dj, dk});
      }
    }
  }
  return offsets;
}

}  // namespace lidarscope::core
