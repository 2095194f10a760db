#pragma once
// Runs one long core task at a time off the GUI thread (QtConcurrent) with progress, a Cancel that
// really stops it (the core polls the CancelToken), and a result applied on the GUI thread only
// if the task finished: a cancelled or failed task leaves the previous result as it was.

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <functional>
#include <memory>

#include "core/common/TaskContext.h"

namespace lidarscope::ui {

class TaskRunner : public QObject {
  Q_OBJECT
 public:
  /// The worker computes plain data and returns what to do with it on the GUI thread.
  using Apply = std::function<void()>;
  using Work = std::function<Apply(core::TaskContext& task)>;

  explicit TaskRunner(QObject* parent = nullptr);
  ~TaskRunner() override;

  /// Starts `work` unless a task runs (returns false then).
  bool start(const QString& label, Work work);
  bool busy() const { return m_busy; }
  const QString& label() const { return m_label; }

  /// Cancels and blocks until the worker has stopped (its result is dropped): for shutdown, when
  /// what the worker reads is about to be destroyed.
  void cancelAndWait();

 public slots:
  void cancel();

 signals:
  void started(const QString& label);
  void progress(double fraction, const QString& stage);
  /// The worker is done; its result is about to be applied on the GUI thread.
  void workDone(const QString& label);
  void finished(const QString& label, double seconds);
  void failed(const QString& label, const QString& message);
  void cancelled(const QString& label);
  /// After finished, failed or cancelled.
  void idle();

 private:
  struct Outcome {
    Apply apply;
    QString error;
    bool cancelled = false;
    double seconds = 0.0;
  };
  void onDone();

  QFutureWatcher<Outcome> m_watcher;
  std::shared_ptr<core::CancelToken> m_token;
  QString m_label;
  bool m_busy = false;
};

}  // namespace lidarscope::ui
