// MainWindow: its docks (data, parameters, inspector, playback, plots), toolbar and menus.

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileSystemModel>
#include <QGridLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QTreeView>
#include <QUndoStack>
#include <QVBoxLayout>
#include <utility>

#include "core/common/ParsePoint.h"
#include "core/common/Resources.h"
#include "core/io/CloudIo.h"
#include "core/io/LasClasses.h"
#include "ui/CloudView.h"
#include "ui/ColorScalePanel.h"
#include "ui/Descriptions.h"
#include "ui/EllipsoidControls.h"
#include "ui/ExportDialog.h"
#include "ui/FramesPanel.h"
#include "ui/MainWindow.h"
#include "ui/ObjectsPanel.h"
#include "ui/ParametersPanel.h"
#include "ui/PlaybackController.h"
#include "ui/PlaybackPanel.h"
#include "ui/ScreenshotDialog.h"
#include "ui/TaskRunner.h"
#include "ui/plots/PlotsPanel.h"
#include "ui/render/PointColoring.h"

namespace lidarscope::ui {

namespace {
const QStringList kCloudPatterns = {"*.pcd", "*.ply", "*.las", "*.laz", "*.xyz",
                                    "*.txt", "*.asc", "*.csv", "*.pts", "*.xyz_label_conf",
                                    "*.bin"};

QString samplesDir() { return QString::fromStdString(core::samplePath("")); }

/// A dock whose panel scrolls when the space left to it is short: a panel's minimum size never
/// grows the window nor pushes the docks beside it over one another.
QDockWidget* scrollingDock(const QString& title, const QString& name, QWidget* panel,
                           QWidget* parent) {
  auto* scroll = new QScrollArea;
  scroll->setWidget(panel);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* dock = new QDockWidget(title, parent);
  dock->setObjectName(name);
  dock->setWidget(scroll);
  return dock;
}
}  // namespace

void MainWindow::buildDocks() {
  // Dataset browser: the bundled samples and a folder tree filtered to cloud files.
  m_samples = new QListWidget;
  QStringList samplePatterns = kCloudPatterns;
  samplePatterns.removeAll("*.csv");  // samples/ keeps label maps as CSV beside the clouds
  for (const QString& name : QDir(samplesDir()).entryList(samplePatterns, QDir::Files)) {
    m_samples->addItem(name);
  }
  connect(m_samples, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* item) { openFile(QDir(samplesDir()).filePath(item->text())); });
  auto* model = new QFileSystemModel(this);
  m_fileModel = model;
  model->setNameFilters(kCloudPatterns);
  model->setNameFilterDisables(false);
  model->setRootPath(QDir::homePath());
  m_files = new QTreeView;
  m_files->setModel(model);
  m_files->setRootIndex(model->index(QDir::currentPath()));
  for (int column = 1; column < model->columnCount(); ++column) {
    m_files->hideColumn(column);
  }
  m_files->header()->hide();
  connect(m_files, &QTreeView::activated, this, [this, model](const QModelIndex& index) {
    if (!model->isDir(index)) {
      openFile(model->filePath(index));
    }
  });
  auto* browser = new QWidget;
  auto* browserLayout = new QVBoxLayout(browser);
  browserLayout->addWidget(new QLabel(tr("Samples")));
  // A few bundled samples: their list needs a few rows, the folder tree and the frames the rest.
  m_samples->setMaximumHeight(m_samples->fontMetrics().height() * 4 + 8);
  browserLayout->addWidget(m_samples);
  browserLayout->addWidget(new QLabel(tr("Files")));
  browserLayout->addWidget(m_files, 3);
  // The folder's files as frames of a sequence: stepped or played beside the list they come from.
  m_framesPanel = new FramesPanel;
  browserLayout->addWidget(m_framesPanel);
  connect(m_framesPanel, &FramesPanel::playRequested, this,
          [this]() { startFramePlayback(m_framesPanel->frameRate()); });
  connect(m_framesPanel, &FramesPanel::pauseRequested, this, &MainWindow::pauseFramePlayback);
  connect(m_framesPanel, &FramesPanel::stepRequested, this, &MainWindow::stepFrame);
  m_info = new QLabel(tr("No cloud"));
  m_info->setWordWrap(true);
  m_info->setTextInteractionFlags(Qt::TextSelectableByMouse);
  browserLayout->addWidget(m_info);
  addDockWidget(Qt::LeftDockWidgetArea, scrollingDock(tr("Data"), "data", browser, this));

