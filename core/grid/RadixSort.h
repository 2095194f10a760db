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

/// A key with the index it sorts: for keys too wide to share 64 bits with the index.
struct KeyedIndex {
  std::uint64_t key;
  std::uint32_t index;
};
/// Sorts items stably by the low keyBits bits of their keys.
void radixSortByKey(std::vector<KeyedIndex>& items, std::vector<KeyedIndex>& scratch, int keyBits);

}  // namespace lidarscope::core
