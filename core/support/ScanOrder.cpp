#include "core/support/ScanOrder.h"

#include <algorithm>
#include <numeric>
#include <utility>

namespace lidarscope::core::detail {

std::vector<std::uint32_t> scanOrder(const VoxelGrid& grid, ScanAxis axis) {
  const std::size_t count = grid.voxelCount();
  // 21 bits per biased coordinate: slowest, middle, fastest (the scan axis).
  const auto packed = [axis](const VoxelKey& key) {
    const auto bias = [](std::int32_t c) { return static_cast<std::uint64_t>(c + VoxelKey::kRange); };
    switch (axis) {
      case ScanAxis::X: return (bias(key.k) << 42) | (bias(key.j) << 21) | bias(key.i);
      case ScanAxis::Y: return (bias(key.k) << 42) | (bias(key.i) << 21) | bias(key.j);
      case ScanAxis::Z: break;
    }
    return (bias(key.j) << 42) | (bias(key.i) << 21) | bias(key.k);
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> items(count);
  bool sorted = true;
  for (std::size_t v = 0; v < count; ++v) {
    items[v] = {packed(grid.key(v)), static_cast<std::uint32_t>(v)};
    sorted = sorted && (v == 0 || items[v - 1].first < items[v].first);
  }
  if (!sorted) {
    std::sort(items.begin(), items.end());
  }
  std::vector<std::uint32_t> order(count);
  for (std::size_t s = 0; s < count; ++s) {
    order[s] = items[s].second;
  }
  return order;
}

}  // namespace lidarscope::core::detail
