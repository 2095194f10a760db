// The analysis views as a user drives them: support timing plots from a run in the window, NDT
// accuracy curves, the scale histogram and a picked point's support sphere and trace, and live
// playback (play, seek, stop) with the event loop responsive while it streams.

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <algorithm>
#include <numeric>

#include "core/common/Resources.h"
#include "core/ndt/OccupancyEvaluation.h"
#include "core/playback/StreamingClassifier.h"
#include "core/report/ReportTables.h"
#include "core/support/SupportTiming.h"
#include "tests/support/TestData.h"
#include "tests/ui/WindowTestSupport.h"
#include "ui/CloudView.h"
#include "ui/EllipsoidControls.h"
#include "ui/MainWindow.h"
#include "ui/ParametersPanel.h"
#include "ui/PlaybackController.h"
#include "ui/PlaybackPanel.h"
#include "ui/TaskRunner.h"
#include "ui/plots/CsvTable.h"
#include "ui/plots/PlotBuilders.h"
#include "ui/plots/PlotsPanel.h"

namespace lidarscope::ui {
namespace {

using windowtest::computeWithThresholds;
using windowtest::openScene;
using windowtest::waitIdle;
using windowtest::waitUntil;

const PlotSeries& seriesNamed(const Plot& plot, const std::string& name) {
  for (const PlotSeries& s : plot.series) {
    if (s.name == name) return s;
  }
  throw std::runtime_error("no series " + name + " in " + plot.id);
}

std::string sample(const std::string& name) { return core::samplePath(name); }

TEST(AnalysisViews, SupportTimingPlotsShowTheCoresReadsAndGaps) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openScene(window));
  ASSERT_TRUE(computeWithThresholds(window));
  ASSERT_TRUE(window.benchmarkSupport({0.2, 0.4}));
  ASSERT_TRUE(waitIdle(window));
  const Plot* reads = window.plots().findPlot("support-reads");
  ASSERT_NE(reads, nullptr) << window.statusText().toStdString();
  ASSERT_NE(window.plots().findPlot("gaps-x"), nullptr);
  EXPECT_EQ(window.plots().currentPlot()->id, "support-time") << "the seed's figure is shown first";
  // The same run in the core on the window's grid: reads per voxel do not depend on timing.
  core::SupportTimingOptions options;
  options.radii = {0.2, 0.4};
  const auto timings = core::timeSupportMethods(window.analysis()->run->grid(), options);
  for (const core::SupportTiming& t : timings) {
    const PlotSeries& s = seriesNamed(*reads, std::string(core::methodName(t.method)));
    EXPECT_NEAR(s.y[t.radius < 0.3 ? 0 : 1], t.stats.readsPerVoxel(), 0.005) << s.name;
  }
}

TEST(AnalysisViews, NdtAccuracyCurvesComeFromTheEvaluation) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openScene(window));
  EXPECT_FALSE(window.evaluateNdt({1.0}, 3)) << "a PLY without a sensor position";
  EXPECT_TRUE(window.statusText().contains("sensor position")) << window.statusText().toStdString();
  ASSERT_TRUE(window.evaluateNdt({2.0}, 3, Eigen::Vector3d(4, 4, 2)))
      << "a sensor position given instead";
  ASSERT_TRUE(waitUntil([&]() { return !window.tasks().busy(); }, 120000));
  ASSERT_NE(window.plots().findPlot("ndt-roc"), nullptr);
  ASSERT_TRUE(window.openFile(QString::fromStdString(sample("room_scan1.pcd"))));
  ASSERT_TRUE(waitIdle(window));
  ASSERT_TRUE(window.evaluateNdt({1.0}, 3));
  ASSERT_TRUE(waitUntil([&]() { return !window.tasks().busy(); }, 120000));
  const Plot* roc = window.plots().findPlot("ndt-roc");
  ASSERT_NE(roc, nullptr) << window.statusText().toStdString();
  ASSERT_NE(window.plots().findPlot("ndt-accuracy"), nullptr);
  ASSERT_NE(window.plots().findPlot("ndt-precision"), nullptr);
  EXPECT_EQ(roc->series.size(), 4U) << "grid, octree, interpolated, OctoMap at 1 m";
  core::OccupancyEvaluationOptions options;
  options.cellSizes = {1.0};
  options.folds = 3;
  const core::PointCloud& cloud = *window.loaded()->cloud;
  const auto report = core::evaluateOccupancy(cloud, *cloud.sensorOrigin, options);
  const Plot expected = rocPlot(CsvTable::parse(core::rocCsv(report), "roc"));
  for (const PlotSeries& s : expected.series) {
    EXPECT_EQ(seriesNamed(*roc, s.name).y, s.y) << s.name << ": the core's curve, point for point";
  }
}

