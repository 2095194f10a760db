#include "core/support/detail/ScanOrder.h"

#include <algorithm>
#include <numeric>
#include <utility>

#include "core/common/HugePages.h"

namespace lidarscope::core::detail {

bool scanOrder(const VoxelGrid& grid, ScanAxis axis, std::vector<std::uint32_t>& order,
               std::vector<std::pair<std::uint64_t, std::uint32_t>>& items) {
  const std::size_t count = grid.voxelCount();
  // 21 bits per biased coordinate: slowest, middle, fastest (the scan axis).
  const auto packed = [axis](const VoxelKey& key) {
    const auto bias = [](std::int32_t c) {
      return static_cast<std::uint64_t>(c + VoxelKey::kRange);
    };
    switch (axis) {
      case ScanAxis::X:
        return (bias(key.k) << 42) | (bias(key.j) << 21) | bias(key.i);
      case ScanAxis::Y:
        return (bias(key.k) << 42) | (bias(key.i) << 21) | bias(key.j);
      case ScanAxis::Z:
        break;
    }
    return (bias(key.j) << 42) | (bias(key.i) << 21) | bias(key.k);
  };
  resizeHuge(order, count);
  bool sorted = true;
  std::uint64_t previous = 0;
  for (std::size_t v = 0; v < count && sorted; ++v) {
    const std::uint64_t key = packed(grid.key(v));
    sorted = v == 0 || previous < key;
    previous = key;
  }
  if (sorted) {
    std::iota(order.begin(), order.end(), 0U);
    return true;
  }
  resizeHuge(items, count);
  for (std::size_t v = 0; v < count; ++v) {
    items[v] = {packed(grid.key(v)), static_cast<std::uint32_t>(v)};
  }
  std::sort(items.begin(), items.end());
  for (std::size_t s = 0; s < count; ++s) {
    order[s] = items[s].second;
  }
  return false;
}

}  // namespace lidarscope::core::detail
