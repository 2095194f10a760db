#pragma once
// First-touch page faults off the critical path: a helper thread populates (Linux
// madvise(MADV_POPULATE_WRITE)) the reserved pages just beyond the used part of growing buffers,
// so that a stream appending to them does not stop on faults (a fresh page's first touch is
// slow on virtual machines). It runs
// at the lowest priority: in idle time, not on a core the stream's workers need. The
// kernel maps the pages without changing their contents, so this is safe while the owner writes
// the buffer; where the call is unsupported the helper does nothing.

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <vector>

namespace lidarscope::core {

class PagePrefaulter {
 public:
  PagePrefaulter();
  ~PagePrefaulter();
  PagePrefaulter(const PagePrefaulter&) = delete;
  PagePrefaulter& operator=(const PagePrefaulter&) = delete;

  /// Asks for [data + used, data + used + ahead) to be populated, clamped to the capacity. Does
  /// not wait; a newer request for the same buffer replaces an older one.
  void request(const void* data, std::size_t usedBytes, std::size_t capacityBytes,
               std::size_t aheadBytes);
  /// The same for a vector: `ahead` elements past its size, within its capacity.
  template <typename V>
  void requestAhead(const V& v, std::size_t aheadElements) {
    using T = typename V::value_type;
    request(v.data(), v.size() * sizeof(T), v.capacity() * sizeof(T), aheadElements * sizeof(T));
  }
  /// For a buffer that just grew by `grown` elements: one such step ahead, at least one 2 MB
  /// page, so the next step finds its pages mapped. (Three steps populated up to 60 MB that a
  /// stream of big chunks never used.)
  template <typename V>
  void keepAhead(const V& v, std::size_t grown) {
    using T = typename V::value_type;
    requestAhead(v, std::max(grown, (std::size_t{2} << 20) / sizeof(T)));
  }
  /// Waits until every request so far is done (for tests and measurements).
  void flush();
  /// Bytes the helper has populated so far.
  std::size_t populatedBytes() const;
  /// Whether this system populates pages (Linux 5.14 or later); otherwise requests are ignored.
  static bool supported();

 private:
  struct Range {
    std::size_t from;  ///< byte offsets from the buffer's start
    std::size_t to;
  };
  void run();

  mutable std::mutex m_mutex;
  std::condition_variable m_wake;
  std::condition_variable m_idle;
  std::unordered_map<const void*, Range> m_pending;
  std::unordered_map<const void*, std::size_t> m_done;  ///< populated up to, per buffer
  std::size_t m_populated = 0;
  bool m_busy = false;
  bool m_stop = false;
  std::thread m_thread;
};

}  // namespace lidarscope::core