  m_parameters = new ParametersPanel;
  // Under the parameters, the class filter (the same actions as View > Show classes): a user
  // tuning the thresholds for wires hides the ground here.
  auto* parametersAndFilter = new QWidget;
  auto* stack = new QVBoxLayout(parametersAndFilter);
  stack->setContentsMargins(0, 0, 0, 0);
  stack->addWidget(m_parameters);
  auto* filter = new QGridLayout;
  filter->setContentsMargins(9, 0, 9, 6);
  filter->addWidget(new QLabel(tr("Show classes")), 0, 0, 1, 2);
  int slot = 0;
  for (QAction* action : classFilterActions()) {
    auto* button = new QToolButton;
    button->setDefaultAction(action);
    button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    button->setAutoRaise(true);
    filter->addWidget(button, 1 + slot / 2, slot % 2);
    ++slot;
  }
  filter->setColumnStretch(2, 1);
  stack->addLayout(filter);
  stack->addStretch(1);
  addDockWidget(Qt::RightDockWidgetArea,
                scrollingDock(tr("Parameters"), "parameters", parametersAndFilter, this));

  m_inspector = new QLabel(tr("Click a point to inspect it"));
  m_inspector->setWordWrap(true);
  m_inspector->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  m_inspector->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* inspectorDock = scrollingDock(tr("Inspector"), "inspector", m_inspector, this);
  addDockWidget(Qt::RightDockWidgetArea, inspectorDock);

  // Every message of the session with its time: the status line keeps only the last.
  m_log = new QPlainTextEdit;
  m_log->setReadOnly(true);
  m_log->setMaximumBlockCount(10000);
  m_log->setObjectName("log");
  auto* logDock = new QDockWidget(tr("Log"), this);
  logDock->setObjectName("logDock");
  logDock->setWidget(m_log);
  tabifyDockWidget(inspectorDock, logDock);
  // Under the data browser, whose file list has room to give: the histogram needs some height.
  m_colorScalePanel = new ColorScalePanel;
  addDockWidget(Qt::LeftDockWidgetArea,
                scrollingDock(tr("Colour scale"), "colorScale", m_colorScalePanel, this));
  connectColorScale();

  m_plots = new PlotsPanel;
  m_plotsDock = scrollingDock(tr("Plots"), "plots", m_plots, this);
  addDockWidget(Qt::BottomDockWidgetArea, m_plotsDock);
  m_plotsDock->hide();  // until there is something to plot
  connect(m_plots, &PlotsPanel::failed, this, &MainWindow::showError);

  m_playbackPanel = new PlaybackPanel;
  m_playbackDock = scrollingDock(tr("Playback"), "playback", m_playbackPanel, this);
  // A tab beside the inspector: showing it leaves the parameters their room.
  tabifyDockWidget(inspectorDock, m_playbackDock);
  m_playbackDock->hide();
  // The objects' table below the view, where its columns have the width; shown once used.
  m_objectsPanel = new ObjectsPanel;
  m_objectsDock = scrollingDock(tr("Objects"), "objects", m_objectsPanel, this);
  addDockWidget(Qt::BottomDockWidgetArea, m_objectsDock);
  m_objectsDock->hide();
  connectObjectsPanel();
  inspectorDock->raise();
  connect(m_playbackPanel, &PlaybackPanel::stopRequested, this, &MainWindow::stopPlayback);
  connect(m_playbackPanel, &PlaybackPanel::startRequested, this, [this]() {
    startPlayback(m_playbackPanel->rate(), m_playbackPanel->method(),
                  m_playbackPanel->adaptiveChunks());
  });

  auto* ellipsoidBar = addToolBar(tr("Ellipsoids"));
  ellipsoidBar->setObjectName("ellipsoids");
  m_ellipsoidControls = new EllipsoidControls;
  ellipsoidBar->addWidget(m_ellipsoidControls);
  connect(m_ellipsoidControls, &EllipsoidControls::rebuildRequested, this,
          [this]() { showEllipsoids(m_ellipsoidControls->request()); });
  connect(m_ellipsoidControls, &EllipsoidControls::restyleRequested, this,
          &MainWindow::restyleEllipsoids);

