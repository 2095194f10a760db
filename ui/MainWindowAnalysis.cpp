// The window's analysis views: per-point scales and a picked point's trace, ellipsoids, the
// support timing and NDT accuracy plots, scores against labels, and live playback. Each long run
// goes through the TaskRunner like Compute; the results land in the view and the plots dock.

#include <QDialog>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QSettings>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "core/classify/Evaluation.h"
#include "core/ndt/NdtGrid.h"
#include "core/ndt/NdtOctree.h"
#include "core/ndt/OccupancyEvaluation.h"
#include "core/report/ReportTables.h"
#include "core/scale/ScaleSelection.h"
#include "core/support/SupportTiming.h"
#include "ui/CloudView.h"
#include "ui/ConfusionView.h"
#include "ui/EllipsoidControls.h"
#include "ui/FramePlayback.h"
#include "ui/FramesPanel.h"
#include "ui/MainWindow.h"
#include "ui/ParametersPanel.h"
#include "ui/PlaybackController.h"
#include "ui/PlaybackPanel.h"
#include "ui/TaskRunner.h"
#include "ui/plots/CsvTable.h"
#include "ui/plots/PlotBuilders.h"
#include "ui/plots/PlotsPanel.h"

namespace lidarscope::ui {

double MainWindow::scaleNoise() const {
  return QSettings().value("scales/sensorNoise", 0.05).toDouble();
}

bool MainWindow::selectScales(double noise) {
  if (!m_loaded) {
    showError(tr("Scales"), tr("Open a cloud first."));
    return false;
  }
  if (!(noise > 0.0) || !std::isfinite(noise)) {
    showError(tr("Scales"), tr("The sensor noise must be a positive number of metres."));
    return false;
  }
  QSettings().setValue("scales/sensorNoise", noise);
  // The worker copies the shown cloud (reclassifyNow, the only in-place writer, waits while busy).
  const std::shared_ptr<const core::PointCloud> shown = sharedShownCloud();
  core::ScaleParameters parameters;
  parameters.mitra.sensorNoise = noise;
  parameters.sensorOrigin = shown->sensorOrigin;
  return m_tasks->start(tr("Scale selection"), [this, shown, parameters,
                                                path = m_loaded->path](core::TaskContext& task) {
    auto scaled = std::make_shared<core::PointCloud>(*shown);
    // One index for the whole selection and, later, the picked points' probes.
    auto probe = std::make_shared<const core::ScaleProbe>(*scaled, parameters);
    const core::ScaleResult result = probe->selectAll(task);
    core::attachScaleFields(*scaled, result);  // fields only: the positions the index reads stay
    std::vector<float> radii(result.scales.size());
    for (std::size_t p = 0; p < radii.size(); ++p) {
      radii[p] = result.scales[p].radius;
    }
    auto histogram = std::make_shared<Plot>(scaleHistogramPlot(radii));
    return TaskRunner::Apply([this, scaled, probe, histogram, path]() {
      if (!m_loaded || m_loaded->path != path) {
        return;  // another cloud was opened meanwhile
      }
      if (m_analysis) {
        m_analysis->cloud = scaled;
      } else {
        m_loaded->cloud = scaled;
      }
      m_scaledCloud = scaled;
      m_scaleProbe = probe;
      m_plots->showPlots({*histogram});
      showBelowView(m_plotsDock);
      recolor(QStringLiteral("scale_radius"));
    });
  });
}

bool MainWindow::benchmarkSupport(std::vector<double> radii) {
  if (!m_loaded) {
    showError(tr("Support timing"), tr("Open a cloud first."));
    return false;
  }
  const core::AnalysisSettings settings = m_parameters->analysisSettings();
  core::SupportTimingOptions options;
  if (!radii.empty()) {
    options.radii = std::move(radii);
  }
  // Radii below the voxel size all mean a 3 x 3 x 3 cube: keep one of them.
  options.radii.erase(std::remove_if(options.radii.begin(), options.radii.end(),
                                     [&](double r) { return r < settings.voxelSize; }),
                      options.radii.end());
  if (options.radii.empty()) {
    options.radii = {settings.voxelSize};
  }
  options.scanAxis = settings.scanAxis;
  options.threads = settings.threads;
  try {
    options.validate(settings.voxelSize);
  } catch (const std::exception& error) {
    showError(tr("Support timing"), QString::fromUtf8(error.what()));
    return false;
  }
  // The current run's grid when it has the same voxel size; otherwise a new one.
  std::shared_ptr<const core::FeatureRun> run =
      m_analysis && m_analysis->run && m_analysis->run->settings().voxelSize == settings.voxelSize
          ? m_analysis->run
          : nullptr;
  const LoadedCloud loaded = *m_loaded;
  return m_tasks->start(tr("Support timing"), [this, run, loaded, settings,
                                               options](core::TaskContext& task) {
    std::optional<core::VoxelGrid> own;
    const core::VoxelGrid* grid = run ? &run->grid() : nullptr;
    if (grid == nullptr) {
      own.emplace(settings.voxelSize);
      own->build(*loaded.cloud, task);
      grid = &*own;
    }
    const std::vector<core::SupportTiming> timings = core::timeSupportMethods(*grid, options, task);
    // Through the CLI's tables: the plots show what bench-support would write.
    auto plots = std::make_shared<std::vector<Plot>>(
        supportTimingPlots(CsvTable::parse(core::supportTimingCsv(timings), "support timing")));
    for (Plot& plot :
         gapHistogramPlots(CsvTable::parse(core::gapHistogramCsv(timings), "gap histograms"))) {
      plots->push_back(std::move(plot));
    }
    return TaskRunner::Apply([this, plots]() {
      m_plots->showPlots(*plots);
      showBelowView(m_plotsDock);
    });
  });
}

bool MainWindow::evaluateNdt(std::vector<double> cells, int folds,
                             std::optional<Eigen::Vector3d> origin) {
  if (!m_loaded) {
    showError(tr("NDT accuracy"), tr("Open a cloud first."));
    return false;
  }
  const std::shared_ptr<const core::PointCloud> shown = sharedShownCloud();
  if (!origin) {
    origin = shown->sensorOrigin;
  }
  if (!origin) {
    showError(tr("NDT accuracy"),
              tr("%1 says nothing about the sensor position (a PCD VIEWPOINT, for example): "
                 "give it as X,Y,Z.")
                  .arg(QString::fromStdString(m_loaded->path)));
    return false;
  }
  core::OccupancyEvaluationOptions options;
  options.cellSizes = std::move(cells);
  options.folds = folds;
  options.threads = m_parameters->analysisSettings().threads;
  try {
    options.validate();
  } catch (const std::exception& error) {
    showError(tr("NDT accuracy"), QString::fromUtf8(error.what()));
    return false;
  }
  return m_tasks->start(tr("NDT accuracy"), [this, shown, options,
                                             sensor = *origin](core::TaskContext& task) {
    const core::OccupancyEvaluation report = core::evaluateOccupancy(*shown, sensor, options, task);
    auto plots = std::make_shared<std::vector<Plot>>();
    plots->push_back(rocPlot(CsvTable::parse(core::rocCsv(report), "roc")));
    plots->push_back(
        thresholdPlot(CsvTable::parse(core::accuracyCsv(report), "accuracy"), "accuracy"));
    plots->push_back(
        thresholdPlot(CsvTable::parse(core::precisionCsv(report), "precision"), "precision"));
    return TaskRunner::Apply([this, plots]() {
      m_plots->showPlots(*plots);
      showBelowView(m_plotsDock);
    });
  });
}

bool MainWindow::scoreAgainstLabels() {
  if (!m_analysis || !m_analysis->classified || !m_loaded) {
    showError(tr("Scores"), tr("Compute the classes first (F5)."));
    return false;
  }
  const core::PointCloud& cloud = *m_loaded->cloud;
  if (cloud.findField("label") == nullptr) {
    showError(tr("Scores"), tr("%1 has no label field to score against.")
                                .arg(QFileInfo(QString::fromStdString(m_loaded->path)).fileName()));
    return false;
  }
  // The table's class column of the classifier's classes (Oakland's geometric for scatter,
  // linear and surface; oakland5 for a model of the five classes).
  std::vector<std::string> wanted = m_analysis->classes().names;
  std::sort(wanted.begin(), wanted.end());
  const core::LabelMap* map = nullptr;
  for (const auto& [column, grouping] : m_loaded->labelGroupings) {
    std::vector<std::string> classes = grouping.classes();
    std::sort(classes.begin(), classes.end());
    if (classes == wanted) {
      map = &grouping;
    }
  }
  if (map == nullptr) {
    QStringList names;
    for (const std::string& name : m_analysis->classes().names) {
      names << QString::fromStdString(name);
    }
    showError(tr("Scores"),
              tr("No class table beside the cloud maps its labels to %1 (a *classes.csv with a "
                 "code column and a class column).")
                  .arg(names.join(QStringLiteral(", "))));
    return false;
  }
  core::Evaluation evaluation(map->classes());
  evaluation.add(cloud, m_analysis->run->grid(), m_analysis->classes(), *map);
  const QString classifier = m_parameters->classifierSettings().useModel && m_model
                                 ? QString::fromStdString(m_model->describe())
                                 : tr("thresholds");
  const QString file = QFileInfo(QString::fromStdString(m_loaded->path)).fileName();
  showScores(evaluation, tr("%1 on %2").arg(classifier, file), false);
  return true;
}

bool MainWindow::startPlayback(double rate, core::SupportMethod method, bool adaptiveChunks) {
  if (!m_loaded) {
    showError(tr("Playback"), tr("Open a cloud first."));
    return false;
  }
  if (m_tasks->busy()) {
    showError(tr("Playback"), tr("Wait for %1 to finish (or cancel it).").arg(m_tasks->label()));
    return false;
  }
  const core::MixtureModel* mixtures = streamingMixtures(tr("Playback"));
  if (mixtures == nullptr) {
    return false;
  }
  core::PlaybackOptions options;
  options.settings = m_parameters->analysisSettings();
  options.rate = rate;
  options.method = method;
  options.adaptiveChunks = adaptiveChunks;
  const auto differences = mixtures->mismatches(options.settings);
  if (!differences.empty()) {
    showError(tr("Playback"),
              tr("The classifier model was trained with other settings: %1. Use its settings "
                 "(Parameters > Reset to defaults) or load a model trained at yours.")
                  .arg(QString::fromStdString(differences.front())));
    return false;
  }
  stopPlayback();
  stopFramePlayback();  // one playback at a time
  try {
    m_playback = std::make_unique<PlaybackController>(m_loaded->cloud, options, *mixtures);
  } catch (const std::exception& error) {
    showError(tr("Playback"), QString::fromUtf8(error.what()));
    return false;
  }
  connect(m_playback.get(), &PlaybackController::frameReady, this, &MainWindow::showPlaybackFrame);
  connect(m_playback.get(), &PlaybackController::finished, this,
          [this]() { say(tr("Playback: every point has arrived")); });
  connect(m_playback.get(), &PlaybackController::failed, this,
          [this](const QString& message) { showError(tr("Playback"), message); });
  m_view->scene().setEllipsoids({});
  m_view->scene().setBox(std::nullopt);
  m_view->scene().setSupportSphere(std::nullopt);
  showCloud(m_loaded->cloud);  // frames the whole scan before any point arrives
  m_playbackPanel->attach(m_playback.get());
  m_colorBy->setEnabled(false);  // the stream shows its classes until Stop
  m_playbackDock->show();
  m_playbackDock->raise();  // the front tab beside the inspector
  showBelowView(m_plotsDock);
  showPlaybackFrame();
  m_plots->selectPlot(m_playback->frame().latency.id);
  m_playback->play();
  say(tr("Playback at %1 points/s (%2 update%3): class colours appear as voxels are "
         "classified%4")
          .arg(rate)
          .arg(QString::fromStdString(std::string(core::methodName(method))))
          .arg(adaptiveChunks ? tr(", adaptive chunks") : QString())
          .arg(streamingNote()));
  return true;
}

void MainWindow::showPlaybackFrame() {
  if (!m_playback) {
    return;
  }
  const PlaybackFrame& frame = m_playback->frame();
  m_view->scene().setColors(frame.colors);
  m_view->scene().setVisiblePoints(frame.position);
  m_view->refresh();
  m_plots->updatePlot(frame.latency);
  m_playbackPanel->showFrame();
}

void MainWindow::stopPlayback() {
  if (!m_playback) {
    return;
  }
  m_playbackPanel->attach(nullptr);
  m_playback.reset();  // waits for its worker
  m_colorBy->setEnabled(true);
  if (auto cloud = sharedShownCloud()) {
    showCloud(std::move(cloud));
    recolor();
  }
}

bool MainWindow::showNdtCells(double cell, bool octree) {
  EllipsoidRequest request = m_ellipsoidControls->request();
  request.source = cell <= 0.0 ? EllipsoidSource::None
                   : octree    ? EllipsoidSource::NdtOctree
                               : EllipsoidSource::NdtGrid;
  request.cell = cell > 0.0 ? cell : request.cell;
  m_ellipsoidControls->setRequest(request);
  return showEllipsoids(request);
}

bool MainWindow::showEllipsoids(const EllipsoidRequest& request) {
  if (request.source == EllipsoidSource::None) {
    m_ellipsoidBase.reset();
    m_view->scene().setEllipsoids({});
    m_view->refresh();
    return true;
  }
  if (!m_loaded) {
    showError(tr("Ellipsoids"), tr("Open a cloud first."));
    return false;
  }
  const std::shared_ptr<const core::PointCloud> shown = sharedShownCloud();
  const std::string path = m_loaded->path;
  // Built at sigma 1 and coloured by class; restyleEllipsoids scales and recolours them.
  const auto deliver = [this, path,
                        source = request.source](std::shared_ptr<std::vector<Ellipsoid>> built) {
    return TaskRunner::Apply([this, built, path, source]() {
      if (!m_loaded || m_loaded->path != path) {
        return;
      }
      m_ellipsoidBase = built;
      m_ellipsoidSource = source;
      restyleEllipsoids();
    });
  };
  if (request.source == EllipsoidSource::VoxelCovariances) {
    if (!m_analysis) {
      showError(tr("Ellipsoids"),
                tr("Compute features first (F5): the covariances are the voxels' supports."));
      return false;
    }
    // The features are read-only once computed: no worker needed for a copy into glyphs.
    deliver(
        std::make_shared<std::vector<Ellipsoid>>(featureEllipsoids(m_analysis->run->features())))();
    say(tr("%1 voxel support covariances as ellipsoids").arg(m_ellipsoidBase->size()));
    return true;
  }
  core::NdtOptions options;
  options.cellSize = request.cell;
  options.octreeRootSize = std::max(options.octreeRootSize, request.cell);
  const bool octree = request.source == EllipsoidSource::NdtOctree;
  const QString label =
      octree ? tr("NDT-Octree cells (horizontal green, vertical cyan, inclined blue, rough red)")
             : tr("NDT-Grid cells (horizontal green, vertical cyan, inclined blue, rough red)");
  return m_tasks->start(label, [shown, options, octree, deliver](core::TaskContext& task) {
    auto cells = std::make_shared<std::vector<Ellipsoid>>(
        octree ? ndtEllipsoids(core::NdtOctree(*shown, options, 0, task).cells())
               : ndtEllipsoids(core::NdtGrid(*shown, options, 0, task).cells()));
    return deliver(cells);
  });
}

void MainWindow::restyleEllipsoids() {
  if (!m_ellipsoidBase) {
    return;
  }
  const EllipsoidRequest request = m_ellipsoidControls->request();
  std::vector<Ellipsoid> styled = *m_ellipsoidBase;
  for (Ellipsoid& e : styled) {
    e.radii *= request.sigma;
  }
  const core::PointCloud* cloud = shownCloud();
  if (request.colour == EllipsoidValue::PointColours &&
      m_ellipsoidSource == EllipsoidSource::VoxelCovariances && m_analysis && cloud != nullptr &&
      cloud->size() == m_analysis->run->grid().pointCount()) {
    // Each voxel's ellipsoid in the mean colour of its points: any field the points show; the
    // points' legend explains it.
    try {
      colourEllipsoidsByPoints(styled, m_analysis->run->grid().pointVoxel(),
                               colorPoints(*cloud, m_colorBy->currentText().toStdString()));
    } catch (const std::exception& error) {
      showError(tr("Ellipsoids"), QString::fromUtf8(error.what()));
    }
    m_view->scene().setEllipsoids(styled);
  } else {
    if (request.colour == EllipsoidValue::PointColours) {
      say(
          tr("NDT cells keep their orientation classes: the points' colours apply to voxel "
             "covariances"));
    }
    m_view->scene().setEllipsoids(styled, colourEllipsoids(styled, request.colour));
  }
  m_view->refresh();
}

void MainWindow::inspectScale(std::size_t point) {
  // One point's selection against the kept index: well under a millisecond, on the GUI thread.
  const core::ScaleProbe::Result probe = m_scaleProbe->probe(static_cast<std::uint32_t>(point));
  if (!probe.feature.valid) {
    return;
  }
  SupportSphere sphere;
  sphere.centre = m_scaledCloud->localPoint(point).cast<double>();
  sphere.radius = probe.scale.radius;
  sphere.normal = probe.feature.e2.cast<double>().normalized();
  m_view->scene().setSupportSphere(sphere);
  m_inspector->setText(m_inspector->text() +
                       tr("\nChosen scale: radius %1 m, k %2, %3 iterations%4")
                           .arg(probe.scale.radius, 0, 'f', 3)
                           .arg(probe.scale.k)
                           .arg(probe.scale.iterations)
                           .arg(probe.scale.converged ? QString() : tr(" (not converged)")));
  if (!probe.trace.empty()) {
    m_plots->showPlots(
        {scaleTracePlot(static_cast<std::uint32_t>(point), probe.trace, probe.scale.k)});
    showBelowView(m_plotsDock);
  }
}

}  // namespace lidarscope::ui
