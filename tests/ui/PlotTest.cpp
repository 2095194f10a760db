// The analysis plots: the CSV tables parse with clear errors, the plots carry the core's numbers
// (timings' reads, gap histograms, ROC curves, latencies, scales, traces), the charts draw those
// points, export writes PNG / SVG / CSV atomically, and each plot type matches its baseline image.

#include <gtest/gtest.h>

#include <QFile>
#include <QFontMetrics>
#include <QGraphicsScene>
#include <QImage>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numeric>
#include <optional>
#include <set>

#include "core/common/Error.h"
#include "core/grid/VoxelGrid.h"
#include "core/ndt/OccupancyEvaluation.h"
#include "core/report/ReportTables.h"
#include "core/support/SupportTiming.h"
#include "tests/support/ImageComparison.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"
#include "ui/plots/CsvTable.h"
#include "ui/plots/PlotBuilders.h"
#include "ui/plots/PlotChart.h"

namespace lidarscope::ui {
namespace {

const PlotSeries& seriesNamed(const Plot& plot, const std::string& name) {
  for (const PlotSeries& s : plot.series) {
    if (s.name == name) return s;
  }
  throw std::runtime_error("no series " + name + " in " + plot.id);
}

TEST(CsvTable, NamesTheFileLineAndColumnOfBadCells) {
  const CsvTable table = CsvTable::parse("a,b\n1,2\n3,x\n", "t.csv");
  EXPECT_EQ(table.rows(), 2U);
  EXPECT_EQ(table.number(0, table.column("b")), 2.0);
  try {
    table.number(1, 1);
    FAIL() << "x is not a number";
  } catch (const core::IoError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("t.csv"), std::string::npos) << message;
    EXPECT_NE(message.find("row 3"), std::string::npos) << message;
    EXPECT_NE(message.find("'b'"), std::string::npos) << message;
  }
  EXPECT_THROW(CsvTable::parse("a,b\n1,2,3\n", "ragged.csv"), core::IoError);
  EXPECT_THROW(CsvTable::parse("\n\n", "empty.csv"), core::IoError);
  EXPECT_THROW(table.column("c"), core::IoError);
  EXPECT_THROW(plotsFromTable(table), core::IoError) << "not one of the CLI's tables";
  EXPECT_THROW(CsvTable::read("/nonexistent/table.csv"), core::IoError);
}

// The same table the CLI writes, from a real timing run: reads, reuse and gaps are exact.
TEST(PlotBuilders, SupportPlotsCarryTheTimingRunsNumbers) {
  const core::PointCloud ground = lidarscope::test::flatGround(20000, 8, 8, 0.01, 301);
  core::VoxelGrid grid(0.1);
  grid.build(ground);
  core::SupportTimingOptions options;
  options.radii = {0.2, 0.4};
  options.threads = 1;
  const auto timings = core::timeSupportMethods(grid, options);
  ASSERT_EQ(timings.size(), 8U);
  const auto plots = plotsFromTable(CsvTable::parse(core::supportTimingCsv(timings), "timings"));
  ASSERT_EQ(plots.size(), 3U);
  EXPECT_EQ(plots[0].id, "support-time");
  const Plot& reads = plots[1];
  EXPECT_TRUE(reads.logY);
  ASSERT_EQ(reads.series.size(), 4U);
  for (const core::SupportTiming& t : timings) {
    const PlotSeries& s = seriesNamed(reads, std::string(core::methodName(t.method)));
    const std::size_t i = t.radius < 0.3 ? 0 : 1;
    EXPECT_DOUBLE_EQ(s.x[i], t.radius);
    EXPECT_NEAR(s.y[i], t.stats.readsPerVoxel(), 0.005);
    EXPECT_NEAR(seriesNamed(plots[2], s.name).y[i], t.stats.reuseFraction(), 5e-5);
  }
  EXPECT_DOUBLE_EQ(seriesNamed(reads, "direct").y[1], 729.0) << "k^3 reads at 0.4 m";

  const auto gaps = plotsFromTable(CsvTable::parse(core::gapHistogramCsv(timings), "gaps"));
  ASSERT_EQ(gaps.size(), 3U) << "one per scan axis";
  EXPECT_EQ(gaps[0].id, "gaps-x");
  const core::SupportTiming& scan = timings[5];  // default scan at 0.4 m
  ASSERT_EQ(scan.method, core::SupportMethod::DefaultScan);
  const auto& bins = scan.stats.gapHistogram[0];
  const double total = std::accumulate(bins.begin(), bins.end(), 0.0);
  const PlotSeries& bars = gaps[0].series[0];
  EXPECT_EQ(bars.name.rfind("default", 0), 0U);
  double shown = 0.0;
  for (std::size_t i = 0; i < bars.x.size(); ++i) {
    EXPECT_NEAR(bars.y[i],
                100.0 * static_cast<double>(bins[static_cast<std::size_t>(bars.x[i])]) / total,
                1e-9);
    shown += bars.y[i];
  }
  EXPECT_NEAR(shown + 100.0 * static_cast<double>(bins.back()) / total, 100.0, 1e-9)
      << "every voxel in a bar or 'none'";
}

TEST(PlotChart, ManyRocCurvesGetAKeyOfModelsAndCellsInFull) {
  // Four models x four cells: sixteen curves, which a legend of one entry each cannot hold.
  const auto rocOf = [](const std::vector<std::string>& models) {
    std::string csv = "model,cell,threshold,tpr,fpr\n";
    for (const std::string& model : models) {
      for (const std::string cell : {"0.5", "1", "2", "4"}) {
        csv += model + "," + cell + ",0,1,1\n" + model + "," + cell + ",0.5,0.7,0.2\n" + model +
               "," + cell + ",1,0,0\n";
      }
    }
    return rocPlot(CsvTable::parse(csv, "roc"));
  };
  const Plot roc = rocOf({"ndt-grid", "ndt-octree", "ndt-interpolated", "octomap"});
  ASSERT_EQ(roc.series.size(), 16U);
  QGraphicsScene scene;
  QtCharts::QChart* chart = buildChart(roc);
  scene.addItem(chart);
  chart->setGeometry(0, 0, 800, 420);
  QtCharts::QLegend* legend = chart->legend();
  EXPECT_EQ(legend->markerShape(), QtCharts::QLegend::MarkerShapeFromSeries);
  // The key: each model once in its colour, each cell size once in its dash.
  std::vector<std::string> names;
  std::set<QRgb> colours;
  std::set<int> dashes;
  for (QtCharts::QLegendMarker* marker : legend->markers()) {
    if (!marker->isVisible()) {
      continue;
    }
    names.push_back(marker->label().toStdString());
    const auto* line = qobject_cast<QtCharts::QLineSeries*>(marker->series());
    ASSERT_NE(line, nullptr);
    EXPECT_EQ(line->count(), 0) << "key entries draw no curve";
    if (names.size() <= 4) {
      colours.insert(line->pen().color().rgb());
    } else {
      dashes.insert(static_cast<int>(line->pen().style()));
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"ndt-grid", "ndt-octree", "ndt-interpolated",
                                             "octomap", "0.5 m", "1 m", "2 m", "4 m"}));
  EXPECT_EQ(colours.size(), 4U);
  EXPECT_EQ(dashes.size(), 4U);
  // Wide enough for the longest name, which Qt would otherwise elide.
  const QFontMetrics metrics(legend->font());
  EXPECT_GE(legend->geometry().width(), metrics.horizontalAdvance("ndt-interpolated"));
  // One model's four cells keep an entry per curve: no key is added.
  std::unique_ptr<QtCharts::QChart> few(buildChart(rocOf({"octomap"})));
  EXPECT_EQ(few->legend()->markers().size(), 4);
  EXPECT_EQ(few->series().size(), 4);
}

