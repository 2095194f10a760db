// Large buffers ask for 2 MB pages (core/common/HugePages.h): the allocator aligns them, the
// vector helpers keep amortised growth, and where the kernel offers transparent huge pages the
// advised range is really backed by them.

#include <gtest/gtest.h>
#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/common/HugePages.h"
#include "core/common/PagePrefaulter.h"

namespace lidarscope::core {
namespace {

constexpr std::uintptr_t kTwoMegabytes = std::uintptr_t{2} << 20;

TEST(HugePages, AllocatorAlignsLargeBlocksAndServesSmallOnes) {
  HugePageAllocator<double> allocator;
  const std::size_t large = (std::size_t{3} << 20) / sizeof(double);
  double* big = allocator.allocate(large);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(big) % kTwoMegabytes, 0U);
  big[0] = 1.0;
  big[large - 1] = 2.0;  // the whole block is usable
  allocator.deallocate(big, large);
  double* small = allocator.allocate(16);
  small[15] = 3.0;
  allocator.deallocate(small, 16);
}

TEST(HugePages, ResizeKeepsContentsAndGrowsGeometrically) {
  std::vector<std::uint32_t> values;
  int reallocations = 0;
  const std::uint32_t* data = nullptr;
  for (std::uint32_t n = 1; n <= 200000; ++n) {
    resizeHuge(values, n, n);  // as a stream appends: one more element each time
    if (values.data() != data) {
      ++reallocations;
      data = values.data();
    }
  }
  for (std::uint32_t n = 1; n <= 200000; n += 997) {
    ASSERT_EQ(values[n - 1], n);
  }
  // Doubling from 1 to 200,000 is 19 reallocations; reserving exactly would be 200,000.
  EXPECT_LE(reallocations, 20);
}

/// AnonHugePages (kB) of the mapping that holds `address`, from /proc/self/smaps; -1 if unknown.
long hugePagesKilobytesAt(const void* address) {
  std::ifstream smaps("/proc/self/smaps");
  const auto at = reinterpret_cast<std::uintptr_t>(address);
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t begin = 0;
    std::uintptr_t end = 0;
    char dash = 0;
    std::istringstream header(line);
    if (header >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = begin <= at && at < end;
      continue;
    }
    if (inside && line.rfind("AnonHugePages:", 0) == 0) {
      return std::stol(line.substr(14));
    }
  }
  return -1;
}

TEST(HugePages, AVectorToBeFilledHasItsPagesMappedBeforeItIsWritten) {
  if (!PagePrefaulter::supported()) {
    GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE (Linux 5.14+)";
  }
  std::vector<std::uint64_t> filled;
  std::vector<std::uint64_t> reserved;
  // 64 MB each: above glibc's largest mmap threshold, so fresh mappings, never recycled heap.
  const std::size_t n = (std::size_t{64} << 20) / sizeof(std::uint64_t);
  reserveHugeToFill(filled, n);
  reserveHuge(reserved, n);
  const auto resident = [](const void* data, std::size_t bytes) {
    const auto begin = reinterpret_cast<std::uintptr_t>(data) & ~std::uintptr_t{4095};
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~std::uintptr_t{4095};
    std::vector<unsigned char> flags((end - begin) / 4096);
    EXPECT_EQ(mincore(reinterpret_cast<void*>(begin), end - begin, flags.data()), 0);
    return static_cast<std::size_t>(
        std::count_if(flags.begin(), flags.end(), [](unsigned char f) { return f & 1; }));
  };
  const std::size_t pages = (n * sizeof(std::uint64_t)) / 4096 - 1;
  EXPECT_GE(resident(filled.data(), n * sizeof(std::uint64_t)), pages)
      << "populated before any write";
  EXPECT_LT(resident(reserved.data(), n * sizeof(std::uint64_t)), pages / 2)
      << "reserved only: not yet mapped";
  filled.resize(n, 7U);
  EXPECT_EQ(filled[n - 1], 7U);
}

/// The whole 4 KB pages inside [data, data + bytes): how many, and how many are resident.
std::pair<std::size_t, std::size_t> residentPages(const void* data, std::size_t bytes) {
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + 4095) & ~std::uintptr_t{4095};
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~std::uintptr_t{4095};
  std::vector<unsigned char> flags((end - begin) / 4096);
  EXPECT_EQ(mincore(reinterpret_cast<void*>(begin), end - begin, flags.data()), 0);
  const auto resident =
      std::count_if(flags.begin(), flags.end(), [](unsigned char f) { return f & 1; });
  return {flags.size(), static_cast<std::size_t>(resident)};
}

TEST(HugePages, ALargeUnalignedRangeIsMappedInFullInPiecesOnEveryCore) {
  if (!PagePrefaulter::supported()) {
    GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE (Linux 5.14+)";
  }
  std::vector<unsigned char> buffer;
  reserveHuge(buffer, std::size_t{64} << 20);  // address space only
  const std::size_t offset = 12345;            // neither page nor 2 MB aligned, and an odd length
  const std::size_t length = (std::size_t{19} << 20) + 54321;
  unsigned char* range = buffer.data() + offset;
  populatePages(range, length);
  const auto [pages, resident] = residentPages(range, length);
  EXPECT_GT(pages, 4000U);
  EXPECT_EQ(resident, pages) << "every whole page of the range";
  // Beyond the 2 MB page that holds the range's end nothing was asked for.
  unsigned char* beyond = range + length + (std::size_t{4} << 20);
  EXPECT_EQ(residentPages(beyond, std::size_t{16} << 20).second, 0U);
}

TEST(HugePages, ARangeTooSmallForHugePagesIsPopulatedToo) {
  if (!PagePrefaulter::supported()) {
    GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE (Linux 5.14+)";
  }
  // 512 KB of a fresh mapping (malloc might hand out heap pages already mapped): below 2 MB
  // pages, and still populated, since a fault per 4 KB page costs about 14x what one
  // populating call does here.
  const std::size_t bytes = std::size_t{512} << 10;
  void* fresh = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(fresh, MAP_FAILED);
  EXPECT_EQ(residentPages(fresh, bytes).second, 0U) << "nothing mapped before";
  populatePages(fresh, bytes);
  const auto [pages, resident] = residentPages(fresh, bytes);
  EXPECT_EQ(pages, bytes / 4096);
  EXPECT_EQ(resident, pages) << "populated before any write";
  // Below kPopulateBytes the pages are left to fault in.
  void* small =
      mmap(nullptr, kPopulateBytes / 2, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(small, MAP_FAILED);
  populatePages(small, kPopulateBytes / 2);
  EXPECT_EQ(residentPages(small, kPopulateBytes / 2).second, 0U);
  munmap(fresh, bytes);
  munmap(small, kPopulateBytes / 2);
}

TEST(HugePages, AdvisedBufferIsBackedByHugePagesWhereTheKernelOffersThem) {
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(mode, modes);
  if (modes.find("[never]") != std::string::npos || modes.empty()) {
    GTEST_SKIP() << "transparent huge pages are off on this machine (" << modes << ")";
  }
  std::vector<unsigned char> buffer;
  resizeHuge(buffer, std::size_t{16} << 20);  // zero-filled: every page touched after the advice
  const long kilobytes = hugePagesKilobytesAt(buffer.data() + (std::size_t{8} << 20));
  ASSERT_GE(kilobytes, 0) << "no mapping found in /proc/self/smaps";
  EXPECT_GE(kilobytes, 2048) << "THP mode: " << modes;
}

}  // namespace
}  // namespace lidarscope::core