  auto* toolbar = addToolBar(tr("View"));
  toolbar->setObjectName("view");
  toolbar->addWidget(new QLabel(tr(" Colour by ")));
  m_colorBy = new QComboBox;
  m_colorBy->setMinimumContentsLength(16);
  m_colorBy->addItem("elevation");
  connect(m_colorBy, &QComboBox::currentTextChanged, this, [this]() { recolor(); });
  toolbar->addWidget(m_colorBy);
  toolbar->addWidget(new QLabel(tr(" Point size ")));
  m_pointSize = new QDoubleSpinBox;
  m_pointSize->setRange(1.0, 12.0);
  m_pointSize->setValue(2.0);
  connect(m_pointSize, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double size) {
    m_view->scene().setPointSize(static_cast<float>(size));
    m_view->refresh();
  });
  toolbar->addWidget(m_pointSize);
  toolbar->addSeparator();
  const auto camera = [this, toolbar](const QString& name, CameraPreset preset) {
    toolbar->addAction(name, this, [this, preset]() {
      m_view->scene().setCamera(preset);
      m_view->refresh();
    });
  };
  camera(tr("Top"), CameraPreset::Top);
  camera(tr("Side"), CameraPreset::Side);
  camera(tr("Iso"), CameraPreset::Iso);
  QAction* edl = toolbar->addAction(tr("Eye-dome lighting"));
  edl->setCheckable(true);
  connect(edl, &QAction::toggled, this, [this](bool on) {
    m_view->scene().setEyeDomeLighting(on);
    m_view->refresh();
  });
}

