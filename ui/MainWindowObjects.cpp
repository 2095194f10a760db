// MainWindow: the last stages of the pipeline in the window: objects found from the classes (their
// models drawn, listed in the Objects dock, framed when selected) and the obstacle map as a layer.

#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QTimer>
#include <cmath>

#include "core/io/CloudExport.h"
#include "core/io/CoordinateSystem.h"
#include "core/objects/ObjectExport.h"
#include "ui/CloudView.h"
#include "ui/MainWindow.h"
#include "ui/ObjectsPanel.h"
#include "ui/TaskRunner.h"

namespace lidarscope::ui {

namespace {
/// The wait after a threshold moves before the objects are found again: a drag of the slider
/// finds them once, where it stops.
constexpr int kRefreshDelayMs = 600;

QString objectsJobLabel() {
  return QObject::tr("Objects (poles, trunks, branches, wires, facades)");
}

QString describeObject(const core::MeasuredObject& object) {
  const core::ObjectMeasurements m = core::measurementsOf(object);
  const std::string_view kind = core::objectKindName(object.kind);
  QString text = QObject::tr("<b>Object %1: %2</b><br>%3 points, fit rms %4 m")
                     .arg(object.id)
                     .arg(QString::fromUtf8(kind.data(), static_cast<int>(kind.size())))
                     .arg(object.points)
                     .arg(object.fitResidual, 0, 'f', 3);
  const auto line = [&text](const QString& name, double value, const QString& unit) {
    if (std::isfinite(value)) {
      text += QStringLiteral("<br>%1 %2 %3").arg(name).arg(value, 0, 'f', 2).arg(unit);
    }
  };
  line(QObject::tr("height"), m.height, QStringLiteral("m"));
  line(QObject::tr("diameter"), m.diameter, QStringLiteral("m"));
  line(QObject::tr("lean"), m.leanDegrees, QStringLiteral("°"));
  line(QObject::tr("span"), m.span, QStringLiteral("m"));
  line(QObject::tr("sag"), m.sag, QStringLiteral("m"));
  line(QObject::tr("clearance"), m.clearance, QStringLiteral("m"));
  line(QObject::tr("width"), m.width, QStringLiteral("m"));
  return text;
}
}  // namespace

void MainWindow::connectObjectsPanel() {
  m_objectsRefresh = new QTimer(this);
  m_objectsRefresh->setSingleShot(true);
  m_objectsRefresh->setInterval(kRefreshDelayMs);
  connect(m_objectsRefresh, &QTimer::timeout, this, &MainWindow::refreshObjects);
  connect(m_tasks, &TaskRunner::idle, this, [this]() {
    if (std::exchange(m_objectsRefreshDue, false)) {
      refreshObjects();
    }
  });
  // A cancelled or failed search is not repeated by itself when the classes change next.
  connect(m_tasks, &TaskRunner::cancelled, this, [this](const QString& label) {
    if (label == objectsJobLabel()) {
      m_objectsShown = false;
      m_objectsPanel->clearObjects(tr("Cancelled: Find objects to start again."));
    }
  });
  connect(m_tasks, &TaskRunner::failed, this, [this](const QString& label, const QString& why) {
    if (label == objectsJobLabel()) {
      m_objectsShown = false;
      m_objectsPanel->clearObjects(tr("No objects: %1").arg(why));
    }
  });
  connect(m_objectsPanel, &ObjectsPanel::findRequested, this, [this]() { findObjects(); });
  connect(m_objectsPanel, &ObjectsPanel::objectSelected, this, &MainWindow::selectObject);
  connect(m_objectsPanel, &ObjectsPanel::mapRequested, this,
          [this]() { showObstacleMap(m_objectsPanel->mapShown()); });
  connect(m_objectsPanel, &ObjectsPanel::exportObjectsRequested, this, [this]() {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export objects"), QStringLiteral("objects.csv"),
                                     tr("CSV (*.csv);;GeoJSON (*.geojson *.json)"));
    if (!path.isEmpty()) {
      exportObjects(path);
    }
  });
  connect(m_objectsPanel, &ObjectsPanel::exportMapRequested, this, [this]() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export the obstacle map"), QStringLiteral("obstacles.png"),
        tr("PNG (*.png);;ESRI ASCII grid (*.asc);;OctoMap (*.bt);;"
           "Occupied voxels with their class (*.las *.laz *.ply *.pcd)"));
    if (!path.isEmpty()) {
      exportObstacleMap(path);
    }
  });
}

