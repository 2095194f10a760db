#include "core/grid/RadixSort.h"

#include <algorithm>
#include <array>

#include "core/common/HugePages.h"

namespace lidarscope::core {

int bitsFor(std::uint64_t values) noexcept {
  int bits = 0;
  while (bits < 64 && (std::uint64_t{1} << bits) < values) {
    ++bits;
  }
  return bits;
}

namespace {

/// LSD radix sort of items by bits [lowBit, lowBit + keyBits) of keyOf(item), stable.
template <typename Item, typename KeyOf>
void radixSort(std::vector<Item>& items, std::vector<Item>& scratch, int lowBit, int keyBits,
               KeyOf keyOf) {
  constexpr int kDigitBits = 11;
  constexpr std::size_t kBuckets = std::size_t{1} << kDigitBits;
  const int passes = (keyBits + kDigitBits - 1) / kDigitBits;
  if (passes == 0 || items.size() < 2) {
    return;
  }
  resizeHuge(scratch, items.size());
  // All histograms in one read of the input.
  std::vector<std::array<std::uint32_t, kBuckets>> histograms(static_cast<std::size_t>(passes));
  for (auto& histogram : histograms) {
    histogram.fill(0);
  }
  for (const Item& item : items) {
    const std::uint64_t key = keyOf(item);
    for (int p = 0; p < passes; ++p) {
      ++histograms[static_cast<std::size_t>(p)]
                  [(key >> (lowBit + p * kDigitBits)) & (kBuckets - 1)];
    }
  }
  Item* source = items.data();
  Item* target = scratch.data();
  const std::size_t count = items.size();
  for (int p = 0; p < passes; ++p) {
    auto& histogram = histograms[static_cast<std::size_t>(p)];
    // A digit shared by every item leaves the order unchanged: skip the pass.
    if (std::find(histogram.begin(), histogram.end(), count) != histogram.end()) {
      continue;
    }
    std::uint32_t offset = 0;
    for (auto& bucket : histogram) {
      const std::uint32_t size = bucket;
      bucket = offset;
      offset += size;
    }
    const int shift = lowBit + p * kDigitBits;
    for (std::size_t i = 0; i < count; ++i) {
      target[histogram[(keyOf(source[i]) >> shift) & (kBuckets - 1)]++] = source[i];
    }
    std::swap(source, target);
  }
  if (source != items.data()) {
    items.swap(scratch);
  }
}

}  // namespace

void radixSortByBits(std::vector<std::uint64_t>& items, std::vector<std::uint64_t>& scratch,
                     int lowBit, int keyBits) {
  radixSort(items, scratch, lowBit, keyBits, [](std::uint64_t item) { return item; });
}

void radixSortByKey(std::vector<KeyedIndex>& items, std::vector<KeyedIndex>& scratch, int keyBits) {
  radixSort(items, scratch, 0, keyBits, [](const KeyedIndex& item) { return item.key; });
}

}  // namespace lidarscope::core
