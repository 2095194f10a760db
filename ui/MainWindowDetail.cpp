// What the window's view draws: the loaded cloud's hierarchy (built in the background, shared by
// every cloud shown for it), the point budget setting, the class filter and the status bar's
// count of the points drawn.

#include <QActionGroup>
#include <QColor>
#include <QIcon>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QPixmap>
#include <QSettings>
#include <QSignalBlocker>
#include <algorithm>

#include "core/classify/VoxelClasses.h"
#include "ui/CloudView.h"
#include "ui/HierarchyBuilder.h"
#include "ui/MainWindow.h"
#include "ui/render/PointColoring.h"

namespace lidarscope::ui {

void MainWindow::showCloud(std::shared_ptr<const core::PointCloud> cloud, bool keepCamera) {
  m_view->scene().setCloud(std::move(cloud), m_hierarchy, keepCamera);
}

void MainWindow::indexForView() {
  const std::size_t budget = pointBudget();
  if (!m_loaded || m_hierarchy || budget == 0 || m_loaded->cloud->size() <= budget) {
    return;
  }
  if (!m_hierarchyBuilder->busy()) {
    m_indexing = m_loaded->cloud.get();
    m_hierarchyBuilder->build(m_loaded->cloud);
  }
  showDetailStatus();
}

bool MainWindow::viewIndexed() const {
  return m_hierarchy != nullptr || !m_hierarchyBuilder->busy();
}

std::size_t MainWindow::pointBudget() const { return m_view->scene().pointBudget(); }

void MainWindow::setPointBudget(std::size_t points, bool remember) {
  m_view->scene().setPointBudget(points);
  if (remember) {
    QSettings().setValue("view/pointBudget", static_cast<qulonglong>(points));
  }
  for (QAction* action : findChildren<QAction*>(QStringLiteral("pointBudget"))) {
    action->setChecked(action->data().toULongLong() == points);
  }
  indexForView();
  m_view->refresh();
}

QString MainWindow::detailText() const {
  const CloudScene& scene = m_view->scene();
  if (scene.pointCount() == 0) {
    return {};
  }
  const QLocale locale;
  QString text = tr("%1 of %2 points drawn")
                     .arg(locale.toString(static_cast<qulonglong>(scene.drawnPointCount())),
                          locale.toString(static_cast<qulonglong>(scene.pointCount())));
  switch (scene.detailMode()) {
    case DetailMode::All:
      break;
    case DetailMode::EveryNth:
      text += m_hierarchyBuilder->busy() ? tr(" (every n-th while the view's index is built)")
                                         : tr(" (every n-th)");
      break;
    case DetailMode::Hierarchy:
      text += scene.detailComplete() ? tr(" (every point in view)") : tr(" (by view)");
      break;
  }
  return text;
}

void MainWindow::showDetailStatus() {
  m_detailStatus->setText(detailText());
  const std::size_t budget = pointBudget();
  m_detailStatus->setToolTip(
      budget == 0 ? tr("Every point is drawn (View > Point budget)")
                  : tr("At most %1 points are drawn; zoom in to see every point of a region "
                       "(View > Point budget)")
                        .arg(QLocale().toString(static_cast<qulonglong>(budget))));
}

void MainWindow::buildPointBudgetMenu(QMenu* view) {
  QMenu* menu = view->addMenu(tr("Point &budget"));
  auto* group = new QActionGroup(menu);
  const std::size_t stored =
      QSettings()
          .value("view/pointBudget", qulonglong{CloudScene::kDefaultPointBudget})
          .toULongLong();
  const std::pair<std::size_t, QString> choices[] = {
      {500000, tr("500,000 points")},
      {1000000, tr("1 million points (software OpenGL)")},
      {3000000, tr("3 million points")},
      {10000000, tr("10 million points (a GPU)")},
      {0, tr("Every point")}};
  for (const auto& [points, name] : choices) {
    QAction* action = menu->addAction(name);
    action->setObjectName(QStringLiteral("pointBudget"));
    action->setCheckable(true);
    action->setData(static_cast<qulonglong>(points));
    action->setChecked(points == stored);
    group->addAction(action);
    connect(action, &QAction::triggered, this,
            [this, points = points]() { setPointBudget(points); });
  }
  m_view->scene().setPointBudget(stored);

  connect(
      m_hierarchyBuilder, &HierarchyBuilder::ready, this,
      [this](const core::PointCloud* cloud, std::shared_ptr<const core::PointHierarchy> index) {
        if (!m_loaded || cloud != m_indexing || index->pointCount() != m_loaded->cloud->size()) {
          return;  // another cloud was opened meanwhile
        }
        m_hierarchy = std::move(index);
        m_view->scene().setHierarchy(m_hierarchy);
        m_view->refresh();
      });
  connect(m_view, &CloudView::detailChanged, this, &MainWindow::showDetailStatus);
}

QMenu* MainWindow::viewMenuFor(std::optional<std::size_t> point) {
  auto* menu = new QMenu(this);
  if (point && m_loaded && *point < m_loaded->cloud->size()) {
    const std::size_t p = *point;
    menu->addAction(tr("Inspect point %1").arg(p), this, [this, p]() { inspectPoint(p); });
    menu->addAction(tr("Frame this point"), this, [this, p]() {
      m_view->scene().lookAt(m_loaded->cloud->localPoint(p).cast<double>(), 10.0);
      m_view->refresh();
    });
    if (m_analysis && m_analysis->run && p < m_analysis->run->grid().pointCount()) {
      const std::uint8_t label =
          m_analysis->classes().label[m_analysis->run->grid().pointVoxel()[p]];
      menu->addAction(
          tr("Hide class %1").arg(QString::fromStdString(m_analysis->classes().nameOf(label))),
          this, [this, label]() { setClassShown(label, false); });
    }
    menu->addSeparator();
  }
  if (anyHidden()) {
    menu->addAction(tr("Show every class"), this, &MainWindow::showEveryPoint);
  }
  if (QAction* fit = findChild<QAction*>(QStringLiteral("zoomToFit"))) {
    menu->addAction(fit);  // View > Zoom to fit, its shortcut shown
  }
  return menu;
}

}  // namespace lidarscope::ui
