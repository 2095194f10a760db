// The page prefaulter maps pages ahead of a growing buffer without touching its contents.

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <numeric>
#include <vector>

#include "core/common/HugePages.h"
#include "core/common/PagePrefaulter.h"

namespace lidarscope::core {
namespace {

/// The pages that [data, data + bytes) spans.
std::size_t spannedPages(const void* data, std::size_t bytes) {
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto begin = reinterpret_cast<std::uintptr_t>(data) & ~(page - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes + page - 1) & ~(page - 1);
  return (end - begin) / page;
}

/// How many of the pages in [data, data + bytes) are resident (mincore).
std::size_t residentPages(const void* data, std::size_t bytes) {
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto begin = reinterpret_cast<std::uintptr_t>(data) & ~(page - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes + page - 1) & ~(page - 1);
  std::vector<unsigned char> flags((end - begin) / page);
  if (mincore(reinterpret_cast<void*>(begin), end - begin, flags.data()) != 0) {
    return 0;
  }
  return static_cast<std::size_t>(
      std::count_if(flags.begin(), flags.end(), [](unsigned char f) { return f & 1; }));
}

TEST(PagePrefaulter, PopulatesAheadOfTheUsedPartAndNoFurther) {
  if (!PagePrefaulter::supported()) {
    GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE (Linux 5.14+)";
  }
  std::vector<std::uint32_t> buffer;
  // 64 MB of address space, not touched (a fresh mapping: none of it resident yet).
  buffer.reserve(std::size_t{16} << 20);
  buffer.resize(1000);
  std::iota(buffer.begin(), buffer.end(), 7U);
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const char* base = reinterpret_cast<const char*>(buffer.data());
  const std::size_t farOffset = std::size_t{48} << 20;
  ASSERT_EQ(residentPages(base + farOffset, 4 * page), 0U) << "the far end starts untouched";
  PagePrefaulter prefaulter;
  const std::size_t ahead = (std::size_t{4} << 20) / sizeof(std::uint32_t);  // 4 MB
  prefaulter.requestAhead(buffer, ahead);
  prefaulter.flush();
  EXPECT_GE(prefaulter.populatedBytes(), (std::size_t{4} << 20) - 4000);
  const std::size_t wanted = ahead * sizeof(std::uint32_t);
  // [4000, 4000 + 4 MB) was asked for: every page inside it is mapped.
  EXPECT_EQ(residentPages(base + page, wanted - 2 * page),
            spannedPages(base + page, wanted - 2 * page))
      << "every requested page is mapped";
  EXPECT_EQ(residentPages(base + farOffset, 4 * page), 0U) << "nothing far beyond the request";
  // Contents are unchanged, and the buffer grows into the populated pages as usual.
  for (std::uint32_t i = 0; i < 1000; ++i) {
    ASSERT_EQ(buffer[i], 7U + i);
  }
  buffer.resize(ahead);
  EXPECT_EQ(buffer[999], 1006U);
  EXPECT_EQ(buffer[ahead - 1], 0U);
  // A repeated request adds nothing; a request past the capacity is clamped to it.
  const std::size_t before = prefaulter.populatedBytes();
  prefaulter.request(base, 4000, buffer.capacity() * sizeof(std::uint32_t), wanted - 4000);
  prefaulter.flush();
  EXPECT_EQ(prefaulter.populatedBytes(), before);
  prefaulter.request(base, buffer.capacity() * sizeof(std::uint32_t) - page,
                     buffer.capacity() * sizeof(std::uint32_t), std::size_t{1} << 30);
  prefaulter.flush();
  EXPECT_EQ(prefaulter.populatedBytes(), before + page);
}

TEST(PagePrefaulter, WritesWhileItPopulatesAreKept) {
  // The owner keeps appending while the helper maps the pages ahead of it.
  std::vector<std::uint64_t> buffer;
  reserveHuge(buffer, std::size_t{4} << 20);
  PagePrefaulter prefaulter;
  for (std::uint64_t i = 0; i < (std::uint64_t{4} << 20); ++i) {
    buffer.push_back(i * 2654435761ULL);
    if ((i & 0xFFFF) == 0) {
      prefaulter.requestAhead(buffer, std::size_t{1} << 18);
    }
  }
  prefaulter.flush();
  for (std::uint64_t i = 0; i < buffer.size(); ++i) {
    ASSERT_EQ(buffer[i], i * 2654435761ULL);
  }
}

}  // namespace
}  // namespace lidarscope::core
