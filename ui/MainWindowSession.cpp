// MainWindow: what it remembers between runs (settings, recent files, the last cloud).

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

bool MainWindow::restoreLastSession() {
  QSettings settings;
  const QStringList recent = settings.value("recentFiles").toStringList();
  if (recent.isEmpty() || !QFileInfo::exists(recent.front())) {
    return false;
  }
  m_restoreColorBy = settings.value("view/colorBy").toString();
  return openFile(recent.front());
}

void MainWindow::rememberRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  settings.setValue("recentFiles", QVariant(recent.mid(0, 10)));
  refreshRecentMenu();
}

void MainWindow::refreshRecentMenu() {
  if (m_recentMenu == nullptr) {
    return;
  }
  m_recentMenu->clear();
  for (const QString& path : QSettings().value("recentFiles").toStringList()) {
    m_recentMenu->addAction(path, this, [this, path]() { openFile(path); });
  }
  m_recentMenu->setEnabled(!m_recentMenu->isEmpty());
}

void MainWindow::loadSettings() {
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  // A layout saved with another set of docks is dropped, not half applied (a new dock would be
  // placed beside tabs the old state has split).
  restoreState(settings.value("window/state").toByteArray(), kLayoutVersion);
  core::AnalysisSettings analysis = m_parameters->analysisSettings();
  analysis.voxelSize = settings.value("analysis/voxel", analysis.voxelSize).toDouble();
  analysis.supportRadius = settings.value("analysis/radius", analysis.supportRadius).toDouble();
  analysis.minSupportPoints =
      settings.value("analysis/minSupport", analysis.minSupportPoints).toInt();
  try {
    analysis.validate();
    m_parameters->setAnalysisSettings(analysis);
  } catch (const std::exception&) {
    m_parameters->resetToDefaults();  // a stored bad value must not lock the user out
  }
  m_pointSize->setValue(settings.value("view/pointSize", 2.0).toDouble());
  if (const QVariantList legend = settings.value("view/legendPosition").toList();
      legend.size() == 2) {
    m_view->scene().setLegendPosition(legend[0].toDouble(), legend[1].toDouble());
  }
  // The classifier choice too: a radius the model does not fit comes back with the thresholds
  // that were chosen for it.
  ClassifierSettings classifier = m_parameters->classifierSettings();
  classifier.useModel = settings.value("classifier/useModel", classifier.useModel).toBool();
  classifier.usePriors = settings.value("classifier/usePriors", classifier.usePriors).toBool();
  classifier.thresholds.linearThreshold =
      settings.value("classifier/linear", classifier.thresholds.linearThreshold).toDouble();
  classifier.thresholds.surfaceThreshold =
      settings.value("classifier/surface", classifier.thresholds.surfaceThreshold).toDouble();
  try {
    classifier.thresholds.validate();
    m_parameters->setClassifierSettings(classifier);
  } catch (const std::exception&) {
    // A stored bad threshold: the defaults stay.
  }
}

void MainWindow::saveSettings() const {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState(kLayoutVersion));
  const core::AnalysisSettings analysis = m_parameters->analysisSettings();
  settings.setValue("analysis/voxel", analysis.voxelSize);
  settings.setValue("analysis/radius", analysis.supportRadius);
  settings.setValue("analysis/minSupport", analysis.minSupportPoints);
  settings.setValue("view/pointSize", m_pointSize->value());
  const ClassifierSettings classifier = m_parameters->classifierSettings();
  settings.setValue("classifier/useModel", classifier.useModel);
  settings.setValue("classifier/usePriors", classifier.usePriors);
  settings.setValue("classifier/linear", classifier.thresholds.linearThreshold);
  settings.setValue("classifier/surface", classifier.thresholds.surfaceThreshold);
  settings.setValue("view/colorBy", m_colorBy->currentText());
  const std::array<double, 2> legend = m_view->scene().legendPosition();
  settings.setValue("view/legendPosition", QVariantList{legend[0], legend[1]});
}

}  // namespace lidarscope::ui
