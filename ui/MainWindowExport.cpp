// MainWindow: exporting the shown cloud (with the Export dialog's choices) and screenshots.

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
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
#include "core/io/CloudExport.h"
#include "core/io/CloudIo.h"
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
    core::io::ExportOptions options;
    if (static_cast<std::size_t>(choices.fields.size()) != shown->fields().size()) {
      for (const QString& name : choices.fields) {
        options.fields.push_back(name.toStdString());
      }
    }
    if (choices.classesToLasClassification && m_analysis.has_value()) {
      options.classNames = m_analysis->classes().names;
    }
    const std::string file = path.toStdString();
    core::PointCloud edited;
    const core::PointCloud* cloud = shown;
    if (core::io::exportChangesCloud(file, *shown, options)) {
      edited = *shown;  // the shown cloud keeps its fields
      core::io::exportCloud(file, edited, options);
      cloud = &edited;
    } else {
      core::io::writeCloud(file, *shown);
    }
    say(tr("Exported %1 points to %2").arg(cloud->size()).arg(path));
  } catch (const std::exception& error) {
    showError(tr("Export"), QString::fromUtf8(error.what()));
  }
}

void MainWindow::saveScreenshot(const QString& path, int width, int height, bool transparent) {
  try {
    m_view->saveScreenshot(path.toStdString(), width, height, transparent);
    say(tr("Saved %1 (%2 x %3)").arg(path).arg(width).arg(height));
  } catch (const std::exception& error) {
    showError(tr("Screenshot"), QString::fromUtf8(error.what()));
  }
}

QString MainWindow::suggestedExportPath() const {
  if (!m_loaded) {
    return {};
  }
  // Beside the loaded file, named after it, in its own format when that keeps every field.
  const QFileInfo loaded(QString::fromStdString(m_loaded->path));
  const QString suffix = loaded.suffix().toLower();
  const bool keepsFields = QStringList{"ply", "pcd", "las", "laz"}.contains(suffix);
  return loaded.dir().filePath(loaded.completeBaseName() + QStringLiteral("_lidarscope.") +
                               (keepsFields ? suffix : QStringLiteral("ply")));
}

void MainWindow::exportFromDialog(const QString& suggested) {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export the cloud with its fields"), suggested,
      tr("PLY (*.ply);;PCD (*.pcd);;LAS (*.las);;LAZ (*.laz);;Text (*.xyz)"));
  const core::PointCloud* cloud = shownCloud();
  if (path.isEmpty() || cloud == nullptr) {
    if (!path.isEmpty()) {
      exportCloud(path);  // says there is nothing to export
    }
    return;
  }
  QStringList fields;
  for (const auto& field : cloud->fields()) {
    fields << QString::fromStdString(field.name());
  }
  const bool las = path.endsWith(QStringLiteral(".las"), Qt::CaseInsensitive) ||
                   path.endsWith(QStringLiteral(".laz"), Qt::CaseInsensitive);
  ExportDialog dialog(fields, las, m_analysis.has_value() && !m_analysis->classes().names.empty(),
                      this);
  if (dialog.exec() == QDialog::Accepted) {
    exportCloud(path, dialog.choices());
  }
}

}  // namespace lidarscope::ui