TEST(AnalysisViews, ScalesGetAHistogramAndAPickedPointItsSphereAndTrace) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openScene(window));
  ASSERT_TRUE(window.selectScales(0.02));
  ASSERT_TRUE(waitIdle(window));
  const Plot* histogram = window.plots().findPlot("scale-histogram");
  ASSERT_NE(histogram, nullptr) << window.statusText().toStdString();
  const core::PointCloud& cloud = *window.loaded()->cloud;
  const auto& radius = cloud.field("scale_radius");
  std::size_t chosen = 0;
  for (std::size_t p = 0; p < cloud.size(); ++p) chosen += radius.valueAsDouble(p) > 0.0 ? 1 : 0;
  const auto& bars = histogram->series[0].y;
  EXPECT_DOUBLE_EQ(std::accumulate(bars.begin(), bars.end(), 0.0), static_cast<double>(chosen));

  window.inspectPoint(100);
  EXPECT_TRUE(window.view().scene().supportSphereVisible());
  EXPECT_TRUE(window.inspectorText().contains("Chosen scale: radius"))
      << window.inspectorText().toStdString();
  const Plot* trace = window.plots().currentPlot();
  ASSERT_NE(trace, nullptr);
  ASSERT_EQ(trace->id, "scale-trace");
  // The whole-cloud selection records the same iterations for that point.
  core::ScaleParameters parameters;
  parameters.mitra.sensorNoise = 0.02;
  parameters.tracePoints = {100};
  const auto result = core::selectScales(cloud, parameters);
  const PlotSeries& used = seriesNamed(*trace, "k used, point 100");
  ASSERT_EQ(used.y.size(), result.traces[0].size());
  for (std::size_t i = 0; i < used.y.size(); ++i) EXPECT_EQ(used.y[i], result.traces[0][i].k);
  EXPECT_NEAR(radius.valueAsDouble(100), result.scales[100].radius, 1e-6);
  window.inspectPoint(std::nullopt);
  EXPECT_FALSE(window.view().scene().supportSphereVisible());
}

TEST(AnalysisViews, VoxelCovariancesAreDrawnAndRestyledWithoutARebuild) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openScene(window));
  EllipsoidRequest request;
  request.source = EllipsoidSource::VoxelCovariances;
  EXPECT_FALSE(window.showEllipsoids(request)) << "no features yet";
  ASSERT_TRUE(computeWithThresholds(window));
  ASSERT_TRUE(window.showEllipsoids(request));
  const auto& features = window.analysis()->run->features();
  const auto valid = static_cast<std::size_t>(std::count_if(
      features.begin(), features.end(), [](const core::EigenFeature& f) { return f.valid; }));
  const CloudScene& scene = window.view().scene();
  ASSERT_EQ(scene.ellipsoidCount(), valid);
  const Eigen::Vector3d before = scene.ellipsoids().drawnRadii(0);
  const auto colourBefore = scene.ellipsoids().drawnColour(0);
  // The toolbar's sigma and colour act on what is drawn.
  QDoubleSpinBox* sigma = nullptr;
  for (auto* spin : window.ellipsoidControls().findChildren<QDoubleSpinBox*>()) {
    if (spin->prefix().startsWith(QStringLiteral("σ"))) sigma = spin;
  }
  ASSERT_NE(sigma, nullptr);
  sigma->setValue(2.0);
  EXPECT_NEAR(scene.ellipsoids().drawnRadii(0).x(), 2.0 * before.x(), 1e-9);
  EXPECT_FALSE(window.tasks().busy()) << "restyling needs no background run";
  auto* colour = window.ellipsoidControls().findChildren<QComboBox*>().back();
  colour->setCurrentText(QStringLiteral("points"));
  EXPECT_NE(scene.ellipsoids().drawnColour(0), colourBefore) << "coloured by support points now";
  // Point colours: each voxel's ellipsoid takes its points' mean colour, here their class.
  window.setColorBy(QStringLiteral("class"));
  colour->setCurrentText(QStringLiteral("point colours"));
  const core::EigenFeature* first = &*std::find_if(
      features.begin(), features.end(), [](const core::EigenFeature& f) { return f.valid; });
  const auto voxel = static_cast<std::size_t>(first - features.data());
  const auto& labels = window.analysis()->classes().label;
  EXPECT_EQ(scene.ellipsoids().drawnColour(0), classColor(labels[voxel]))
      << "a voxel's points all share its class";
  request.source = EllipsoidSource::None;
  window.showEllipsoids(request);
  EXPECT_EQ(scene.ellipsoidCount(), 0U);
}