TEST(PlotBuilders, RocAndThresholdCurvesAreTheEvaluationsCurves) {
  const core::PointCloud ground = lidarscope::test::flatGround(3000, 10, 10, 0.02, 17);
  core::OccupancyEvaluationOptions options;
  options.cellSizes = {1.0, 2.0};
  options.folds = 3;
  options.models = {core::OccupancyModelKind::NdtGrid, core::OccupancyModelKind::Octomap};
  const auto report = core::evaluateOccupancy(ground, Eigen::Vector3d(0, 0, 2), options);
  const Plot roc = rocPlot(CsvTable::parse(core::rocCsv(report), "roc.csv"));
  ASSERT_EQ(roc.series.size(), 4U) << "two models x two cells";
  for (const core::OccupancyModelResult& r : report.results) {
    char name[64];
    std::snprintf(name, sizeof name, "%s %g m",
                  std::string(core::occupancyModelName(r.model)).c_str(), r.cellSize);
    const PlotSeries& s = seriesNamed(roc, name);
    ASSERT_EQ(s.x.size(), r.curve.size() + 2) << "the curve and its corners (0, 0) and (1, 1)";
    // The curve sorted by false-positive rate; its area (trapezoids) is the reported AUC.
    double area = 0.0;
    for (std::size_t i = 1; i < s.x.size(); ++i) {
      EXPECT_LE(s.x[i - 1], s.x[i]);
      area += (s.x[i] - s.x[i - 1]) * (s.y[i] + s.y[i - 1]) / 2.0;
    }
    EXPECT_NEAR(area, r.auc, 0.02) << name;
  }
  const Plot accuracy =
      thresholdPlot(CsvTable::parse(core::accuracyCsv(report), "accuracy.csv"), "accuracy");
  const PlotSeries& first = accuracy.series[0];
  const core::OccupancyModelResult& r0 = report.results[0];
  EXPECT_EQ(first.x.size(), r0.curve.size());
  EXPECT_NEAR(*std::max_element(first.y.begin(), first.y.end()),
              std::max_element(r0.curve.begin(), r0.curve.end(),
                               [](const auto& a, const auto& b) { return a.accuracy < b.accuracy; })
                  ->accuracy,
              1e-6);
}

