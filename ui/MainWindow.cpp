// MainWindow: construction, the task status, loading a cloud, computing, colouring, inspecting.
// Its docks and menus, export and remembered session are in MainWindowDocks, MainWindowExport
// and MainWindowSession; the analysis views in MainWindowAnalysis.

#include "ui/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileSystemModel>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTime>
#include <QTimer>
#include <QToolBar>
#include <QTreeView>
#include <QUndoStack>
#include <QVBoxLayout>
#include <utility>

#include "core/common/ParsePoint.h"
#include "core/common/Resources.h"
#include "core/io/CloudIo.h"
#include "core/io/LasClasses.h"
#include "ui/CloudView.h"
#include "ui/Descriptions.h"
#include "ui/EllipsoidControls.h"
#include "ui/FramePlayback.h"
#include "ui/FramesPanel.h"
#include "ui/HierarchyBuilder.h"
#include "ui/ObjectsPanel.h"
#include "ui/ParameterChange.h"
#include "ui/ParametersPanel.h"
#include "ui/PlaybackController.h"
#include "ui/PlaybackPanel.h"
#include "ui/TaskRunner.h"
#include "ui/plots/PlotsPanel.h"
#include "ui/render/PointColoring.h"

namespace lidarscope::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("LidarScope"));
  setAcceptDrops(true);
  m_view = new CloudView(this);
  setCentralWidget(m_view);
  m_tasks = new TaskRunner(this);
  m_hierarchyBuilder = new HierarchyBuilder(this);
  m_undo = new QUndoStack(this);
  buildDocks();
  buildMenus();

  m_progress = new QProgressBar;
  m_progress->setRange(0, 1000);
  m_progress->setMaximumWidth(220);
  // Always laid out, enabled while a task runs: showing them would resize (and redraw) the view.
  m_progress->setEnabled(false);
  m_progress->setTextVisible(false);
  m_cancel = new QPushButton(tr("Cancel"));
  m_cancel->setEnabled(false);
  m_status = new QLabel(tr("Open a cloud: File > Open, drag and drop, or a sample on the left"));
  statusBar()->addWidget(m_status, 1);
  m_detailStatus = new QLabel;
  statusBar()->addPermanentWidget(m_detailStatus);
  statusBar()->addPermanentWidget(m_progress);
  statusBar()->addPermanentWidget(m_cancel);
  connect(m_cancel, &QPushButton::clicked, m_tasks, &TaskRunner::cancel);
  connect(m_tasks, &TaskRunner::started, this, [this](const QString& label) {
    say(label + QStringLiteral("..."));
    m_progress->setValue(0);
    m_progress->setEnabled(true);
    m_progress->setTextVisible(true);
    m_cancel->setEnabled(true);
    m_parameters->setBusy(true);
  });
  connect(m_tasks, &TaskRunner::progress, this, [this](double fraction, const QString& stage) {
    m_progress->setValue(static_cast<int>(fraction * 1000));
    m_progress->setFormat(stage + QStringLiteral(" %p%"));
  });
  connect(m_tasks, &TaskRunner::finished, this, [this](const QString& label, double seconds) {
    say(tr("%1: done in %2 s").arg(label).arg(seconds, 0, 'f', 2));
  });
  connect(m_tasks, &TaskRunner::cancelled, this, [this](const QString& label) {
    say(tr("%1: cancelled; the previous result is kept").arg(label));
  });
  connect(m_tasks, &TaskRunner::failed, this, [this](const QString& label, const QString& message) {
    say(tr("%1 failed").arg(label));
    showError(label, message);
  });
  connect(m_tasks, &TaskRunner::idle, this, [this]() {
    m_progress->setValue(0);
    m_progress->setEnabled(false);
    m_progress->setTextVisible(false);
    m_cancel->setEnabled(false);
    m_parameters->setBusy(false);
  });
  // A new result replaces what the view shows: the playback gives the view back first.
  connect(m_tasks, &TaskRunner::workDone, this, [this]() { stopPlayback(); });
  connect(m_parameters, &ParametersPanel::computeRequested, this, [this]() { compute(); });
  connect(m_parameters, &ParametersPanel::classifierChanged, this, &MainWindow::reclassifyNow);
  // A message about the old parameters (a model that did not fit) would be stale now.
  connect(m_parameters, &ParametersPanel::parametersReset, this,
          [this]() { say(tr("Parameters reset to their defaults")); });
  connect(m_view, &CloudView::pointPicked, this, &MainWindow::inspectPoint);
  connect(m_view, &CloudView::legendEntryClicked, this, &MainWindow::toggleLegendEntry);
  connect(m_view, &CloudView::contextMenuRequested, this,
          [this](std::optional<std::size_t> point, const QPoint& where) {
            QMenu* menu = viewMenuFor(point);
            menu->exec(where);
            menu->deleteLater();
          });

  try {
    m_model = core::ClassifierModel::load(core::defaultModelPath());
    m_parameters->setModel(m_model->kind(), tr("bundled"));
  } catch (const std::exception& error) {
    m_modelError = QString::fromUtf8(error.what());
  }
  m_defaultLayout = saveState();
  resize(defaultSize());
  const bool restored = QSettings().contains("window/state");
  loadSettings();  // the last session's size and docks, when there was one
  // Each finished edit of the panel (and Reset to defaults) is one step of Edit > Undo.
  m_parametersShown = m_parameters->state();
  const auto recordEdit = [this]() {
    const ParametersPanel::State now = m_parameters->state();
    if (now != m_parametersShown) {
      m_undo->push(new ParameterChange(m_parameters, m_parametersShown, now, &m_parametersShown));
      m_parametersShown = now;
    }
  };
  connect(m_parameters, &ParametersPanel::edited, this, recordEdit);
  connect(m_parameters, &ParametersPanel::parametersReset, this, recordEdit);
  if (!restored) {
    // Once the window is laid out: dock sizes before that are not kept.
    QTimer::singleShot(0, this, &MainWindow::applyDefaultDockSizes);
  }
}