void MainWindow::showBelowView(QDockWidget* dock) {
  if (dock->isVisible()) {
    return;
  }
  dock->show();
  // After the dock's first layout, or the main window keeps its old split.
  QTimer::singleShot(0, this,
                     [this, dock]() { resizeDocks({dock}, {height() * 2 / 5}, Qt::Vertical); });
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(
      tr("&Open..."), this,
      [this]() {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open a point cloud"), QString(),
            tr("Point clouds (%1);;All files (*)").arg(kCloudPatterns.join(' ')));
        if (!path.isEmpty()) {
          openFile(path);
        }
      },
      QKeySequence::Open);
  m_recentMenu = file->addMenu(tr("Open &recent"));
  // A folder of frames is browsed one file at a time, or the playing sequence stepped.
  QAction* next = file->addAction(
      tr("&Next file in folder"), this, [this]() { stepFrame(1); }, QKeySequence(Qt::Key_PageDown));
  next->setObjectName("nextFile");
  QAction* previous = file->addAction(
      tr("&Previous file in folder"), this, [this]() { stepFrame(-1); },
      QKeySequence(Qt::Key_PageUp));
  previous->setObjectName("previousFile");
  file->addAction(tr("Load classifier &model..."), this, [this]() { loadModelFromDialog(); });
  QMenu* bundled = file->addMenu(tr("&Bundled classifier"));
  bundled
      ->addAction(tr("&Random forest (the default: the more accurate)"), this,
                  [this]() { loadModelFile(QString::fromStdString(core::defaultModelPath())); })
      ->setObjectName("bundledForest");
  bundled
      ->addAction(tr("&Gaussian mixtures (one radius: the faster)"), this,
                  [this]() { loadModelFile(QString::fromStdString(core::mixturesModelPath())); })
      ->setObjectName("bundledMixtures");
  file->addSeparator();
  file->addAction(
      tr("&Export cloud..."), this, [this]() { exportFromDialog(suggestedExportPath()); },
      QKeySequence(Qt::CTRL | Qt::Key_E));
  file->addAction(tr("Save &screenshot..."), this, [this]() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Screenshot"), QStringLiteral("lidarscope.png"), tr("PNG (*.png)"));
    if (path.isEmpty()) {
      return;
    }
    const qreal ratio = m_view->devicePixelRatioF();
    ScreenshotDialog dialog(QSize(static_cast<int>(m_view->width() * ratio),
                                  static_cast<int>(m_view->height() * ratio)),
                            this);
    if (dialog.exec() == QDialog::Accepted) {
      saveScreenshot(path, dialog.imageSize().width(), dialog.imageSize().height(),
                     dialog.transparent());
    }
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = m_undo->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = m_undo->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  QMenu* docks = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* dock : findChildren<QDockWidget*>()) {
    docks->addAction(dock->toggleViewAction());
  }
  docks->addAction(tr("&Reset layout"), this, &MainWindow::resetLayout);
  docks
      ->addAction(
          tr("&Zoom to fit"), this,
          [this]() {
            m_view->scene().zoomToFit();
            m_view->refresh();
          },
          QKeySequence(Qt::Key_Home))
      ->setObjectName("zoomToFit");  // the view's right-click menu offers the same action
  QAction* legend = docks->addAction(tr("&Legend"));
  legend->setObjectName("legend");
  legend->setCheckable(true);
  legend->setChecked(QSettings().value("view/legend", true).toBool());
  m_view->scene().setLegendVisible(legend->isChecked());
  connect(legend, &QAction::toggled, this, [this](bool shown) {
    m_view->scene().setLegendVisible(shown);
    QSettings().setValue("view/legend", shown);
    m_view->refresh();
  });
  docks->addSeparator();
  buildPointBudgetMenu(docks);
  buildClassFilterMenu(docks);
  QMenu* analysis = menuBar()->addMenu(tr("&Analysis"));
  analysis->addAction(
      tr("&Compute features and classes"), this, [this]() { compute(); }, QKeySequence(Qt::Key_F5));
  analysis->addAction(
      tr("Select &scales per point (Mitra)..."), this,
      [this]() {
        // The sensor noise sets Mitra's radius more than anything else: ask, offering the last one.
        bool ok = false;
        const double noise =
            QInputDialog::getDouble(this, tr("Select scales"), tr("Sensor noise sigma_n (m)"),
                                    scaleNoise(), 0.0001, 10.0, 4, &ok);
        if (ok) {
          selectScales(noise);
        }
      },
      QKeySequence(Qt::Key_F6));
  analysis->addAction(tr("Score against &labels"), this, [this]() { scoreAgainstLabels(); });
  analysis->addAction(tr("&Train a classifier on the labels..."), this, [this]() {
    if (const auto request = askTrainRequest()) {
      trainFromLabels(*request);
    }
  });
  analysis->addAction(
      tr("Show &NDT cells (octree, 0.5 m)"), this, [this]() { showNdtCells(0.5, true); },
      QKeySequence(Qt::Key_F7));
  analysis->addAction(tr("&Hide NDT cells"), this, [this]() { showNdtCells(0.0); });
  analysis->addSeparator();
  analysis
      ->addAction(
          tr("Find &objects (poles, trunks, wires, facades)"), this, [this]() { findObjects(); },
          QKeySequence(Qt::Key_F9))
      ->setObjectName("findObjectsAction");
  analysis->addAction(tr("Show the obstacle &map"), this, [this]() {
    showBelowView(m_objectsDock);
    m_objectsPanel->setMapShown(true);
  });
  analysis->addSeparator();
  analysis->addAction(
      tr("&Play back in acquisition order"), this,
      [this]() {
        startPlayback(m_playbackPanel->rate(), m_playbackPanel->method(),
                      m_playbackPanel->adaptiveChunks());
      },
      QKeySequence(Qt::Key_F8));
  analysis->addAction(tr("S&top playback"), this, &MainWindow::stopPlayback);
  analysis->addSeparator();
  analysis->addAction(tr("&Time the support methods (plots)"), this,
                      [this]() { benchmarkSupport(); });
  analysis->addAction(tr("&Evaluate NDT accuracy against OctoMap (plots)"), this, [this]() {
    const core::PointCloud* cloud = shownCloud();
    if (cloud == nullptr || cloud->sensorOrigin) {
      evaluateNdt();
      return;
    }
    // No viewpoint in the file: ask where the sensor stood (world frame).
    bool ok = false;
    const QString text = QInputDialog::getText(
        this, tr("NDT accuracy"), tr("The file gives no sensor position. Sensor at X,Y,Z (m):"),
        QLineEdit::Normal, QStringLiteral("0,0,0"), &ok);
    if (!ok) {
      return;
    }
    try {
      evaluateNdt({0.5, 1.0, 2.0}, 10, core::parsePoint(text.toStdString(), "the sensor position"));
    } catch (const std::exception& error) {
      showError(tr("NDT accuracy"), QString::fromUtf8(error.what()));
    }
  });
  analysis->addAction(tr("&Open a plot table..."), this, [this]() {
    const QString path = QFileDialog::getOpenFileName(this, tr("A table from lidarscope-cli"),
                                                      QString(), tr("CSV (*.csv)"));
    if (path.isEmpty()) {
      return;
    }
    try {
      m_plots->openTable(path);
      showBelowView(m_plotsDock);
    } catch (const std::exception& error) {
      showError(tr("Plot"), QString::fromUtf8(error.what()));
    }
  });
  analysis->addSeparator();
  analysis->addAction(tr("C&ancel"), m_tasks, &TaskRunner::cancel, QKeySequence(Qt::Key_Escape));
  analysis->addAction(tr("Reset parameters to &defaults"), m_parameters,
                      &ParametersPanel::resetToDefaults);
  refreshRecentMenu();
}

}  // namespace lidarscope::ui
