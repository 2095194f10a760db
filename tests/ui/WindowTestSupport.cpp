#include "tests/ui/WindowTestSupport.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QRadioButton>
#include <algorithm>

#include "core/io/CloudIo.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"
#include "ui/MainWindow.h"
#include "ui/ParametersPanel.h"
#include "ui/TaskRunner.h"

namespace lidarscope::ui::windowtest {

using namespace lidarscope::test;

bool waitUntil(const std::function<bool()>& done, int timeoutMs) {
  QElapsedTimer clock;
  clock.start();
  while (!done() && clock.elapsed() < timeoutMs) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  return done();
}

EventLoopGapMeter::EventLoopGapMeter() {
  QObject::connect(&m_ticker, &QTimer::timeout, [this]() {
    const qint64 now = m_clock.elapsed();
    if (now - m_last > m_worst) {
      m_worst = now - m_last;
      m_worstEnd = now;
    }
    m_last = now;
  });
}

void EventLoopGapMeter::start() {
  m_clock.start();
  m_last = 0;
  m_worst = 0;
  m_worstEnd = 0;
  m_ticker.start(5);
}

qint64 EventLoopGapMeter::worstGapSoFar() const {
  return std::max(m_worst, m_clock.elapsed() - m_last);
}

bool waitIdle(MainWindow& window) {
  return waitUntil([&window]() { return !window.tasks().busy(); });
}

std::string writeScene(const std::string& dir, std::size_t scale) {
  core::PointCloud scene = flatGround(20000 * scale, 8, 8, 0.005, 101);
  const core::PointCloud wire = noisySegment(4000 * scale, 6.0, 0.005, 102);
  const core::PointCloud bush = uniformBall(6000 * scale, 0.8, 103);
  for (std::size_t i = 0; i < wire.size(); ++i) {
    scene.x().push_back(wire.x()[i] + 4.0F);
    scene.y().push_back(wire.y()[i] + 4.0F);
    scene.z().push_back(wire.z()[i] + 3.0F);
  }
  for (std::size_t i = 0; i < bush.size(); ++i) {
    scene.x().push_back(bush.x()[i] + 2.0F);
    scene.y().push_back(bush.y()[i] + 2.0F);
    scene.z().push_back(bush.z()[i] + 1.0F);
  }
  const std::string path = dir + "/scene.ply";
  core::io::writeCloud(path, scene);
  return path;
}

bool openScene(MainWindow& window) {
  return window.openFile(QString::fromStdString(writeScene(makeTempDir()))) && waitIdle(window);
}

bool computeWithThresholds(MainWindow& window) {
  window.parameters().thresholdsChoice()->setChecked(true);
  return window.compute() && waitIdle(window);
}

std::size_t countClass(const core::PointCloud& cloud, std::uint8_t label) {
  // The window's classes are computed fields (per voxel): read them as a writer does.
  const core::PointField& classes = cloud.field("class");
  std::vector<std::byte> scratch;
  const auto* values =
      reinterpret_cast<const std::uint8_t*>(classes.range(0, cloud.size(), scratch));
  return static_cast<std::size_t>(std::count(values, values + cloud.size(), label));
}

}  // namespace lidarscope::ui::windowtest