TEST(AnalysisViews, OpeningAnotherCloudClearsTheLastOnesViews) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openScene(window));
  ASSERT_TRUE(computeWithThresholds(window));
  ASSERT_TRUE(window.benchmarkSupport({0.2, 0.4}));
  ASSERT_TRUE(waitIdle(window));
  EllipsoidRequest request;
  request.source = EllipsoidSource::VoxelCovariances;
  ASSERT_TRUE(window.showEllipsoids(request));
  const CloudScene& scene = window.view().scene();
  ASSERT_FALSE(window.plots().plots().empty());
  ASSERT_GT(scene.ellipsoidCount(), 0U);
  auto* plotsDock = window.findChild<QDockWidget*>(QStringLiteral("plots"));
  ASSERT_NE(plotsDock, nullptr);
  ASSERT_TRUE(plotsDock->isVisible());

  ASSERT_TRUE(window.openFile(QString::fromStdString(sample("room_scan1.pcd"))));
  ASSERT_TRUE(waitIdle(window));
  EXPECT_EQ(window.analysis(), nullptr);
  EXPECT_TRUE(window.plots().plots().empty()) << "the timing plots were of the other cloud";
  EXPECT_EQ(window.plots().currentPlot(), nullptr);
  EXPECT_FALSE(plotsDock->isVisible());
  EXPECT_EQ(scene.ellipsoidCount(), 0U) << "the covariances were of the other cloud";
}

TEST(AnalysisViews, PlaybackStreamsSeeksAndEndsWithTheBatchClasses) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(
      window.openFile(QString::fromStdString(sample("oakland_part3_am_excerpt.xyz_label_conf"))));
  ASSERT_TRUE(waitIdle(window));
  ASSERT_TRUE(window.startPlayback()) << window.statusText().toStdString();
  PlaybackController* playback = window.playback();
  ASSERT_NE(playback, nullptr);
  playback->setSpeed(0.0);  // as fast as possible
  const std::size_t total = window.loaded()->cloud->size();
  ASSERT_TRUE(
      waitUntil([&]() { return playback->frame().position == total && !playback->busy(); }, 60000));
  EXPECT_EQ(window.view().scene().visiblePoints(), total);
  EXPECT_FALSE(playback->playing()) << "stops at the end";
  // The colours are the classes of a streaming classifier fed the same chunks.
  const core::PointCloud& cloud = *window.loaded()->cloud;
  core::MixtureModel model = core::MixtureModel::load(core::mixturesModelPath());
  core::StreamingClassifier engine(window.parameters().analysisSettings(),
                                   core::SupportMethod::Incremental, model);
  for (std::size_t begin = 0; begin < total; begin += 1000) {
    const std::size_t n = std::min<std::size_t>(1000, total - begin);
    engine.ingest(cloud.x().data() + begin, cloud.y().data() + begin, cloud.z().data() + begin, n);
  }
  const auto& rgb = playback->frame().colors.rgb;
  std::size_t mismatched = 0;
  for (std::size_t p = 0; p < total; ++p) {
    const Rgb c = classColor(engine.classes().label[engine.grid().pointVoxel()[p]]);
    mismatched +=
        std::equal(c.begin(), c.end(), rgb.begin() + static_cast<std::ptrdiff_t>(3 * p)) ? 0 : 1;
  }
  EXPECT_EQ(mismatched, 0U);
  const Plot* latency = window.plots().findPlot("latency");
  ASSERT_NE(latency, nullptr);
  EXPECT_NEAR(latency->series[0].y.back(),
              100.0 * static_cast<double>(playback->frame().classifiedVoxels) /
                  static_cast<double>(playback->frame().voxels),
              1e-9);
  EXPECT_TRUE(window.playbackPanel().statusText().contains("t90"))
      << window.playbackPanel().statusText().toStdString();

  playback->seek(10000);  // backward: replays from the start
  ASSERT_TRUE(
      waitUntil([&]() { return !playback->busy() && playback->frame().position == 10000; }));
  EXPECT_EQ(window.view().scene().visiblePoints(), 10000U);
  EXPECT_LT(playback->frame().voxels, engine.grid().voxelCount());
  window.stopPlayback();
  EXPECT_EQ(window.playback(), nullptr);
  EXPECT_EQ(window.view().scene().visiblePoints(), total) << "the whole cloud again";
}

