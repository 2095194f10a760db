// lidarscope: the desktop application.
//   lidarscope [CLOUD]                                   open CLOUD (or nothing)
//   lidarscope CLOUD --compute [--color FIELD] --screenshot PNG [--size WxH]
//       open, optionally compute features and classes, save a picture of the whole window, quit
//       (how docs/ screenshots are made; exit code 1 when something failed).

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>

#include "ui/MainWindow.h"
#include "ui/TaskRunner.h"

int main(int argc, char** argv) {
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
  const QCommandLineOption color("color", "Colour the view by FIELD", "FIELD");
  const QCommandLineOption screenshot("screenshot", "Save the window as PNG and quit", "PNG");
  const QCommandLineOption size("size", "Window size for --screenshot (default 1400x900)", "WxH", "1400x900");
  parser.addOptions({compute, color, screenshot, size});
  parser.process(app);

  lidarscope::ui::MainWindow window;
  const QStringList size2 = parser.value(size).split('x');
  if (parser.isSet(screenshot) && size2.size() == 2) {
    window.resize(size2[0].toInt(), size2[1].toInt());
  }
  window.show();
  const QStringList clouds = parser.positionalArguments();
  if (clouds.isEmpty()) {
    window.restoreLastSession();  // the cloud (and colouring) the last session showed, if any
    return QApplication::exec();
  }
  bool failed = false;
  // Scripted steps run one after another as each task finishes.
  QObject::connect(&window.tasks(), &lidarscope::ui::TaskRunner::failed, [&failed]() { failed = true; });
  QObject::connect(&window.tasks(), &lidarscope::ui::TaskRunner::idle, &window, [&]() {
    static int step = 0;
    ++step;
    if (step == 1 && parser.isSet(compute) && !failed) {
      window.compute();
      return;
    }
    if (!parser.isSet(screenshot)) {
      return;
    }
    if (parser.isSet(color)) {
      window.setColorBy(parser.value(color));
    }
    // Give the view its deferred paint, then grab the whole window.
    QTimer::singleShot(1500, &window, [&]() {
      const bool saved = window.grab().save(parser.value(screenshot));
      std::fprintf(stderr, "%s %s\n", saved ? "saved" : "could not save", qPrintable(parser.value(screenshot)));
      QApplication::exit(saved && !failed ? 0 : 1);
    });
  });
  window.openFile(clouds.front());
  return QApplication::exec();
}
