// The window on 20 million points (issue 25): opening, indexing for the view and Compute run off
// the GUI thread, so the event loop never stalls for long; the view then draws by level of
// detail within the point budget, and zoomed in on one metre it draws every point there.

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QElapsedTimer>
#include <QRadioButton>
#include <cstdio>

#include "core/io/CloudIo.h"
#include "core/pipeline/FeaturePipeline.h"
#include "tests/support/TestData.h"
#include "tests/support/TiledOakland.h"
#include "tests/ui/WindowTestSupport.h"
#include "ui/CloudView.h"
#include "ui/MainWindow.h"
#include "ui/ParametersPanel.h"
#include "ui/TaskRunner.h"

namespace lidarscope::ui {
namespace {

using windowtest::waitUntil;

TEST(BigCloudWindow, TwentyMillionPointsOpenIndexAndComputeWithoutStallingTheWindow) {
  std::string path;
  {
    const core::PointCloud cloud = test::tiledOakland(20000000, 3, 6);
    if (cloud.empty()) {
      GTEST_SKIP() << "the Oakland blocks of ../shared/data/oakland are missing";
    }
    path = test::makeTempDir() + "/oakland20m.las";
    core::io::writeCloud(path, cloud);
  }
  MainWindow window;
  window.resize(1280, 800);
  window.show();
  window.setPointBudget(1000000);
  constexpr int kTimeoutMs = 180000;
  // The window is up and drawn (its GL context made) before a user opens a file.
  QElapsedTimer settle;
  settle.start();
  waitUntil([&settle]() { return settle.elapsed() > 1000; });

  // Reading (on the worker), then the first frame and colours (the GUI thread applies them),
  // then the octree (on a worker again) and the first frame by view.
  windowtest::EventLoopGapMeter meter;
  meter.start();
  qint64 readMs = -1;
  qint64 readGap = 0;
  const auto readDone = QObject::connect(&window.tasks(), &TaskRunner::workDone, [&]() {
    readMs = meter.elapsed();
    readGap = meter.worstGapSoFar();
  });
  ASSERT_TRUE(window.openFile(QString::fromStdString(path)));
  ASSERT_TRUE(waitUntil([&]() { return !window.tasks().busy(); }, kTimeoutMs));
  QObject::disconnect(readDone);
  const qint64 firstFrameMs = meter.elapsed();
  ASSERT_NE(window.loaded(), nullptr) << window.statusText().toStdString();
  windowtest::EventLoopGapMeter indexMeter;
  indexMeter.start();
  ASSERT_TRUE(waitUntil([&]() { return window.viewIndexed(); }, kTimeoutMs));
  const qint64 indexedMs = firstFrameMs + indexMeter.elapsed();
  const qint64 indexGap = indexMeter.worstGapSoFar();
  CloudScene& scene = window.view().scene();
  window.view().refresh();
  EXPECT_EQ(scene.detailMode(), DetailMode::Hierarchy);
  EXPECT_LE(scene.drawnPointCount(), 1000000U);
  EXPECT_NE(window.detailText().indexOf(QStringLiteral("20,000,000")), -1)
      << window.detailText().toStdString();

  window.parameters().thresholdsChoice()->setChecked(true);
  QElapsedTimer compute;
  compute.start();
  windowtest::EventLoopGapMeter computeMeter;
  computeMeter.start();
  ASSERT_TRUE(window.compute());
  qint64 jobMs = -1;
  qint64 computeGap = 0;
  QObject::connect(&window.tasks(), &TaskRunner::workDone, [&]() {
    jobMs = computeMeter.elapsed();
    computeGap = computeMeter.worstGapSoFar();
  });
  ASSERT_TRUE(waitUntil([&]() { return !window.tasks().busy(); }, kTimeoutMs));
  computeMeter.stop();
  ASSERT_NE(window.analysis(), nullptr) << window.statusText().toStdString();
  std::printf(
      "20M points: read in %lld ms (worst event-loop gap %lld ms), first frame at %lld ms, by view "
      "at %lld ms (worst gap while indexing %lld ms); Compute %lld ms on the worker (worst gap "
      "%lld "
      "ms), applied in %lld ms\n",
      static_cast<long long>(readMs), static_cast<long long>(readGap),
      static_cast<long long>(firstFrameMs), static_cast<long long>(indexedMs),
      static_cast<long long>(indexGap), static_cast<long long>(jobMs),
      static_cast<long long>(computeGap), static_cast<long long>(compute.elapsed() - jobMs));
  // While a worker reads or computes, the loop runs (typically 20-50 ms; up to about 110 ms with
  // the other tests beside it). Applying a result on the GUI thread is apart, and bounded so that
  // work moved onto it (colouring 20M points, uploading them all) fails: the first frame of a
  // million drawn points (0.8-1.7 s in Mesa, once), the first frame by view once the octree is
  // built (selection and upload, 0.4-0.7 s), Compute's colours (0.6-1 s).
  EXPECT_LT(readGap, 300) << "worst stall (ms) while the cloud was read";
  EXPECT_LT(computeGap, 300) << "worst stall (ms) while Compute ran";
  EXPECT_LT(indexGap, 1500) << "worst stall (ms) while the view's octree was built and shown";
  EXPECT_LT(firstFrameMs - readMs, 3000) << "the first frame and colours on the GUI thread";

  // Zoomed in on one metre of a sidewalk: every point there is drawn.
  const core::PointCloud& shown = *window.analysis()->cloud;
  const Eigen::Vector3f centre = shown.localPoint(shown.size() / 2);
  vtkCamera* camera = scene.renderer()->GetActiveCamera();
  camera->SetFocalPoint(centre.x(), centre.y(), centre.z());
  camera->SetPosition(centre.x() - 1.0, centre.y() - 1.0, centre.z() + 1.2);
  camera->SetViewUp(0.0, 0.0, 1.0);
  window.view().refresh();
  std::size_t inside = 0;
  for (std::size_t p = 0; p < shown.size(); ++p) {
    inside += (shown.localPoint(p) - centre).cwiseAbs().maxCoeff() <= 0.5F ? 1U : 0U;
  }
  std::size_t drawnInside = 0;
  for (std::size_t d = 0; d < scene.drawnPointCount(); ++d) {
    const Eigen::Vector3f p = shown.localPoint(scene.cloudIndex(d));
    drawnInside += (p - centre).cwiseAbs().maxCoeff() <= 0.5F ? 1U : 0U;
  }
  EXPECT_GT(inside, 10U);
  EXPECT_EQ(drawnInside, inside) << "every point of the 1 m cube around the view's centre";
}

TEST(BigCloudWindow, ComputeInTilesGivesTheWholeGridsFeaturesAndClasses) {
  // Above kTiledComputePoints the window computes in tiles: the same features, voxel by voxel.
  std::string path;
  {
    const core::PointCloud cloud = test::tiledOakland(kTiledComputePoints + 500000, 3, 3);
    if (cloud.empty()) {
      GTEST_SKIP() << "the Oakland blocks of ../shared/data/oakland are missing";
    }
    path = test::makeTempDir() + "/oakland4m.las";
    core::io::writeCloud(path, cloud);
  }
  MainWindow window;
  window.show();
  ASSERT_TRUE(window.openFile(QString::fromStdString(path)));
  ASSERT_TRUE(waitUntil([&]() { return !window.tasks().busy(); }, 120000));
  window.parameters().thresholdsChoice()->setChecked(true);
  ASSERT_TRUE(window.compute());
  ASSERT_TRUE(waitUntil([&]() { return !window.tasks().busy(); }, 120000));
  const Analysis* analysis = window.analysis();
  ASSERT_NE(analysis, nullptr) << window.statusText().toStdString();
  EXPECT_FALSE(analysis->run->grid().hasMoments()) << "computed in tiles";

  core::FeatureRun whole;
  whole.run(*window.loaded()->cloud, analysis->settings);
  const auto& tiled = analysis->run->features();
  ASSERT_EQ(tiled.size(), whole.features().size());
  std::size_t different = 0;
  for (std::size_t v = 0; v < tiled.size(); ++v) {
    different += tiled[v].supportPoints != whole.features()[v].supportPoints ||
                         tiled[v].valid != whole.features()[v].valid ||
                         tiled[v].lambda[0] != whole.features()[v].lambda[0]
                     ? 1U
                     : 0U;
  }
  EXPECT_EQ(different, 0U) << "voxels whose features differ from the whole grid's";
  // And the classes the view colours by are those of the voxels.
  const core::PointField& classes = analysis->cloud->field("class");
  std::vector<std::byte> scratch;
  const auto* perPoint =
      reinterpret_cast<const std::uint8_t*>(classes.range(0, classes.size(), scratch));
  const auto& pointVoxel = analysis->run->grid().pointVoxel();
  std::size_t wrong = 0;
  for (std::size_t p = 0; p < classes.size(); ++p) {
    wrong += perPoint[p] != analysis->classes().label[pointVoxel[p]] ? 1U : 0U;
  }
  EXPECT_EQ(wrong, 0U);
}

}  // namespace
}  // namespace lidarscope::ui