TEST(PlotBuilders, LatencyIsTheCumulativeShareOfVoxelsClassified) {
  std::vector<core::VoxelTimes> times(1000);
  for (std::size_t v = 0; v < times.size(); ++v) {
    times[v].created = 0.001 * static_cast<double>(v);
    if (v % 4 != 0) {  // three quarters get a class, latency v % 50 ms
      times[v].firstClassified = times[v].created + 0.001 * static_cast<double>(v % 50);
      times[v].lastClassified = times[v].firstClassified;
    }
  }
  const Plot plot = latencyPlot(CsvTable::parse(core::voxelTimesCsv(times), "playback.csv"));
  ASSERT_EQ(plot.series.size(), 1U);
  const PlotSeries& s = plot.series[0];
  EXPECT_NEAR(s.y.back(), 75.0, 1e-9) << "the curve ends at the classified share";
  EXPECT_TRUE(std::is_sorted(s.x.begin(), s.x.end()));
  EXPECT_TRUE(std::is_sorted(s.y.begin(), s.y.end()));
  // Where the curve crosses half of the classified voxels is the core's t50.
  const double t50 = 1000.0 * core::latencyQuantile(times, 0.5);
  const auto half = std::lower_bound(s.y.begin(), s.y.end(), 37.5);
  EXPECT_NEAR(s.x[static_cast<std::size_t>(half - s.y.begin())], t50, 1.0);
}

