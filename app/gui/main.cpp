// lidarscope: the desktop application.
//   lidarscope [CLOUD]                                   open CLOUD (or nothing)
//   lidarscope CLOUD [--compute] [--view VIEW] [--color FIELD] --screenshot PNG [--size WxH]
//       open, optionally compute features and classes and open an analysis view, save a picture
//       of the whole window, quit (how docs/ screenshots are made; exit code 1 on failure).
//       VIEW: timing (support-method timing plots), ndt-eval (ROC curves), scales (scale selection
//       and a picked point's support sphere and trace: --pick N), ellipsoids (the voxels' support
//       covariances, after --compute), playback (mid-stream after --playback-ms), objects (the
//       objects and the obstacle map, after --compute; --pick N selects object N, by default
//       the first wire, else the first object).
//   lidarscope CLOUD [--compute] [--point-budget N] --orbit-frames N
//       open (and compute), wait for the view's octree, orbit N frames in the window, print the
//       window's timings as JSON (seconds from opening to the first frame and to the first frame
//       by view, median ms per orbit frame and per refinement at rest) and quit.

#include <QVTKOpenGLNativeWidget.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>
#include <deque>
#include <functional>
#include <string>

#include "ui/CloudView.h"
#include "ui/MainWindow.h"
#include "ui/ObjectsPanel.h"
#include "ui/TaskRunner.h"
#include "ui/render/XDisplay.h"

