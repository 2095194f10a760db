#pragma once
// LSD radix sort of 64-bit items by a bit range, with caller-owned scratch (no allocation when
// reused). Used to group points by voxel: item = (voxel key << 32) | point index.

#include <cstdint>
#include <vector>

namespace lidarscope::core {

/// Sorts items stably by bits [lowBit, lowBit + keyBits); scratch is resized to items.size().
void radixSortByBits(std::vector<std::uint64_t>& items, std::vector<std::uint64_t>& scratch,
                     int lowBit, int keyBits);

}  // namespace lidarscope::core
