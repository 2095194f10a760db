#pragma once
// Builds the view's PointHierarchy for a loaded cloud off the GUI thread, beside whatever task
// runs (it never blocks Compute), one cloud at a time: a newer cloud cancels the older build.

#include <QFutureWatcher>
#include <QObject>
#include <memory>

#include "core/cloud/PointCloud.h"
#include "core/common/TaskContext.h"
#include "core/index/PointHierarchy.h"

namespace lidarscope::ui {

class HierarchyBuilder : public QObject {
  Q_OBJECT
 public:
  explicit HierarchyBuilder(QObject* parent = nullptr);
  ~HierarchyBuilder() override;

  /// Starts indexing `cloud` (kept alive by the build), cancelling a build of another cloud.
  void build(std::shared_ptr<const core::PointCloud> cloud);
  /// Cancels the build under way, if any (its result is dropped).
  void cancel();
  bool busy() const { return m_cloud != nullptr; }

 signals:
  /// The hierarchy of `cloud`, on the GUI thread.
  void ready(const core::PointCloud* cloud, std::shared_ptr<const core::PointHierarchy> hierarchy);

 private:
  using Result = std::shared_ptr<const core::PointHierarchy>;
  void onDone();

  QFutureWatcher<Result> m_watcher;
  std::shared_ptr<core::CancelToken> m_token;
  std::shared_ptr<const core::PointCloud> m_cloud;
};

}  // namespace lidarscope::ui