int main(int argc, char** argv) {
  // Without an X server Qt's xcb platform and VTK abort the process; say so and fail instead.
  if (const std::string problem = lidarscope::ui::xDisplayProblem(); !problem.empty()) {
    std::fprintf(stderr, "lidarscope: %s\n", problem.c_str());
    return 1;
  }
  // VTK needs its OpenGL format before the application exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("LidarScope");
  QApplication::setApplicationName("LidarScope");
  QCommandLineParser parser;
  parser.setApplicationDescription("LidarScope: what the local geometry of a lidar cloud says");
  parser.addHelpOption();
  parser.addPositionalArgument("cloud", "Point cloud to open");
  const QCommandLineOption compute("compute", "Compute features and classes after opening");
  const QCommandLineOption view(
      "view", "Open an analysis view: timing, ndt-eval, scales, ellipsoids, playback or objects",
      "VIEW");
  const QCommandLineOption pick(
      "pick", "Scales view: the point to inspect (default 0); objects view: the object to select",
      "N", "0");
  const QCommandLineOption playbackMs(
      "playback-ms", "Playback view: screenshot after this long (default 1500)", "MS", "1500");
  const QCommandLineOption color("color", "Colour the view by FIELD", "FIELD");
  const QCommandLineOption screenshot("screenshot", "Save the window as PNG and quit", "PNG");
  const QCommandLineOption size("size", "Window size for --screenshot (default 1400x900)", "WxH",
                                "1400x900");
  const QCommandLineOption pointBudget(
      "point-budget", "Draw at most N points (0: every point; not remembered)", "N");
  const QCommandLineOption orbitFrames(
      "orbit-frames", "Print the window's frame times over N orbit frames as JSON and quit", "N");
  parser.addOptions(
      {compute, view, pick, playbackMs, color, screenshot, size, pointBudget, orbitFrames});
  parser.process(app);
  const QString viewName = parser.value(view);
  if (!viewName.isEmpty() &&
      !QStringList{"timing", "ndt-eval", "scales", "ellipsoids", "playback", "objects"}.contains(
          viewName)) {
    std::fprintf(stderr,
                 "unknown --view '%s' (timing, ndt-eval, scales, ellipsoids, playback, objects)\n",
                 qPrintable(viewName));
    return 2;
  }

  bool numbersOk = true;
  const qulonglong budget = parser.value(pointBudget).toULongLong(&numbersOk);
  if (parser.isSet(pointBudget) && !numbersOk) {
    std::fprintf(stderr, "--point-budget: '%s' is not a number of points\n",
                 qPrintable(parser.value(pointBudget)));
    return 2;
  }
  const int orbit = parser.value(orbitFrames).toInt(&numbersOk);
  if (parser.isSet(orbitFrames) && (!numbersOk || orbit < 1)) {
    std::fprintf(stderr, "--orbit-frames: '%s' is not a positive number of frames\n",
                 qPrintable(parser.value(orbitFrames)));
    return 2;
  }

  lidarscope::ui::MainWindow window;
  if (parser.isSet(pointBudget)) {
    window.setPointBudget(budget, false);
  }
  const QStringList size2 = parser.value(size).split('x');
  if ((parser.isSet(screenshot) || parser.isSet(orbitFrames)) && size2.size() == 2) {
    window.resize(size2[0].toInt(), size2[1].toInt());
  }
  window.show();
  const QStringList clouds = parser.positionalArguments();
  if (clouds.isEmpty()) {
    window.restoreLastSession();  // the cloud (and colouring) the last session showed, if any
    return QApplication::exec();
  }
  bool failed = false;
  int screenshotDelayMs = 1500;
  // Scripted steps, one per finished task; a step returns true when it started another task.
  std::deque<std::function<bool()>> steps;
  if (parser.isSet(compute)) {
    steps.emplace_back([&]() { return window.compute(); });
  }
  if (viewName == "timing") {
    steps.emplace_back([&]() { return window.benchmarkSupport({0.1, 0.2, 0.3, 0.4, 0.5, 0.6}); });
  } else if (viewName == "ndt-eval") {
    steps.emplace_back([&]() { return window.evaluateNdt({0.5, 1.0, 2.0}); });
  } else if (viewName == "scales") {
    steps.emplace_back([&]() { return window.selectScales(0.02); });
    steps.emplace_back([&]() {
      window.inspectPoint(parser.value(pick).toULongLong());
      return false;
    });
  } else if (viewName == "ellipsoids") {
    steps.emplace_back([&]() {
      lidarscope::ui::EllipsoidRequest request;
      request.source = lidarscope::ui::EllipsoidSource::VoxelCovariances;
      window.ellipsoidControls().setRequest(request);
      failed = !window.showEllipsoids(request);
      return false;
    });
  } else if (viewName == "objects") {
    steps.emplace_back([&]() { return window.findObjects(); });
    steps.emplace_back([&]() {
      window.objectsPanel().setMapShown(true);  // starts the map
      return window.tasks().busy();
    });
    steps.emplace_back([&]() {
      const lidarscope::core::ObjectExtraction* objects = window.objects();
      failed = objects == nullptr || objects->objects.empty();
      if (failed) {
        std::fprintf(stderr, "no objects found\n");
        return false;
      }
      std::uint32_t chosen = parser.value(pick).toUInt();
      for (const auto& object : objects->objects) {
        if (chosen == 0 && object.kind == lidarscope::core::ObjectKind::Wire) {
          chosen = object.id;
        }
      }
      window.selectObject(chosen != 0 ? chosen : objects->objects.front().id);
      return false;
    });
  } else if (viewName == "playback") {
    steps.emplace_back([&]() {
      failed = !window.startPlayback();
      screenshotDelayMs = parser.value(playbackMs).toInt();
      return false;
    });
  }
  QElapsedTimer sinceOpen;
  double firstFrameSeconds = -1.0;
  // The window's frame times, once the view's octree is built (polled: it builds on a worker).
  const auto measureFrames = [&]() {
    auto* poll = new QTimer(&window);
    QObject::connect(poll, &QTimer::timeout, &window, [&, poll]() {
      if (!window.viewIndexed()) {
        return;
      }
      poll->stop();
      window.view().refresh();
      const double refinedSeconds = static_cast<double>(sinceOpen.elapsed()) / 1000.0;
      const lidarscope::ui::OrbitTiming timing = window.view().measureOrbit(orbit);
      const lidarscope::ui::CloudScene& scene = window.view().scene();
      std::printf(
          "{\"cloud\": \"%s\", \"points\": %zu, \"point_budget\": %zu, \"drawn_points\": %zu, "
          "\"detail\": \"%s\", \"view\": [%d, %d], \"first_frame_s\": %.3f, "
          "\"refined_frame_s\": %.3f, \"frame_ms\": %.1f, \"refine_ms\": %.1f}\n",
          qPrintable(clouds.front()), scene.pointCount(), scene.pointBudget(),
          scene.drawnPointCount(), lidarscope::ui::detailModeName(scene.detailMode()),
          window.view().width(), window.view().height(), firstFrameSeconds, refinedSeconds,
          timing.frameSeconds * 1000.0, timing.refineSeconds * 1000.0);
      std::fflush(stdout);
      QApplication::exit(failed ? 1 : 0);
    });
    poll->start(20);
  };
  const auto finish = [&]() {
    if (parser.isSet(orbitFrames)) {
      measureFrames();
      return;
    }
    if (!parser.isSet(screenshot)) {
      return;
    }
    if (parser.isSet(color)) {
      window.setColorBy(parser.value(color));
    }
    // Give the view its deferred paint, then grab the whole window.
    QTimer::singleShot(screenshotDelayMs, &window, [&]() {
      const bool saved = window.grab().save(parser.value(screenshot));
      std::fprintf(stderr, "%s %s\n", saved ? "saved" : "could not save",
                   qPrintable(parser.value(screenshot)));
      QApplication::exit(saved && !failed ? 0 : 1);
    });
  };
  QObject::connect(&window.tasks(), &lidarscope::ui::TaskRunner::failed,
                   [&failed]() { failed = true; });
  QObject::connect(&window.tasks(), &lidarscope::ui::TaskRunner::idle, &window, [&]() {
    if (firstFrameSeconds < 0.0) {
      firstFrameSeconds = static_cast<double>(sinceOpen.elapsed()) / 1000.0;  // the cloud is drawn
    }
    while (!steps.empty() && !failed) {
      const auto step = std::move(steps.front());
      steps.pop_front();
      if (step()) {
        return;  // the next idle goes on
      }
    }
    finish();
  });
  sinceOpen.start();
  window.openFile(clouds.front());
  return QApplication::exec();
}
