#include "core/common/TaskContext.h"

#include "core/common/Error.h"

namespace lidarscope::core {

TaskContext::TaskContext(ProgressSink sink, const CancelToken* token,
                         std::chrono::milliseconds minInterval)
    : m_sink(std::move(sink)), m_token(token), m_minInterval(minInterval) {}

void TaskContext::reportProgress(double fraction, const std::string& stage) {
  if (!m_sink) {
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(m_mutex);
  const bool endpoint = fraction <= 0.0 || fraction >= 1.0;
  if (!endpoint && now - m_lastReport < m_minInterval) {
    return;
  }
  m_lastReport = now;
  m_sink(fraction < 0.0 ? 0.0 : (fraction > 1.0 ? 1.0 : fraction), stage);
}

void TaskContext::checkCancelled() const {
  if (isCancelled()) {
    throw CancelledError();
  }
}

TaskContext& TaskContext::none() {
  // Stateless apart from the throttle, which a sink-less context never touches.
  static TaskContext context;
  return context;
}

}  // namespace lidarscope::core
