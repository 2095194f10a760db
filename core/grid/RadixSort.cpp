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

void radixSortByBits(std::vector<std::uint64_t>& items, std::vector<std::uint64_t>& scratch,
                     int lowBit, int keyBits) {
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
  for (const std::uint64_t item : items) {
    for (int p = 0; p < passes; ++p) {
      ++histograms[static_cast<std::size_t>(p)]
                  [(item >> (lowBit + p * kDigitBits)) & (kBuckets - 1)];
    }
  }
  std::uint64_t* source = items.data();
  std::uint64_t* target = scratch.data();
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
      const std::uint64_t item = source[i];
      target[histogram[(item >> shift) & (kBuckets - 1)]++] = item;
    }
    std::swap(source, target);
  }
  if (source != items.data()) {
    items.swap(scratch);
  }
}

}  // namespace lidarscope::core
