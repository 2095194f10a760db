// MainWindow: what the view shows of the cloud. Classes (View > Show classes, the buttons under
// the Parameters panel, the view's menu) and the categories of a label field (a click on the
// legend) are hidden and shown again, each change one Edit > Undo step.

#include <QAction>
#include <QColor>
#include <QComboBox>
#include <QIcon>
#include <QPixmap>
#include <QSignalBlocker>
#include <QUndoStack>
#include <algorithm>

#include "core/classify/VoxelClasses.h"
#include "core/cloud/FieldChunks.h"
#include "ui/CloudView.h"
#include "ui/MainWindow.h"
#include "ui/VisibilityChange.h"
#include "ui/render/PointColoring.h"

namespace lidarscope::ui {

namespace {
template <typename Values, typename Value>
bool contains(const Values& values, const Value& value) {
  return std::find(values.begin(), values.end(), value) != values.end();
}

template <typename Values, typename Value>
void setMember(Values& values, const Value& value, bool member) {
  const auto found = std::find(values.begin(), values.end(), value);
  if (member && found == values.end()) {
    values.push_back(value);
  } else if (!member && found != values.end()) {
    values.erase(found);
  }
}
}  // namespace

QList<QAction*> MainWindow::classFilterActions() {
  QList<QAction*> existing = findChildren<QAction*>(QStringLiteral("showClass"));
  if (!existing.isEmpty()) {
    return existing;
  }
  const std::pair<std::uint8_t, QString> classes[] = {{0, tr("scatter")},
                                                      {1, tr("linear")},
                                                      {2, tr("surface")},
                                                      {core::kUnknownClass, tr("unknown")}};
  QList<QAction*> actions;
  for (const auto& [label, name] : classes) {
    // A swatch of the class colour, so the buttons read as the legend does.
    QPixmap swatch(12, 12);
    const Rgb colour = classColor(label);
    swatch.fill(QColor(colour[0], colour[1], colour[2]));
    auto* action = new QAction(QIcon(swatch), name, this);
    action->setObjectName(QStringLiteral("showClass"));
    action->setCheckable(true);
    action->setChecked(true);
    action->setData(label);
    action->setToolTip(tr("Show or hide the %1 points").arg(name));
    connect(action, &QAction::toggled, this,
            [this, label = label](bool shown) { setClassShown(label, shown); });
    actions << action;
  }
  return actions;
}

void MainWindow::buildClassFilterMenu(QMenu* view) {
  view->addMenu(tr("Show &classes"))->addActions(classFilterActions());
}

void MainWindow::setClassShown(std::uint8_t label, bool shown) {
  if (contains(m_hiddenClasses, label) != shown) {
    syncClassActions(label, shown);  // an action already toggled stays as the user left it
    return;
  }
  const QString name =
      QString::fromStdString(classLegend().categories[label < 3 ? label : 3].first);
  m_undo->push(new VisibilityChange(shown ? tr("Show %1").arg(name) : tr("Hide %1").arg(name),
                                    shown, [this, label, name](bool show) {
                                      say(show ? tr("Showing the %1 points").arg(name)
                                               : tr("The %1 points are hidden (Edit > Undo, or "
                                                    "show the class again)")
                                                     .arg(name));
                                      setMember(m_hiddenClasses, label, !show);
                                      syncClassActions(label, show);
                                      applyVisibility();
                                    }));
}

void MainWindow::syncClassActions(std::uint8_t label, bool shown) {
  for (QAction* action : findChildren<QAction*>(QStringLiteral("showClass"))) {
    if (action->data().toUInt() == label && action->isChecked() != shown) {
      const QSignalBlocker quiet(action);
      action->setChecked(shown);
    }
  }
}

void MainWindow::setCategoryShown(const std::string& field, std::int64_t value, bool shown) {
  const core::PointCloud* cloud = shownCloud();
  if (cloud == nullptr) {
    return;
  }
  if (field == cloud->resultName("class")) {
    if (value >= 0 && value <= 255) {
      setClassShown(static_cast<std::uint8_t>(value), shown);
    }
    return;
  }
  std::vector<std::int64_t>& hidden = m_hiddenCategories[field];
  if (contains(hidden, value) != shown) {
    return;
  }
  // As the legend names it ("facade (1400)") when it shows this field, else field and value.
  QString name = QStringLiteral("%1 %2").arg(QString::fromStdString(field)).arg(value);
  const ColorLegend& legend = m_view->scene().legend();
  if (m_colorBy->currentText().toStdString() == field) {
    const auto found = std::find(legend.values.begin(), legend.values.end(), value);
    if (found != legend.values.end()) {
      name = QString::fromStdString(
          legend.categories[static_cast<std::size_t>(found - legend.values.begin())].first);
    }
  }
  m_undo->push(new VisibilityChange(shown ? tr("Show %1").arg(name) : tr("Hide %1").arg(name),
                                    shown, [this, field, value, name](bool show) {
                                      say(show ? tr("Showing the %1 points").arg(name)
                                               : tr("The %1 points are hidden (Edit > Undo, or "
                                                    "click the legend entry again)")
                                                     .arg(name));
                                      setMember(m_hiddenCategories[field], value, !show);
                                      applyVisibility();
                                    }));
}

bool MainWindow::categoryShown(const std::string& field, std::int64_t value) const {
  const core::PointCloud* cloud = shownCloud();
  if (cloud != nullptr && field == cloud->resultName("class")) {
    return !contains(m_hiddenClasses, value);
  }
  const auto found = m_hiddenCategories.find(field);
  return found == m_hiddenCategories.end() || !contains(found->second, value);
}

void MainWindow::toggleLegendEntry(std::size_t entry) {
  const ColorLegend& legend = m_view->scene().legend();
  if (!legend.categorical || entry >= legend.values.size()) {
    return;  // components: too many to filter one by one
  }
  const std::string field = m_colorBy->currentText().toStdString();
  const std::int64_t value = legend.values[entry];
  setCategoryShown(field, value, !categoryShown(field, value));
}

bool MainWindow::anyHidden() const {
  return !m_hiddenClasses.empty() ||
         std::any_of(m_hiddenCategories.begin(), m_hiddenCategories.end(),
                     [](const auto& field) { return !field.second.empty(); });
}

void MainWindow::showEveryPoint() {
  if (!anyHidden()) {
    return;
  }
  m_undo->beginMacro(tr("Show every class"));
  for (const std::uint8_t label : std::vector<std::uint8_t>(m_hiddenClasses)) {
    setClassShown(label, true);
  }
  for (const auto& [field, values] : decltype(m_hiddenCategories)(m_hiddenCategories)) {
    for (const std::int64_t value : values) {
      setCategoryShown(field, value, true);
    }
  }
  m_undo->endMacro();
}

void MainWindow::applyVisibility() {
  applyVisibilityFilter();
  markLegendHidden();
  m_view->refresh();
}

void MainWindow::markLegendHidden() {
  const ColorLegend& legend = m_view->scene().legend();
  std::vector<bool> hidden(legend.values.size());
  const std::string field = m_colorBy->currentText().toStdString();
  for (std::size_t i = 0; i < legend.values.size(); ++i) {
    hidden[i] = !categoryShown(field, legend.values[i]);
  }
  m_view->scene().setLegendHidden(std::move(hidden));
}

void MainWindow::applyVisibilityFilter() {
  const core::PointCloud* cloud = shownCloud();
  const bool classes = !m_hiddenClasses.empty() && m_analysis && cloud != nullptr &&
                       cloud->size() == m_analysis->run->grid().pointCount();
  std::vector<std::pair<const core::PointField*, const std::vector<std::int64_t>*>> categories;
  if (cloud != nullptr) {
    for (const auto& [field, values] : m_hiddenCategories) {
      if (const core::PointField* found = cloud->findField(field);
          found != nullptr && !values.empty()) {
        categories.emplace_back(found, &values);
      }
    }
  }
  if (!classes && categories.empty()) {
    m_view->scene().setPointMask(nullptr);
    return;
  }
  auto visible = std::make_shared<std::vector<std::uint8_t>>(cloud->size(), 1);
  if (classes) {
    // Per voxel first (a class is a voxel's), then per point through the voxel index.
    const std::vector<std::uint8_t>& labels = m_analysis->classes().label;
    std::vector<std::uint8_t> voxelShown(labels.size());
    for (std::size_t v = 0; v < labels.size(); ++v) {
      voxelShown[v] = contains(m_hiddenClasses, labels[v]) ? 0 : 1;
    }
    const std::vector<std::uint32_t>& pointVoxel = m_analysis->run->grid().pointVoxel();
    for (std::size_t p = 0; p < pointVoxel.size(); ++p) {
      (*visible)[p] = voxelShown[pointVoxel[p]];
    }
  }
  for (const auto& [field, values] : categories) {
    core::forEachValue(*field, [&, values = values](std::size_t p, double value) {
      if (contains(*values, static_cast<std::int64_t>(value))) {
        (*visible)[p] = 0;
      }
    });
  }
  m_view->scene().setPointMask(std::move(visible));
}

}  // namespace lidarscope::ui