bool MainWindow::findObjects() {
  if (!m_analysis || !m_analysis->classified || m_analysis->classes().label.empty()) {
    showError(tr("Objects"), tr("Compute the classes first (F5): objects are cut from them."));
    return false;
  }
  const std::shared_ptr<core::FeatureRun> run = m_analysis->run;
  const std::shared_ptr<const core::ClassifiedVoxels> classified = m_analysis->classified;
  const std::shared_ptr<const core::PointCloud> cloud = m_analysis->cloud;
  const core::ObjectRules rules = m_objectsPanel->rules();
  const std::optional<core::VehicleOptions> vehicle =
      m_objectsPanel->mapShown() ? std::optional(m_objectsPanel->vehicle()) : std::nullopt;
  m_objectsShown = true;
  m_objectsPanel->clearObjects(tr("Finding objects..."));
  const bool started = m_tasks->start(
      objectsJobLabel(), [this, run, classified, cloud, rules, vehicle](core::TaskContext& task) {
        auto found = std::make_shared<const core::ObjectExtraction>(core::findObjects(
            *cloud, run->grid(), run->features(), classified->classes, rules, task));
        std::shared_ptr<const core::ObstacleMap> map;
        if (vehicle) {
          map = std::make_shared<const core::ObstacleMap>(
              core::buildObstacleMap(run->grid(), classified->classes, *vehicle));
        }
        return TaskRunner::Apply([this, found, map, classified]() {
          if (!m_analysis || m_analysis->classified != classified) {
            objectsOutdated();  // the classes changed meanwhile: find them in the new ones
            return;
          }
          m_objects = found;
          core::attachObjectsToPoints(*found, *m_analysis->cloud);
          m_view->scene().objects().set(found->objects);
          m_objectsPanel->showObjects(found->objects);
          if (map) {
            m_obstacleMap = map;
            m_view->scene().obstacles().set(*map);
            m_objectsPanel->showMapCounts(map.get());
          }
          recolor();  // object_kind is a colouring now
          showBelowView(m_objectsDock);
        });
      });
  if (!started) {
    m_objectsPanel->clearObjects(tr("Another job runs: the objects are found once it ends."));
    m_objectsRefreshDue = true;
  }
  return started;
}

bool MainWindow::showObstacleMap(bool shown) {
  if (!shown) {
    m_obstacleMap.reset();
    m_view->scene().obstacles().clear();
    m_objectsPanel->showMapCounts(nullptr);
    m_view->refresh();
    return true;
  }
  if (!m_analysis || !m_analysis->classified || m_analysis->classes().label.empty()) {
    showError(tr("Obstacle map"), tr("Compute the classes first (F5): the map is made of them."));
    return false;
  }
  core::VehicleOptions vehicle = m_objectsPanel->vehicle();
  try {
    vehicle.validate();
  } catch (const std::exception& error) {
    showError(tr("Obstacle map"), QString::fromUtf8(error.what()));
    return false;
  }
  const std::shared_ptr<core::FeatureRun> run = m_analysis->run;
  const std::shared_ptr<const core::ClassifiedVoxels> classified = m_analysis->classified;
  const bool started =
      m_tasks->start(tr("Obstacle map (vehicle %1 m, clearance %2 m)")
                         .arg(vehicle.height, 0, 'f', 2)
                         .arg(vehicle.clearance, 0, 'f', 2),
                     [this, run, classified, vehicle](core::TaskContext&) {
                       auto map = std::make_shared<const core::ObstacleMap>(
                           core::buildObstacleMap(run->grid(), classified->classes, vehicle));
                       return TaskRunner::Apply([this, map, classified]() {
                         if (!m_analysis || m_analysis->classified != classified) {
                           objectsOutdated();
                           return;
                         }
                         m_obstacleMap = map;
                         m_view->scene().obstacles().set(*map);
                         m_objectsPanel->showMapCounts(map.get());
                         m_view->refresh();
                       });
                     });
  if (!started) {
    m_objectsRefreshDue = true;  // a value edited while a job runs: the map follows once it ends
  }
  return started;
}

void MainWindow::objectsOutdated() {
  if (!m_objectsShown && !m_objectsPanel->mapShown()) {
    return;
  }
  m_objects.reset();
  m_obstacleMap.reset();
  m_view->scene().objects().set({});
  m_view->scene().obstacles().clear();
  m_view->scene().setBox(std::nullopt);
  m_objectsPanel->clearObjects(tr("The classes changed: finding the objects again..."));
  m_objectsPanel->showMapCounts(nullptr);
  m_objectsRefresh->start();
}

