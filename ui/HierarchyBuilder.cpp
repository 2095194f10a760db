#include "ui/HierarchyBuilder.h"

#include <QtConcurrent/QtConcurrent>

#include "core/common/Error.h"

namespace lidarscope::ui {

HierarchyBuilder::HierarchyBuilder(QObject* parent) : QObject(parent) {
  connect(&m_watcher, &QFutureWatcher<Result>::finished, this, &HierarchyBuilder::onDone);
}

HierarchyBuilder::~HierarchyBuilder() {
  cancel();
  m_watcher.waitForFinished();
}

void HierarchyBuilder::cancel() {
  if (m_token) {
    m_token->requestCancel();
  }
  m_cloud.reset();
}

void HierarchyBuilder::build(std::shared_ptr<const core::PointCloud> cloud) {
  cancel();
  // A cancelled build ends within one of its stages; wait so that one build runs at a time.
  m_watcher.waitForFinished();
  m_token = std::make_shared<core::CancelToken>();
  m_cloud = std::move(cloud);
  m_watcher.setFuture(QtConcurrent::run([cloud = m_cloud, token = m_token]() -> Result {
    core::TaskContext task({}, token.get());
    try {
      return std::make_shared<const core::PointHierarchy>(*cloud, task);
    } catch (const core::CancelledError&) {
      return nullptr;
    }
  }));
}

void HierarchyBuilder::onDone() {
  Result hierarchy = m_watcher.result();
  const std::shared_ptr<const core::PointCloud> cloud = std::exchange(m_cloud, nullptr);
  if (hierarchy && cloud) {
    emit ready(cloud.get(), std::move(hierarchy));
  }
}

}  // namespace lidarscope::ui
