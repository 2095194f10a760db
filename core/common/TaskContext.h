#pragma once
// Progress and cancellation for long core work (architecture.md, Contracts).

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <string>

namespace lidarscope::core {

/// Shared cancel flag: the UI (or a signal handler) sets it, workers poll it. Thread-safe.
class CancelToken {
 public:
  void requestCancel() noexcept { m_cancelled.store(true, std::memory_order_relaxed); }
  bool isCancelled() const noexcept { return m_cancelled.load(std::memory_order_relaxed); }
  void reset() noexcept { m_cancelled.store(false, std::memory_order_relaxed); }

 private:
  std::atomic<bool> m_cancelled{false};
};

/// Handed to every long core function. reportProgress may be called from any thread; the sink is
/// invoked at most every minInterval (and always for 0 and 1) so a GUI is never flooded.
/// checkCancelled throws CancelledError once the token is set. A default-constructed context
/// reports nowhere and never cancels.
class TaskContext {
 public:
  /// fraction in [0, 1] of the current stage; stage names what runs ("voxelize", "read").
  using ProgressSink = std::function<void(double fraction, const std::string& stage)>;

  TaskContext() = default;
  explicit TaskContext(ProgressSink sink, const CancelToken* token = nullptr,
                       std::chrono::milliseconds minInterval = std::chrono::milliseconds(50));

  void reportProgress(double fraction, const std::string& stage);
  void checkCancelled() const;
  bool isCancelled() const noexcept { return m_token != nullptr && m_token->isCancelled(); }

  /// A context that does nothing; the default argument of core functions.
  static TaskContext& none();

 private:
  ProgressSink m_sink;
  const CancelToken* m_token = nullptr;
  std::chrono::milliseconds m_minInterval{50};
  std::mutex m_mutex;
  std::chrono::steady_clock::time_point m_lastReport{};
};

}  // namespace lidarscope::core
