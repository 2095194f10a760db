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
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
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
#include "ui/ParametersPanel.h"
#include "ui/PlaybackController.h"
#include "ui/PlaybackPanel.h"
#include "ui/TaskRunner.h"
#include "ui/plots/PlotsPanel.h"
#include "ui/render/PointColoring.h"

namespace lidarscope::ui {

namespace {
const QStringList kCloudPatterns = {"*.pcd", "*.ply", "*.las", "*.laz", "*.xyz",
                                    "*.txt", "*.asc", "*.csv", "*.pts", "*.xyz_label_conf",
                                    "*.bin"};

QString samplesDir() { return QString::fromStdString(core::samplePath("")); }
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("LidarScope"));
  setAcceptDrops(true);
  m_view = new CloudView(this);
  setCentralWidget(m_view);
  m_tasks = new TaskRunner(this);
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
  statusBar()->addPermanentWidget(m_progress);
  statusBar()->addPermanentWidget(m_cancel);
  connect(m_cancel, &QPushButton::clicked, m_tasks, &TaskRunner::cancel);
  connect(m_tasks, &TaskRunner::started, this, [this](const QString& label) {
    m_status->setText(label + QStringLiteral("..."));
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
    m_status->setText(tr("%1: done in %2 s").arg(label).arg(seconds, 0, 'f', 2));
  });
  connect(m_tasks, &TaskRunner::cancelled, this, [this](const QString& label) {
    m_status->setText(tr("%1: cancelled; the previous result is kept").arg(label));
  });
  connect(m_tasks, &TaskRunner::failed, this, [this](const QString& label, const QString& message) {
    m_status->setText(tr("%1 failed").arg(label));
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
  connect(m_view, &CloudView::pointPicked, this, &MainWindow::inspectPoint);

  try {
    m_model = core::MixtureModel::load(core::defaultModelPath());
  } catch (const std::exception& error) {
    m_modelError = QString::fromUtf8(error.what());
  }
  loadSettings();
  resize(1400, 900);
}

// The worker reads the model and the loaded cloud: stop it before they go.
MainWindow::~MainWindow() { m_tasks->cancelAndWait(); }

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
  browserLayout->addWidget(m_samples, 1);
  browserLayout->addWidget(new QLabel(tr("Files")));
  browserLayout->addWidget(m_files, 3);
  m_info = new QLabel(tr("No cloud"));
  m_info->setWordWrap(true);
  m_info->setTextInteractionFlags(Qt::TextSelectableByMouse);
  browserLayout->addWidget(m_info);
  auto* browserDock = new QDockWidget(tr("Data"), this);
  browserDock->setObjectName("data");
  browserDock->setWidget(browser);
  addDockWidget(Qt::LeftDockWidgetArea, browserDock);

  m_parameters = new ParametersPanel;
  auto* parametersDock = new QDockWidget(tr("Parameters"), this);
  parametersDock->setObjectName("parameters");
  parametersDock->setWidget(m_parameters);
  addDockWidget(Qt::RightDockWidgetArea, parametersDock);

  m_inspector = new QLabel(tr("Click a point to inspect it"));
  m_inspector->setWordWrap(true);
  m_inspector->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  m_inspector->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* inspectorDock = new QDockWidget(tr("Inspector"), this);
  inspectorDock->setObjectName("inspector");
  inspectorDock->setWidget(m_inspector);
  addDockWidget(Qt::RightDockWidgetArea, inspectorDock);

  m_plots = new PlotsPanel;
  m_plotsDock = new QDockWidget(tr("Plots"), this);
  m_plotsDock->setObjectName("plots");
  m_plotsDock->setWidget(m_plots);
  addDockWidget(Qt::BottomDockWidgetArea, m_plotsDock);
  m_plotsDock->hide();  // until there is something to plot
  connect(m_plots, &PlotsPanel::failed, this, &MainWindow::showError);

  m_playbackPanel = new PlaybackPanel;
  m_playbackDock = new QDockWidget(tr("Playback"), this);
  m_playbackDock->setObjectName("playback");
  m_playbackDock->setWidget(m_playbackPanel);
  addDockWidget(Qt::RightDockWidgetArea, m_playbackDock);
  m_playbackDock->hide();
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
  file->addAction(tr("Load classifier &model..."), this, [this]() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("A model from lidarscope-cli train"), QString(),
                                     tr("Models (*.json);;All files (*)"));
    if (!path.isEmpty()) {
      loadModelFile(path);
    }
  });
  file->addSeparator();
  file->addAction(tr("&Export cloud..."), this, [this]() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export the cloud with its fields"), QString(),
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
    ExportDialog dialog(fields, las, m_analysis.has_value() && !m_analysis->classes.names.empty(),
                        this);
    if (dialog.exec() == QDialog::Accepted) {
      exportCloud(path, dialog.choices());
    }
  });
  file->addAction(tr("Save &screenshot..."), this, [this]() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Screenshot"), QStringLiteral("lidarscope.png"), tr("PNG (*.png)"));
    if (path.isEmpty()) {
      return;
    }
    bool ok = false;
    const int width =
        QInputDialog::getInt(this, tr("Screenshot"), tr("Width (pixels)"), 1920, 16, 16384, 1, &ok);
    if (!ok) {
      return;
    }
    const int height = QInputDialog::getInt(this, tr("Screenshot"), tr("Height (pixels)"), 1080, 16,
                                            16384, 1, &ok);
    if (ok) {
      saveScreenshot(path, width, height);
    }
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);
  QMenu* docks = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* dock : findChildren<QDockWidget*>()) {
    docks->addAction(dock->toggleViewAction());
  }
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
  analysis->addAction(
      tr("Show &NDT cells (octree, 0.5 m)"), this, [this]() { showNdtCells(0.5, true); },
      QKeySequence(Qt::Key_F7));
  analysis->addAction(tr("&Hide NDT cells"), this, [this]() { showNdtCells(0.0); });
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
      showPlotsDock();
    } catch (const std::exception& error) {
      showError(tr("Plot"), QString::fromUtf8(error.what()));
    }
  });
  analysis->addSeparator();
  analysis->addAction(tr("C&ancel"), m_tasks, &TaskRunner::cancel, QKeySequence(Qt::Key_Escape));
  analysis->addAction(tr("&Reset parameters"), m_parameters, &ParametersPanel::resetToDefaults);
  refreshRecentMenu();
}