void MainWindow::applyDefaultDockSizes() {
  auto* parameters = findChild<QDockWidget*>(QStringLiteral("parameters"));
  auto* inspector = findChild<QDockWidget*>(QStringLiteral("inspector"));
  if (parameters == nullptr || inspector == nullptr) {
    return;
  }
  // The panel's size plus the dock's title bar and frames around the scroll area.
  const QSize frame = parameters->size() - parameters->widget()->size() + QSize(24, 12);
  const QWidget* panel = static_cast<QScrollArea*>(parameters->widget())->widget();
  const QSize wanted = panel->sizeHint().expandedTo(panel->minimumSizeHint()) + frame;
  // Sizes beyond the room are scaled down together: ask the inspector for little, it gets the rest.
  resizeDocks({parameters, inspector}, {wanted.height(), 1}, Qt::Vertical);
  resizeDocks({parameters}, {wanted.width()}, Qt::Horizontal);
  // On the left, the colour scale as tall as its panel asks, the data browser the rest.
  auto* browser = findChild<QDockWidget*>(QStringLiteral("data"));
  auto* colorScale = findChild<QDockWidget*>(QStringLiteral("colorScale"));
  if (browser != nullptr && colorScale != nullptr) {
    const QWidget* scale = static_cast<QScrollArea*>(colorScale->widget())->widget();
    const int column = colorScale->height() + browser->height();
    const int wantedScale = std::min(scale->sizeHint().height() + frame.height(), column / 2);
    resizeDocks({colorScale, browser}, {wantedScale, column - wantedScale}, Qt::Vertical);
    // As narrow as the colour scale's rows allow: the view keeps the width.
    resizeDocks({browser}, {scale->minimumSizeHint().width() + frame.width()}, Qt::Horizontal);
  }
}

QSize MainWindow::defaultSize() const {
  // Within the screen: on 1280 x 800 the status bar stays in view.
  const QSize available =
      screen() != nullptr ? screen()->availableGeometry().size() : QSize(1400, 900);
  return QSize(1400, 900).boundedTo(available);
}

void MainWindow::resetLayout() {
  restoreState(m_defaultLayout);
  m_view->scene().setLegendPosition(CloudScene::kLegendHome[0], CloudScene::kLegendHome[1]);
  m_view->refresh();
  resize(defaultSize());
  QTimer::singleShot(0, this, &MainWindow::applyDefaultDockSizes);
}

// The worker reads the model and the loaded cloud: stop it before they go.
MainWindow::~MainWindow() { m_tasks->cancelAndWait(); }

