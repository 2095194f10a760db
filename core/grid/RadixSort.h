#pragma once
// LSD radix sort of 64-bit items by a bit range, with caller-owned scratch (no allocation when
// reused). Used to group points by voxel: item = (voxel key << 32) | point index.

#include <cstdint>
#include <vector>

namespace lidarscope::core {

/// The bits that hold `values` distinct values (0 for one): the key width for a radix sort.
int bitsFor(std::uint64_t values) noexcept;

/// Sorts items stably by bits [lowBit, lowBit + keyBits); scratch is resized to items.size().
void radixSortByBits(std::vector<std::uint64_t>& items, std::vector<std::uint64_t>& scratch,
                     int lowBit, int keyBits);

}  // namespace lidarscope::core