void MainWindow::refreshObjects() {
  if (m_tasks->busy()) {
    m_objectsRefreshDue = true;
    return;
  }
  if (!m_analysis || !m_analysis->classified) {
    return;
  }
  if (m_objectsShown) {
    findObjects();  // the map too when shown
  } else if (m_objectsPanel->mapShown()) {
    showObstacleMap(true);
  }
}

void MainWindow::selectObject(std::optional<std::uint32_t> id) {
  const core::MeasuredObject* object = nullptr;
  if (m_objects && id) {
    for (const core::MeasuredObject& candidate : m_objects->objects) {
      if (candidate.id == *id) {
        object = &candidate;
      }
    }
  }
  CloudScene& scene = m_view->scene();
  if (object == nullptr) {
    scene.objects().highlight(std::nullopt);
    scene.setBox(std::nullopt);
    m_objectsPanel->selectObject(std::nullopt);
    m_view->refresh();
    return;
  }
  scene.objects().highlight(object->id);
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(0.2);
  scene.setBox(
      std::make_pair(Eigen::Vector3d(object->min - pad), Eigen::Vector3d(object->max + pad)));
  // From the camera's direction, far enough to see the whole object and what stands around it.
  const double extent = (object->max - object->min).norm();
  scene.lookAt(0.5 * (object->min + object->max), std::max(5.0, 2.5 * extent));
  m_objectsPanel->selectObject(object->id);
  m_inspector->setText(describeObject(*object));
  m_view->refresh();
}

bool MainWindow::exportObjects(const QString& path) {
  if (!m_objects || !m_loaded) {
    showError(tr("Export objects"), tr("Find the objects first."));
    return false;
  }
  const core::PointCloud& cloud = *m_loaded->cloud;
  const QString suffix = QFileInfo(path).suffix().toLower();
  try {
    if (suffix == "geojson" || suffix == "json") {
      core::writeObjectsGeoJson(
          path.toStdString(), *m_objects, cloud.origin(),
          cloud.las ? core::io::describeCrs(cloud.las->records) : std::nullopt);
    } else {
      core::writeObjectsCsv(path.toStdString(), *m_objects, cloud.origin());
    }
  } catch (const std::exception& error) {
    showError(tr("Export objects"), QString::fromUtf8(error.what()));
    return false;
  }
  say(tr("Wrote %n object(s) to %1", "", static_cast<int>(m_objects->objects.size())).arg(path));
  return true;
}

bool MainWindow::exportObstacleMap(const QString& path) {
  if (!m_obstacleMap || !m_analysis || !m_loaded) {
    showError(tr("Export the obstacle map"), tr("Show the obstacle map first."));
    return false;
  }
  const std::string file = path.toStdString();
  const QString suffix = QFileInfo(path).suffix().toLower();
  try {
    if (suffix == "asc") {
      core::writeObstacleAsciiGrids(file, core::obstacleStatesPath(file), *m_obstacleMap,
                                    m_loaded->cloud->origin());
    } else if (suffix == "bt") {
      core::writeObstacleOctomap(file, *m_obstacleMap, m_analysis->run->grid().voxelSize());
    } else if (suffix == "png") {
      core::writeObstaclePng(file, *m_obstacleMap);
    } else if (QStringList{"las", "laz", "ply", "pcd"}.contains(suffix)) {
      // The 3-D map: the band's voxels with their classes (LAS: the classification, the CRS).
      core::PointCloud voxels = core::obstacleVoxelCloud(*m_obstacleMap, m_loaded->cloud->origin());
      voxels.las = m_loaded->cloud->las;
      core::io::ExportOptions options;
      options.classNames = m_analysis->classes().names;
      core::io::exportCloud(file, voxels, options);
    } else {
      throw std::runtime_error("'" + file +
                               "': the map is written as .png, .asc, .bt, or its voxels as .las, "
                               ".laz, .ply or .pcd");
    }
  } catch (const std::exception& error) {
    showError(tr("Export the obstacle map"), QString::fromUtf8(error.what()));
    return false;
  }
  say(tr("Wrote the obstacle map to %1").arg(path));
  return true;
}

}  // namespace lidarscope::ui
