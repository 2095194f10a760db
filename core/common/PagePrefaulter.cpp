#include "core/common/PagePrefaulter.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>

#include "core/common/HugePages.h"

namespace lidarscope::core {

namespace {

constexpr std::size_t kBlock = std::size_t{2} << 20;  // populate whole 2 MB pages where possible

}  // namespace

bool PagePrefaulter::supported() {
  static const bool known = [] {
    // Probe on one page of our own.
    std::vector<char> probe(std::size_t{1} << 16);
    return mapPagesNow(probe.data() + 8192, 8192);
  }();
  return known;
}

PagePrefaulter::PagePrefaulter() {
  if (supported()) {
    m_thread = std::thread([this] { run(); });
  }
}

PagePrefaulter::~PagePrefaulter() {
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_stop = true;
  }
  m_wake.notify_all();
  if (m_thread.joinable()) {
    m_thread.join();
  }
}

void PagePrefaulter::request(const void* data, std::size_t usedBytes, std::size_t capacityBytes,
                             std::size_t aheadBytes) {
  if (!m_thread.joinable() || data == nullptr) {
    return;
  }
  const std::size_t to = std::min(capacityBytes, usedBytes + aheadBytes);
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    const auto done = m_done.find(data);
    const std::size_t from =
        std::max(usedBytes, done == m_done.end() ? std::size_t{0} : done->second);
    if (from >= to) {
      return;
    }
    m_pending[data] = {from, to};
  }
  m_wake.notify_one();
}

void PagePrefaulter::flush() {
  std::unique_lock<std::mutex> lock(m_mutex);
  m_idle.wait(lock, [this] { return m_pending.empty() && !m_busy; });
}

std::size_t PagePrefaulter::populatedBytes() const {
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_populated;
}

void PagePrefaulter::run() {
  // The lowest priority: populating ahead uses idle time and does not take a core from the
  // workers when every core is busy (they then fault in the pages they touch themselves, and
  // only those). Nice 19 rather than SCHED_IDLE, so that the helper still progresses and never
  // holds the address-space lock for long while starved.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 19);
  std::unique_lock<std::mutex> lock(m_mutex);
  for (;;) {
    m_wake.wait(lock, [this] { return m_stop || !m_pending.empty(); });
    if (m_stop) {
      return;
    }
    const auto job = *m_pending.begin();
    m_pending.erase(m_pending.begin());
    m_busy = true;
    lock.unlock();
    // In 2 MB steps, so that a newer request or a stop is seen soon.
    const auto base = reinterpret_cast<std::uintptr_t>(job.first);
    std::size_t at = job.second.from;
    while (at < job.second.to) {
      const std::size_t next = std::min(job.second.to, (at / kBlock + 1) * kBlock);
      static_cast<void>(mapPagesNow(reinterpret_cast<const void*>(base + at), next - at));
      std::lock_guard<std::mutex> progress(m_mutex);
      m_done[job.first] = std::max(m_done[job.first], next);
      m_populated += next - at;
      at = next;
      if (m_stop) {
        break;
      }
    }
    lock.lock();
    m_busy = false;
    if (m_pending.empty()) {
      m_idle.notify_all();
    }
  }
}

}  // namespace lidarscope::core