TEST(PlotBuilders, ScaleHistogramCountsEveryChosenRadiusAndTheTraceItsIterations) {
  std::vector<float> radii;
  for (int i = 1; i <= 300; ++i) radii.push_back(0.01F * static_cast<float>(i % 60 + 1));
  radii.push_back(0.0F);  // no scale: not counted
  const Plot histogram = scaleHistogramPlot(radii, 12);
  ASSERT_EQ(histogram.series[0].y.size(), 12U);
  EXPECT_DOUBLE_EQ(std::accumulate(histogram.series[0].y.begin(), histogram.series[0].y.end(), 0.0),
                   300.0);
  EXPECT_NEAR(histogram.binWidth, 0.6 / 12, 1e-7);
  // A few radii grown to the search's limit (30 m) do not stretch the axis: 2.4 m of bins, the
  // last holding them, every radius still counted.
  std::vector<float> outliers;
  for (int i = 0; i < 2000; ++i) outliers.push_back(0.1F + 0.001F * static_cast<float>(i));
  outliers.push_back(30.0F);
  outliers.push_back(29.0F);
  const Plot stretched = scaleHistogramPlot(outliers, 20);
  EXPECT_LT(stretched.binWidth * 20, 2.2) << "the axis runs to " << stretched.binWidth * 20;
  EXPECT_GE(stretched.binWidth * 20, 2.0);
  EXPECT_DOUBLE_EQ(std::accumulate(stretched.series[0].y.begin(), stretched.series[0].y.end(), 0.0),
                   2002.0);
  EXPECT_NE(stretched.title.find("and above"), std::string::npos) << stretched.title;
  const std::vector<core::ScaleIteration> trace = {
      {15, 2.0, 100, 0.3, 40}, {27, 1.5, 110, 0.35, 42}, {34, 1.4, 112, 0.36, 43}};
  const Plot plot = scaleTracePlot(7, trace);
  const PlotSeries& used = seriesNamed(plot, "k used, point 7");
  EXPECT_EQ(used.y, (std::vector<double>{15, 27, 34}));
  EXPECT_EQ(used.x, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(seriesNamed(plot, "k implied by r*, point 7").y, (std::vector<double>{40, 42, 43}));
  // The refinement's move, when it moved: one step from the iteration's last k to the chosen one.
  const Plot refined = scaleTracePlot(7, trace, 60);
  const PlotSeries& step = seriesNamed(refined, "k after refinement, point 7");
  EXPECT_EQ(step.x, (std::vector<double>{3, 4}));
  EXPECT_EQ(step.y, (std::vector<double>{34, 60}));
  EXPECT_EQ(scaleTracePlot(7, trace, 34).series.size(), plot.series.size()) << "no move, no step";
}

Plot fixedTimingPlot() {
  // Fixed numbers in the shape of the seed's figure (a real run's times vary).
  const char* table =
      "method,radius,k,voxels,seconds,us_per_voxel,reads_per_voxel,reuse_fraction\n"
      "direct,0.2,5,1000,0,0.8,125,0\ndefault,0.2,5,1000,0,0.7,85,0.58\noptimized,0.2,5,1000,0,0.9,"
      "77,0.70\n"
      "fast,0.2,5,1000,0,0.38,8.8,0\ndirect,0.4,9,1000,0,3.2,729,0\ndefault,0.4,9,1000,0,2.1,403,0."
      "64\n"
      "optimized,0.4,9,1000,0,1.9,336,0.76\nfast,0.4,9,1000,0,0.25,18.7,0\ndirect,0.8,17,1000,0,21,"
      "4913,0\n"
      "default,0.8,17,1000,0,9.8,1800,0.7\noptimized,0.8,17,1000,0,8.1,1500,0.8\nfast,0.8,17,1000,"
      "0,0.3,20,0\n";
  return supportTimingPlots(CsvTable::parse(table, "fixed"))[0];
}

TEST(PlotChart, TheChartDrawsThePlotsPoints) {
  const Plot plot = fixedTimingPlot();
  std::unique_ptr<QtCharts::QChart> chart(buildChart(plot));
  const auto series = chart->series();
  ASSERT_EQ(series.size(), 4);
  for (int i = 0; i < series.size(); ++i) {
    const auto* line = qobject_cast<QtCharts::QLineSeries*>(series[i]);
    ASSERT_NE(line, nullptr);
    EXPECT_EQ(line->name().toStdString(), plot.series[static_cast<std::size_t>(i)].name);
    const auto points = line->pointsVector();
    ASSERT_EQ(points.size(), 3);
    for (int j = 0; j < 3; ++j) {
      EXPECT_DOUBLE_EQ(points[j].x(),
                       plot.series[static_cast<std::size_t>(i)].x[static_cast<std::size_t>(j)]);
      EXPECT_DOUBLE_EQ(points[j].y(),
                       plot.series[static_cast<std::size_t>(i)].y[static_cast<std::size_t>(j)]);
    }
  }
  const Plot histogram = scaleHistogramPlot({0.1F, 0.2F, 0.2F, 0.3F}, 3);
  std::unique_ptr<QtCharts::QChart> bars(buildChart(histogram));
  const auto* area = qobject_cast<QtCharts::QAreaSeries*>(bars->series().at(0));
  ASSERT_NE(area, nullptr);
  double top = 0.0;
  for (const QPointF& p : area->upperSeries()->pointsVector()) top = std::max(top, p.y());
  EXPECT_DOUBLE_EQ(top, 2.0) << "the tallest bar holds the two 0.2 m radii";
}

TEST(PlotChart, ExportsPngSvgAndCsvAndRefusesOtherFormats) {
  const Plot plot = fixedTimingPlot();
  const std::string dir = lidarscope::test::makeTempDir();
  const QString png = QString::fromStdString(dir + "/time.png");
  exportPlot(plot, png, 600, 400);
  const QImage image(png);
  EXPECT_EQ(image.size(), QSize(600, 400));
  exportPlot(plot, QString::fromStdString(dir + "/time.svg"));
  QFile svg(QString::fromStdString(dir + "/time.svg"));
  ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
  const QByteArray drawing = svg.readAll();
  EXPECT_TRUE(drawing.contains("<svg")) << "an SVG document";
  EXPECT_TRUE(drawing.contains("time per voxel")) << "with the axis title as text";
  exportPlot(plot, QString::fromStdString(dir + "/time.csv"));
  QFile csv(QString::fromStdString(dir + "/time.csv"));
  ASSERT_TRUE(csv.open(QIODevice::ReadOnly));
  EXPECT_EQ(csv.readAll().toStdString(), plotCsv(plot));
  const CsvTable back = CsvTable::read(dir + "/time.csv");
  EXPECT_EQ(back.rows(), 12U);
  EXPECT_THROW(exportPlot(plot, QString::fromStdString(dir + "/time.bmp")), core::IoError);
  EXPECT_THROW(exportPlot(plot, QStringLiteral("/nonexistent/dir/time.png")), core::IoError);
  EXPECT_FALSE(std::filesystem::exists(dir + "/time.bmp"));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 3U) << "no temporary files left behind";
}

