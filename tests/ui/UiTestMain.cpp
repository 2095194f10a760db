// GoogleTest main with a QApplication (the window tests need an event loop and, for the VTK view,
// an X display: ctest runs this binary on a private Xvfb, tests/support/with-xvfb.sh).

#include <QVTKOpenGLNativeWidget.h>
#include <gtest/gtest.h>

#include <QApplication>
#include <QSurfaceFormat>

int main(int argc, char** argv) {
  qputenv("LIDARSCOPE_NO_DIALOGS", "1");
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("LidarScopeTests");
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
