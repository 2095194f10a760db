#include "core/common/HugePages.h"

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <new>

#include "core/common/Parallel.h"

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace lidarscope::core {

namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
/// Ranges are mapped in pieces of this size on all cores (a few per core for balance).
constexpr std::size_t kParallelPopulatePiece = std::size_t{4} << 20;
}  // namespace

void adviseHugePages(const void* data, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (data == nullptr || bytes < kHugePageAdviceBytes) {
    return;
  }
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
  if (last > first) {
    // Advice only: a kernel without transparent huge pages says no and nothing changes.
    static_cast<void>(madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE));
  }
#else
  static_cast<void>(data);
  static_cast<void>(bytes);
#endif
}

bool mapPagesNow(const void* data, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  static const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto begin = reinterpret_cast<std::uintptr_t>(data) & ~(page - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes + page - 1) & ~(page - 1);
  if (data == nullptr || end <= begin) {
    return true;
  }
  return madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE) == 0 ||
         errno != EINVAL;
#else
  static_cast<void>(data);
  static_cast<void>(bytes);
  return false;
#endif
}

void populatePages(const void* data, std::size_t bytes) noexcept {
  if (bytes < kPopulateBytes) {
    return;
  }
  // Advice only: without the call the pages fault in as they are written. Large ranges are
  // mapped by all cores at once in 2 MB-aligned pieces: on a virtual machine a fresh page costs
  // the host's first touch too, which cores pay in parallel; recycled pages cost little either
  // way.
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t end = begin + bytes;
  const std::size_t pieces = bytes / kParallelPopulatePiece;
  if (pieces < 2 || effectiveThreads(0) < 2) {
    static_cast<void>(mapPagesNow(data, bytes));
    return;
  }
  try {
    parallelChunks(pieces, 1, 0, [&](std::size_t first, std::size_t last) {
      for (std::size_t piece = first; piece < last; ++piece) {
        const std::uintptr_t from =
            piece == 0 ? begin : (begin + piece * kParallelPopulatePiece) & ~(kHugePage - 1);
        const std::uintptr_t to =
            piece + 1 == pieces ? end
                                : (begin + (piece + 1) * kParallelPopulatePiece) & ~(kHugePage - 1);
        static_cast<void>(mapPagesNow(reinterpret_cast<const void*>(from), to - from));
      }
    });
  } catch (...) {
    // No worker could be started: the pages fault in as they are written.
  }
}

void* HugePageBlocks::allocate(std::size_t bytes) {
  if (bytes < kHugePageAdviceBytes) {
    void* data = ::operator new(bytes);
    populatePages(data, bytes);  // written soon too, and a fault per 4 KB page costs more
    return data;
  }
  const std::size_t rounded = (bytes + kHugePage - 1) & ~(kHugePage - 1);
  void* data = std::aligned_alloc(kHugePage, rounded);
  if (data == nullptr) {
    throw std::bad_alloc();
  }
  adviseHugePages(data, rounded);
  // The containers that ask (hash tables, point columns) write all of a block soon.
  populatePages(data, bytes);
  return data;
}

void HugePageBlocks::release(void* data, std::size_t bytes) noexcept {
  if (bytes < kHugePageAdviceBytes) {
    ::operator delete(data);
  } else {
    std::free(data);
  }
}

}  // namespace lidarscope::core
