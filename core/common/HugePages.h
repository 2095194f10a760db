#pragma once
// Large buffers backed by 2 MB pages. A fresh 4 KB page is slow to touch the first time, and less
// so per byte when the kernel maps 2 MB pages at once, which Linux does in its default "madvise"
// mode only for ranges that ask for it. A one-shot run of the pipeline touches a few hundred MB of
// fresh buffers, so the big ones ask (docs/benchmarks.md has the costs measured here).

#include <algorithm>
#include <cstddef>
#include <vector>

namespace lidarscope::core {

/// Buffers below this are left alone: their pages are few, or already in the heap.
inline constexpr std::size_t kHugePageAdviceBytes = std::size_t{2} << 20;

/// Asks for 2 MB pages on the 2 MB-aligned part of [data, data + bytes) (Linux
/// madvise(MADV_HUGEPAGE); a no-op elsewhere, for small ranges, or when the kernel refuses).
/// Only pages not yet touched benefit.
void adviseHugePages(const void* data, std::size_t bytes) noexcept;

/// Maps the pages spanning [data, data + bytes) now, in one call (Linux
/// madvise(MADV_POPULATE_WRITE); contents untouched, safe while others write them). False only
/// when the system has no such call (before Linux 5.14, or not Linux); a range freed meanwhile
/// just gets nothing done.
bool mapPagesNow(const void* data, std::size_t bytes) noexcept;

/// Ranges below this fault their few pages in as they are written.
inline constexpr std::size_t kPopulateBytes = std::size_t{64} << 10;

/// mapPagesNow for ranges of kPopulateBytes or more that are about to be written in full: one
/// system call instead of a fault per page, far cheaper per page, so buffers too small for 2 MB
/// pages are populated too.
void populatePages(const void* data, std::size_t bytes) noexcept;

/// v.reserve(n), growing at least twofold (as push_back would), with huge-page advice on the new
/// allocation.
template <typename T, typename A>
void reserveHuge(std::vector<T, A>& v, std::size_t n) {
  if (v.capacity() >= n) {
    return;
  }
  v.reserve(std::max(n, 2 * v.capacity()));
  adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

/// reserveHuge(v, n) for a vector that will be filled to exactly n: the new part's pages are
/// populated at once.
template <typename T, typename A>
void reserveHugeToFill(std::vector<T, A>& v, std::size_t n) {
  reserveHuge(v, n);
  if (n > v.size()) {
    populatePages(v.data() + v.size(), (n - v.size()) * sizeof(T));
  }
}

/// v.resize(n), with huge-page advice on a new allocation and the grown part populated at once.
template <typename T, typename A>
void resizeHuge(std::vector<T, A>& v, std::size_t n) {
  reserveHugeToFill(v, n);
  v.resize(n);
}

template <typename T, typename A, typename U>
void resizeHuge(std::vector<T, A>& v, std::size_t n, const U& value) {
  reserveHugeToFill(v, n);
  v.resize(n, value);
}

/// The allocator's untyped half: blocks of kHugePageAdviceBytes or more are 2 MB aligned,
/// advised and populated (their users, hash tables and point columns, write all of them soon),
/// smaller ones come from operator new.
struct HugePageBlocks {
  static void* allocate(std::size_t bytes);
  static void release(void* data, std::size_t bytes) noexcept;
};

/// An allocator for containers whose element type is private, such as hash maps: allocations of
/// kHugePageAdviceBytes or more are 2 MB aligned and advised, smaller ones come from operator new.
template <typename T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() noexcept = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}  // NOLINT: allocator rebinding
  T* allocate(std::size_t n) { return static_cast<T*>(HugePageBlocks::allocate(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { HugePageBlocks::release(p, n * sizeof(T)); }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
  template <typename U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept {
    return false;
  }
};

}  // namespace lidarscope::core