bool MainWindow::openFile(const QString& path, bool keepCamera) {
  const std::string file = path.toStdString();
  // The first colouring is computed on the worker too: it reads every point.
  const std::string wanted =
      (m_restoreColorBy.isEmpty() ? m_colorBy->currentText() : m_restoreColorBy).toStdString();
  return m_tasks->start(
      tr("Loading %1").arg(QFileInfo(path).fileName()),
      [this, file, wanted, palette = m_palette, keepCamera](core::TaskContext& task) {
        auto loaded = std::make_shared<LoadedCloud>(loadCloud(file, task));
        const std::string by =
            loaded->cloud->findField(wanted) != nullptr ? wanted : std::string("elevation");
        auto colors = std::make_shared<std::pair<std::string, PointColors>>(
            by, colorPoints(*loaded->cloud, by, ColorScale{std::nullopt, palette},
                            categoryNamer(loaded.get(), by), categoryColorer(loaded.get(), by)));
        return TaskRunner::Apply([this, loaded, colors, keepCamera]() {
          stopFramePlayback();  // the sequence of another cloud
          m_precomputedColors = colors;
          if (!keepCamera) {
            m_hiddenCategories.clear();  // another cloud's labels
            m_colorRanges.clear();
          }
          showLoaded(std::move(*loaded), keepCamera);
          const FrameFiles frames = framesBeside(m_loaded->path);
          m_framesPanel->setFolder(frames.paths.size(),
                                   QFileInfo(QString::fromStdString(m_loaded->path)).suffix());
          rememberRecent(QString::fromStdString(m_loaded->path));
          recolor(std::exchange(m_restoreColorBy, QString()));
        });
      });
}

void MainWindow::showLoaded(LoadedCloud loaded, bool keepCamera) {
  m_loaded = std::move(loaded);
  m_scaledCloud.reset();
  m_scaleProbe.reset();
  m_analysis.reset();
  m_hierarchy.reset();
  m_hierarchyBuilder->cancel();
  m_indexing = nullptr;
  showCloud(m_loaded->cloud, keepCamera);
  indexForView();
  m_info->setText(QString::fromStdString(describeCloud(*m_loaded)));
  m_inspector->setText(tr("Click a point to inspect it"));
  m_lastPick.reset();
  // Every view of the last cloud goes with it: its box, ellipsoids, sphere and plots.
  m_view->scene().setBox(std::nullopt);
  m_view->scene().setEllipsoids({});
  m_view->scene().setSupportSphere(std::nullopt);
  m_ellipsoidBase.reset();
  m_ellipsoidSource = EllipsoidSource::None;
  // The objects and map were the last cloud's; the map follows the next Compute if shown.
  m_objects.reset();
  m_obstacleMap.reset();
  m_objectsShown = false;
  m_view->scene().objects().set({});
  m_view->scene().obstacles().clear();
  m_objectsPanel->clearObjects(tr("Compute the classes, then Find objects."));
  m_objectsPanel->showMapCounts(nullptr);
  m_plots->clear();
  m_plotsDock->hide();
  showInFileTree(QString::fromStdString(m_loaded->path));
  setWindowTitle(
      tr("LidarScope - %1").arg(QFileInfo(QString::fromStdString(m_loaded->path)).fileName()));
}

void MainWindow::showInFileTree(const QString& path) {
  // The tree shows the cloud's folder with the cloud selected: the dataset's other files (blocks,
  // frames) are one click away. Not the folder above: the model watches the folders it shows and
  // refreshes on the GUI thread whenever one changes, and a busy parent such as /tmp would stall
  // the event loop while a job runs.
  const QFileInfo file(path);
  const QString folder = file.absolutePath();
  m_fileModel->setRootPath(folder);
  m_files->setRootIndex(m_fileModel->index(folder));
  const QModelIndex cloud = m_fileModel->index(file.absoluteFilePath());
  m_files->setCurrentIndex(cloud);
  m_files->scrollTo(cloud);
}

bool MainWindow::loadModelFile(const QString& path) {
  try {
    core::ClassifierModel model = core::ClassifierModel::load(path.toStdString());
    if (!model.scaleSelection().empty()) {
      showError(tr("Model"), tr("%1 classifies points at %2 scales; the window classifies voxels. "
                                "Use lidarscope-cli classify or eval with it.")
                                 .arg(QFileInfo(path).fileName(),
                                      QString::fromStdString(model.scaleSelection())));
      return false;
    }
    m_model = std::move(model);
    m_modelError.clear();
    const bool bundled = path.toStdString() == core::defaultModelPath() ||
                         path.toStdString() == core::mixturesModelPath();
    m_parameters->setModel(m_model->kind(), bundled ? tr("bundled") : QFileInfo(path).fileName());
    adoptForestSettings();
    say(tr("Classifier model %1 loaded (%2)")
            .arg(QFileInfo(path).fileName(), QString::fromStdString(m_model->describe())));
    if (m_analysis && m_loaded) {
      compute();  // the shown classes are the new model's
    }
    return true;
  } catch (const std::exception& error) {
    showError(tr("Model"), QString::fromUtf8(error.what()));
    return false;
  }
}

