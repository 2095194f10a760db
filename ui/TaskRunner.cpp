#include "ui/TaskRunner.h"

#include <QMetaObject>
#include <QPointer>
#include <QtConcurrent/QtConcurrent>
#include <chrono>

#include "core/common/Error.h"

namespace lidarscope::ui {

TaskRunner::TaskRunner(QObject* parent) : QObject(parent) {
  connect(&m_watcher, &QFutureWatcher<Outcome>::finished, this, &TaskRunner::onDone);
}

TaskRunner::~TaskRunner() { cancelAndWait(); }

void TaskRunner::cancelAndWait() {
  if (m_busy) {
    m_token->requestCancel();
    m_watcher.disconnect(this);
    m_watcher.waitForFinished();
    m_busy = false;
  }
}

bool TaskRunner::start(const QString& label, Work work) {
  if (m_busy) {
    return false;
  }
  m_busy = true;
  m_label = label;
  m_token = std::make_shared<core::CancelToken>();
  emit started(label);
  QPointer<TaskRunner> self(this);
  auto token = m_token;
  m_watcher.setFuture(QtConcurrent::run([self, token, work = std::move(work)]() {
    Outcome outcome;
    // Progress crosses to the GUI thread as a queued call; the core throttles it to 20 Hz.
    core::TaskContext task(
        [self](double fraction, const std::string& stage) {
          const QString name = QString::fromStdString(stage);
          QMetaObject::invokeMethod(
              self.data(),
              [self, fraction, name]() {
                if (self) {
                  emit self->progress(fraction, name);
                }
              },
              Qt::QueuedConnection);
        },
        token.get());
    const auto begin = std::chrono::steady_clock::now();
    try {
      outcome.apply = work(task);
    } catch (const core::CancelledError&) {
      outcome.cancelled = true;
    } catch (const std::exception& error) {
      outcome.error = QString::fromUtf8(error.what());
    } catch (...) {
      outcome.error = QStringLiteral("unknown error");
    }
    outcome.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return outcome;
  }));
  return true;
}

void TaskRunner::cancel() {
  if (m_busy) {
    m_token->requestCancel();
  }
}

void TaskRunner::onDone() {
  Outcome outcome = m_watcher.result();
  m_busy = false;
  const QString label = m_label;
  emit workDone(label);
  if (outcome.cancelled || (m_token->isCancelled() && outcome.error.isEmpty())) {
    emit cancelled(label);
  } else if (!outcome.error.isEmpty()) {
    emit failed(label, outcome.error);
  } else {
    try {
      if (outcome.apply) {
        outcome.apply();
      }
      emit finished(label, outcome.seconds);
    } catch (const std::exception& error) {
      emit failed(label, QString::fromUtf8(error.what()));
    }
  }
  emit idle();
}

}  // namespace lidarscope::ui
