// MainWindow: exporting the shown cloud (with the Export dialog's choices) and screenshots.

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileSystemModel>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QTreeView>
#include <QVBoxLayout>
#include <utility>

#include "core/common/ParsePoint.h"
#include "core/common/Resources.h"
#include "core/io/CloudIo.h"
#include "core/io/LasClasses.h"
#include "ui/CloudView.h"
#include "ui/Descriptions.h"
#include "ui/EllipsoidControls.h"
#include "ui/ExportDialog.h"
#include "ui/MainWindow.h"
#include "ui/ParametersPanel.h"
#include "ui/PlaybackController.h"
#include "ui/PlaybackPanel.h"
#include "ui/TaskRunner.h"
#include "ui/plots/PlotsPanel.h"
#include "ui/render/PointColoring.h"

namespace lidarscope::ui {

void MainWindow::exportCloud(const QString& path) {
  ExportChoices everything;
  if (const core::PointCloud* cloud = shownCloud()) {
    for (const auto& field : cloud->fields()) {
      everything.fields << QString::fromStdString(field.name());
    }
  }
  exportCloud(path, everything);
}

void MainWindow::exportCloud(const QString& path, const ExportChoices& choices) {
  const core::PointCloud* shown = shownCloud();
  if (shown == nullptr) {
    showError(tr("Export"), tr("Nothing to export: open a cloud first."));
    return;
  }
  try {
    const bool las = path.endsWith(QStringLiteral(".las"), Qt::CaseInsensitive) ||
                     path.endsWith(QStringLiteral(".laz"), Qt::CaseInsensitive);
    const bool mapClasses = las && choices.classesToLasClassification && m_analysis.has_value() &&
                            !m_analysis->classes.names.empty();
    const bool allFields =
        static_cast<std::size_t>(choices.fields.size()) == shown->fields().size();
    const core::PointCloud* cloud = shown;
    core::PointCloud edited;
    if (mapClasses || !allFields) {
      edited = *shown;
      if (mapClasses) {
        core::io::classesToClassification(edited, m_analysis->classes.names,
                                          core::io::LasClassMap::defaults());
      }
      std::vector<std::string> keep;
      for (const QString& name : choices.fields) {
        keep.push_back(name.toStdString());
      }
      if (mapClasses) {
        keep.push_back("classification");  // the field the classes were just mapped into
      }
      edited.keepOnlyFields(keep);
      cloud = &edited;
    }
    core::io::writeCloud(path.toStdString(), *cloud);
    m_status->setText(tr("Exported %1 points to %2").arg(cloud->size()).arg(path));
  } catch (const std::exception& error) {
    showError(tr("Export"), QString::fromUtf8(error.what()));
  }
}

void MainWindow::saveScreenshot(const QString& path, int width, int height) {
  try {
    m_view->saveScreenshot(path.toStdString(), width, height);
    m_status->setText(tr("Saved %1 (%2 x %3)").arg(path).arg(width).arg(height));
  } catch (const std::exception& error) {
    showError(tr("Screenshot"), QString::fromUtf8(error.what()));
  }
}

}  // namespace lidarscope::ui