const core::MixtureModel* MainWindow::streamingMixtures(const QString& what) {
  if (m_model && m_model->mixtures() != nullptr) {
    return m_model->mixtures();
  }
  if (!m_bundledMixtures) {
    try {
      m_bundledMixtures = core::MixtureModel::load(core::mixturesModelPath());
    } catch (const std::exception& error) {
      showError(what, tr("Playing classifies with mixtures, and the bundled ones could not be "
                         "loaded (%1).")
                          .arg(QString::fromUtf8(error.what())));
      return nullptr;
    }
  }
  return &*m_bundledMixtures;
}

QString MainWindow::streamingNote() const {
  if (m_model && m_model->mixtures() != nullptr) {
    return {};
  }
  return tr(", with the bundled mixtures (the %1 needs the whole cloud at each of its radii)")
      .arg(m_model ? QString::fromStdString(m_model->describe()) : tr("model"));
}

bool MainWindow::compute() {
  if (!m_loaded) {
    showError(tr("Compute"), tr("Open a cloud first."));
    return false;
  }
  pauseFramePlayback();  // computes the frame shown, which the next frame would replace
  const core::AnalysisSettings settings = m_parameters->analysisSettings();
  ClassifierSettings classifier = m_parameters->classifierSettings();
  if (classifier.useModel && !m_model) {
    showError(
        tr("Compute"),
        tr("The bundled model could not be loaded (%1); use the thresholds.").arg(m_modelError));
    return false;
  }
  // A model fits only the settings it was trained with, but the features are computed whatever
  // the settings (tuning the radius is what the tool is for): the user chooses what classifies.
  QString note;
  if (classifier.useModel) {
    if (const auto differences = m_model->mismatches(settings); !differences.empty()) {
      const QString why = QString::fromStdString(differences.front());
      switch (chooseForMismatchedModel(why)) {
        case MismatchChoice::Thresholds:
          m_parameters->thresholdsChoice()->setChecked(true);
          classifier = m_parameters->classifierSettings();
          note = tr("classified by the thresholds: the model does not fit (%1)").arg(why);
          break;
        case MismatchChoice::ModelAnyway:
          note =
              tr("the model was trained at other settings (%1): its classes may be wrong").arg(why);
          break;
        case MismatchChoice::LoadModel:
          return loadModelFromDialog() && compute();
        case MismatchChoice::Cancel:
          say(tr("Compute: cancelled (%1)").arg(why));
          return false;
      }
    }
  }
  const LoadedCloud loaded = *m_loaded;
  const core::ClassifierModel* model = m_model ? &*m_model : nullptr;
  // The worker shares the current run (and so its grid) but never modifies it.
  Analysis previous;
  if (m_analysis) {
    previous.run = m_analysis->run;
  }
  QString label = m_analysis && canReuseGrid(previous, settings)
                      ? tr("Support, features and classes")
                      : tr("Features and classes");
  if (!note.isEmpty()) {
    label += QStringLiteral(" (") + note + QStringLiteral(")");
  }
  return m_tasks->start(label, [this, loaded, settings, classifier, model,
                                previous](core::TaskContext& task) {
    auto result =
        std::make_shared<Analysis>(analyse(loaded, settings, classifier, model, task, &previous));
    return TaskRunner::Apply([this, result, path = loaded.path]() {
      if (!m_loaded || m_loaded->path != path) {
        return;  // another cloud was opened meanwhile
      }
      m_analysis = std::move(*result);
      ++m_featureRuns;
      objectsOutdated();
      const QString classes = QString::fromStdString(m_analysis->cloud->resultName("class"));
      recolor(m_colorBy->currentText() == "elevation" ? classes : QString());
    });
  });
}

void MainWindow::reclassifyNow() {
  if (!m_analysis || m_tasks->busy()) {
    return;
  }
  try {
    reclassify(*m_analysis, m_parameters->classifierSettings(), m_model ? &*m_model : nullptr);
    objectsOutdated();
    recolor();
  } catch (const std::exception& error) {
    showError(tr("Classifier"), QString::fromUtf8(error.what()));
  }
}

const core::PointCloud* MainWindow::shownCloud() const {
  if (m_analysis) {
    return m_analysis->cloud.get();
  }
  return m_loaded ? m_loaded->cloud.get() : nullptr;
}