bool MainWindow::openFile(const QString& path) {
  const std::string file = path.toStdString();
  return m_tasks->start(
      tr("Loading %1").arg(QFileInfo(path).fileName()), [this, file](core::TaskContext& task) {
        auto loaded = std::make_shared<LoadedCloud>(loadCloud(file, task));
        return TaskRunner::Apply([this, loaded]() {
          m_loaded = std::move(*loaded);
          m_scaledCloud.reset();
          m_scaleProbe.reset();
          m_analysis.reset();
          m_view->scene().setCloud(*m_loaded->cloud);
          m_info->setText(QString::fromStdString(describeCloud(*m_loaded)));
          m_inspector->setText(tr("Click a point to inspect it"));
          m_view->scene().setBox(std::nullopt);
          rememberRecent(QString::fromStdString(m_loaded->path));
          showInFileTree(QString::fromStdString(m_loaded->path));
          setWindowTitle(tr("LidarScope - %1")
                             .arg(QFileInfo(QString::fromStdString(m_loaded->path)).fileName()));
          recolor(std::exchange(m_restoreColorBy, QString()));
        });
      });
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
    core::MixtureModel model = core::MixtureModel::load(path.toStdString());
    if (!model.scaleSelection.empty()) {
      showError(tr("Model"),
                tr("%1 classifies points at %2 scales; the window classifies voxels. Use "
                   "lidarscope-cli classify or eval with it.")
                    .arg(QFileInfo(path).fileName(), QString::fromStdString(model.scaleSelection)));
      return false;
    }
    m_model = std::move(model);
    m_modelError.clear();
    m_parameters->setModelName(QFileInfo(path).fileName());
    m_status->setText(tr("Classifier model %1 loaded").arg(QFileInfo(path).fileName()));
    return true;
  } catch (const std::exception& error) {
    showError(tr("Model"), QString::fromUtf8(error.what()));
    return false;
  }
}

bool MainWindow::restoreLastSession() {
  QSettings settings;
  const QStringList recent = settings.value("recentFiles").toStringList();
  if (recent.isEmpty() || !QFileInfo::exists(recent.front())) {
    return false;
  }
  m_restoreColorBy = settings.value("view/colorBy").toString();
  return openFile(recent.front());
}