TEST(AnalysisViews, ThePlaybackDockStartsWithItsRateAndUpdateMethod) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(
      window.openFile(QString::fromStdString(sample("oakland_part3_am_excerpt.xyz_label_conf"))));
  ASSERT_TRUE(waitIdle(window));
  PlaybackPanel& panel = window.playbackPanel();
  QComboBox* method = nullptr;
  for (auto* combo : panel.findChildren<QComboBox*>()) {
    if (combo->findText(QStringLiteral("default-scan")) >= 0) method = combo;
  }
  ASSERT_NE(method, nullptr);
  method->setCurrentIndex(method->findText(QStringLiteral("default-scan")));
  EXPECT_EQ(panel.method(), core::SupportMethod::DefaultScan);
  QPushButton* start = nullptr;
  for (auto* button : panel.findChildren<QPushButton*>()) {
    if (button->text() == QStringLiteral("Start")) start = button;
  }
  ASSERT_NE(start, nullptr);
  start->click();
  ASSERT_NE(window.playback(), nullptr) << window.statusText().toStdString();
  EXPECT_TRUE(window.statusText().contains("(default-scan update)"))
      << window.statusText().toStdString();
  EXPECT_FALSE(start->isEnabled()) << "one playback at a time";
  window.playback()->setSpeed(0.0);
  ASSERT_TRUE(waitUntil(
      [&]() { return window.playback()->frame().position == window.loaded()->cloud->size(); }));
  EXPECT_EQ(window.playback()->frame().largestChunk, 1000U) << "fixed chunks";
  window.stopPlayback();
  EXPECT_TRUE(start->isEnabled());
  // Adaptive chunks at a rate no engine keeps up with: the updates take the backlog.
  QCheckBox* adaptive = panel.findChild<QCheckBox*>();
  ASSERT_NE(adaptive, nullptr);
  adaptive->setChecked(true);
  EXPECT_TRUE(panel.adaptiveChunks());
  panel.findChild<QSpinBox*>()->setValue(10000000);
  start->click();
  ASSERT_NE(window.playback(), nullptr) << window.statusText().toStdString();
  EXPECT_TRUE(window.statusText().contains("adaptive chunks")) << window.statusText().toStdString();
  EXPECT_FALSE(adaptive->isEnabled());
  window.playback()->setSpeed(0.0);
  ASSERT_TRUE(waitUntil(
      [&]() { return window.playback()->frame().position == window.loaded()->cloud->size(); }));
  EXPECT_GT(window.playback()->frame().largestChunk, 1000U);
  EXPECT_TRUE(panel.statusText().contains("largest chunk")) << panel.statusText().toStdString();
  window.stopPlayback();
}

TEST(AnalysisViews, EventLoopStaysResponsiveWhilePlaybackStreams) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(
      window.openFile(QString::fromStdString(sample("oakland_part3_am_excerpt.xyz_label_conf"))));
  ASSERT_TRUE(waitIdle(window));
  QElapsedTimer settle;
  settle.start();
  waitUntil([&settle]() { return settle.elapsed() > 1000; });
  // A quarter of the seed's 100,000 points/s: the 30,000-point excerpt lasts about 1.2 s.
  QElapsedTimer sincePlay;
  sincePlay.start();
  ASSERT_TRUE(window.startPlayback(100000.0));
  window.playback()->setSpeed(0.25);
  // The docks' first layout and paint happen once, when playback starts: measure the stream.
  QElapsedTimer clock;
  clock.start();
  waitUntil([&clock]() { return clock.elapsed() > 300; });
  windowtest::EventLoopGapMeter meter;
  meter.start();
  waitUntil([&meter]() { return meter.elapsed() > 600; });
  meter.stop();
  const qint64 worstGap = meter.worstGap();
  const std::size_t position = window.playback()->frame().position;
  // Real time: the sensor's points are due from Play on, a stall included. Slack of three
  // 1,000-point chunks: steps end on chunk boundaries and a frame lands up to a tick late.
  const double due = 25.0 * static_cast<double>(sincePlay.elapsed());
  std::printf(
      "playback: %zu points after %lld ms at 25,000 points/s (due %.0f), worst event-loop gap %lld "
      "ms\n",
      position, static_cast<long long>(sincePlay.elapsed()), due, static_cast<long long>(worstGap));
  EXPECT_GT(static_cast<double>(position), std::min(0.6 * due, 25000.0))
      << "the stream kept up with the rate";
  EXPECT_LT(static_cast<double>(position), due + 3000.0) << "and went no faster";
  EXPECT_LT(worstGap, 150) << "longest event-loop stall (ms) while streaming (typically 40-70)";
}

}  // namespace
}  // namespace lidarscope::ui