// Baselines of each plot type (lines, log axis, bars, steps, ROC) drawn at a fixed size. Text is
// drawn by the system's fonts: a missing or different font shows up here as a failure with the
// image written beside the test binary (LIDARSCOPE_UPDATE_BASELINES=1 rewrites them).
test::Rgb8Image rgbOf(const QImage& image) {
  const QImage rgb = image.convertToFormat(QImage::Format_RGB888);
  test::Rgb8Image out{rgb.width(), rgb.height(), {}};
  out.rgb.reserve(static_cast<std::size_t>(rgb.width()) * static_cast<std::size_t>(rgb.height()) *
                  3);
  for (int y = 0; y < rgb.height(); ++y) {
    const auto* line = rgb.constScanLine(y);
    out.rgb.insert(out.rgb.end(), line, line + 3 * rgb.width());
  }
  return out;
}

void compareWithBaseline(const QImage& image, const std::string& name) {
  test::PngIo png;
  png.read = [](const std::string& path) -> std::optional<test::Rgb8Image> {
    const QImage read(QString::fromStdString(path));
    return read.isNull() ? std::nullopt : std::optional<test::Rgb8Image>(rgbOf(read));
  };
  png.write = [](const test::Rgb8Image& out, const std::string& path) {
    QImage(out.rgb.data(), out.width, out.height, 3 * out.width, QImage::Format_RGB888)
        .save(QString::fromStdString(path));
  };
  test::expectMatchesBaseline(rgbOf(image), LIDARSCOPE_PLOT_BASELINE_DIR, name, png);
}

TEST(PlotBaseline, EachPlotTypeDrawsAsItsBaseline) {
  const auto timing = supportTimingPlots(
      CsvTable::parse("method,radius,k,voxels,seconds,us_per_voxel,reads_per_voxel,reuse_fraction\n"
                      "direct,0.2,5,1,0,0.8,125,0\nfast,0.2,5,1,0,0.38,8.8,0\ndirect,0.4,9,1,0,3.2,"
                      "729,0\nfast,0.4,9,1,0,0.25,18.7,0\n",
                      "fixed"));
  compareWithBaseline(renderPlot(timing[0], 480, 320), "plot_support_time");
  compareWithBaseline(renderPlot(timing[1], 480, 320), "plot_support_reads_log");
  std::vector<float> radii;
  for (int i = 0; i < 500; ++i)
    radii.push_back(0.05F + 0.5F * static_cast<float>((i * 37) % 100) / 100.0F);
  compareWithBaseline(renderPlot(scaleHistogramPlot(radii, 20), 480, 320), "plot_scale_histogram");
  std::vector<core::VoxelTimes> times(200);
  for (std::size_t v = 0; v < times.size(); ++v) {
    times[v].firstClassified = 0.0002 * static_cast<double>((v * 53) % 200);
  }
  compareWithBaseline(
      renderPlot(latencyPlot(CsvTable::parse(core::voxelTimesCsv(times), "t")), 480, 320),
      "plot_latency");
  const Plot roc = rocPlot(CsvTable::parse(
      "model,cell,threshold,tpr,fpr\nndt-grid,1,0,1,1\nndt-grid,1,0.5,0.8,0.2\nndt-grid,1,1,0,0\n"
      "octomap,1,0,1,1\noctomap,1,0.5,0.6,0.3\noctomap,1,1,0,0\n",
      "roc"));
  compareWithBaseline(renderPlot(roc, 480, 320), "plot_roc");
}

}  // namespace
}  // namespace lidarscope::ui