bool MainWindow::compute() {
  if (!m_loaded) {
    showError(tr("Compute"), tr("Open a cloud first."));
    return false;
  }
  const core::AnalysisSettings settings = m_parameters->analysisSettings();
  const ClassifierSettings classifier = m_parameters->classifierSettings();
  if (classifier.useModel && !m_model) {
    showError(
        tr("Compute"),
        tr("The bundled model could not be loaded (%1); use the thresholds.").arg(m_modelError));
    return false;
  }
  if (classifier.useModel) {
    // A model fits only the settings it was trained with: say so rather than mislabel.
    const auto differences = m_model->mismatches(settings);
    if (!differences.empty()) {
      showError(tr("Compute"),
                tr("The classifier model was trained with other settings: %1. Use its settings "
                   "(Reset parameters) or the threshold classifier.")
                    .arg(QString::fromStdString(differences.front())));
      return false;
    }
  }
  const LoadedCloud loaded = *m_loaded;
  const core::MixtureModel* model = m_model ? &*m_model : nullptr;
  // The worker shares the current run (and so its grid) but never modifies it.
  Analysis previous;
  if (m_analysis) {
    previous.run = m_analysis->run;
  }
  const QString label = m_analysis && canReuseGrid(previous, settings)
                            ? tr("Support, features and classes")
                            : tr("Features and classes");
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
      recolor(m_colorBy->currentText() == "elevation" ? QStringLiteral("class") : QString());
    });
  });
}

void MainWindow::reclassifyNow() {
  if (!m_analysis || m_tasks->busy()) {
    return;
  }
  try {
    reclassify(*m_analysis, m_parameters->classifierSettings(), m_model ? &*m_model : nullptr);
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

void MainWindow::recolor(const QString& preferred) {
  const core::PointCloud* cloud = shownCloud();
  if (cloud == nullptr) {
    return;
  }
  // Keep the colour choices in step with the fields (features appear after Compute).
  const QString wanted = preferred.isEmpty() ? m_colorBy->currentText() : preferred;
  QStringList choices;
  for (const std::string& choice : colorChoices(*cloud)) {
    choices << QString::fromStdString(choice);
  }
  m_colorBy->blockSignals(true);
  m_colorBy->clear();
  m_colorBy->addItems(choices);
  m_colorBy->setCurrentText(choices.contains(wanted) ? wanted : QStringLiteral("elevation"));
  m_colorBy->blockSignals(false);
  try {
    const std::string by = m_colorBy->currentText().toStdString();
    // Label codes get the names of the dataset's own table in the legend, when it has one.
    CategoryNamer names;
    if (by == "label" && m_loaded && m_loaded->labelNames) {
      const core::LabelMap& table = *m_loaded->labelNames;
      names = [&table](std::int64_t code) {
        const auto index = table.classOf(code);
        return index ? table.classes()[static_cast<std::size_t>(*index)] : std::string();
      };
    }
    const PointColors colors = colorPoints(*cloud, by, std::nullopt, names);
    m_legendEntries.clear();
    for (const auto& category : colors.legend.categories) {
      m_legendEntries.push_back(category.first);
    }
    m_view->scene().setColors(colors);
    if (m_ellipsoidBase && m_ellipsoidControls->request().colour == EllipsoidValue::PointColours) {
      restyleEllipsoids();  // they follow the points' colouring
    }
  } catch (const std::exception& error) {
    showError(tr("Colour"), QString::fromUtf8(error.what()));
  }
  m_view->refresh();
}

void MainWindow::setColorBy(const QString& field) {
  m_colorBy->setCurrentText(field);
  recolor();
}

QString MainWindow::colorBy() const { return m_colorBy->currentText(); }

std::vector<std::string> MainWindow::legendEntries() const { return m_legendEntries; }

void MainWindow::inspectPoint(std::optional<std::size_t> point) {
  if (!m_loaded || !point) {
    m_inspector->setText(tr("Click a point to inspect it"));
    m_view->scene().setBox(std::nullopt);
    m_view->scene().setSupportSphere(std::nullopt);
    m_view->refresh();
    return;
  }
  const Analysis* analysis = m_analysis ? &*m_analysis : nullptr;
  m_inspector->setText(QString::fromStdString(describePoint(*m_loaded, analysis, *point)));
  m_view->scene().setBox(analysis != nullptr ? supportCube(*analysis, *point) : std::nullopt);
  m_view->scene().setSupportSphere(std::nullopt);
  if (m_scaleProbe && m_scaledCloud.get() == shownCloud()) {
    inspectScale(*point);
  }
  m_view->refresh();
}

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

void MainWindow::showError(const QString& what, const QString& message) {
  m_status->setText(what + QStringLiteral(": ") + message);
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
  restoreState(settings.value("window/state").toByteArray());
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
}

void MainWindow::saveSettings() const {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  const core::AnalysisSettings analysis = m_parameters->analysisSettings();
  settings.setValue("analysis/voxel", analysis.voxelSize);
  settings.setValue("analysis/radius", analysis.supportRadius);
  settings.setValue("analysis/minSupport", analysis.minSupportPoints);
  settings.setValue("view/pointSize", m_pointSize->value());
  settings.setValue("view/colorBy", m_colorBy->currentText());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  m_tasks->cancel();
  saveSettings();
  event->accept();
}

}  // namespace lidarscope::ui