std::shared_ptr<const core::PointCloud> MainWindow::sharedShownCloud() const {
  if (m_analysis) {
    return m_analysis->cloud;
  }
  return m_loaded ? m_loaded->cloud : nullptr;
}

void MainWindow::inspectPoint(std::optional<std::size_t> point) {
  if (!m_loaded || !point) {
    m_inspector->setText(tr("Click a point to inspect it"));
    m_view->scene().setBox(std::nullopt);
    m_view->scene().setSupportSphere(std::nullopt);
    m_view->refresh();
    return;
  }
  const Analysis* analysis = m_analysis ? &*m_analysis : nullptr;
  m_inspector->setText(
      QString::fromStdString(describePoint(*m_loaded, analysis, *point, m_lastPick)));
  m_lastPick = point;
  // The support cube after Compute; before, a 20 cm box marks the point.
  const Eigen::Vector3d local = m_loaded->cloud->localPoint(*point).cast<double>();
  const std::pair<Eigen::Vector3d, Eigen::Vector3d> mark{local.array() - 0.1, local.array() + 0.1};
  m_view->scene().setBox(analysis != nullptr ? supportCube(*analysis, *point) : mark);
  m_view->scene().setSupportSphere(std::nullopt);
  if (m_scaleProbe && m_scaledCloud.get() == shownCloud()) {
    inspectScale(*point);
  }
  // A point of an object selects it in the Objects dock (the camera stays).
  const std::uint32_t object =
      m_objects && *point < m_objects->pointObject.size() ? m_objects->pointObject[*point] : 0;
  m_view->scene().objects().highlight(object != 0 ? std::optional(object) : std::nullopt);
  m_objectsPanel->selectObject(object != 0 ? std::optional(object) : std::nullopt);
  m_view->refresh();
}

MainWindow::MismatchChoice MainWindow::chooseForMismatchedModel(const QString& why) {
  // Scripted runs and tests take the thresholds, and the status line says why.
  if (!qEnvironmentVariableIsEmpty("LIDARSCOPE_NO_DIALOGS")) {
    return MismatchChoice::Thresholds;
  }
  QMessageBox box(QMessageBox::Question, tr("Compute"),
                  tr("The classifier model was trained with other settings (%1). The features "
                     "are computed at yours; what should classify them?")
                      .arg(why),
                  QMessageBox::NoButton, this);
  QPushButton* thresholds = box.addButton(tr("The thresholds"), QMessageBox::AcceptRole);
  QPushButton* anyway = box.addButton(tr("The model anyway"), QMessageBox::DestructiveRole);
  QPushButton* load =
      box.addButton(tr("Load a model trained at these settings..."), QMessageBox::ActionRole);
  box.addButton(QMessageBox::Cancel);
  box.setDefaultButton(thresholds);
  box.exec();
  if (box.clickedButton() == thresholds) {
    return MismatchChoice::Thresholds;
  }
  if (box.clickedButton() == anyway) {
    return MismatchChoice::ModelAnyway;
  }
  if (box.clickedButton() == load) {
    return MismatchChoice::LoadModel;
  }
  return MismatchChoice::Cancel;
}

bool MainWindow::loadModelFromDialog() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("A model from lidarscope-cli train"), QString(),
                                   tr("Models (*.json);;All files (*)"));
  return !path.isEmpty() && loadModelFile(path);
}

void MainWindow::say(const QString& message) {
  m_status->setText(message);
  m_log->appendPlainText(QTime::currentTime().toString(QStringLiteral("HH:mm:ss  ")) + message);
}

QString MainWindow::logText() const { return m_log->toPlainText(); }

void MainWindow::showError(const QString& what, const QString& message) {
  say(what + QStringLiteral(": ") + message);
  // Tests and scripted runs set LIDARSCOPE_NO_DIALOGS: the status line carries the message.
  if (qEnvironmentVariableIsEmpty("LIDARSCOPE_NO_DIALOGS")) {
    QMessageBox::warning(this, what, message);
  }
}

QString MainWindow::infoText() const { return m_info->text(); }
QString MainWindow::inspectorText() const { return m_inspector->text(); }
QString MainWindow::statusText() const { return m_status->text(); }

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) {
    event->acceptProposedAction();
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile()) {
    openFile(urls.front().toLocalFile());
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  m_tasks->cancel();
  saveSettings();
  event->accept();
}

}  // namespace lidarscope::ui
