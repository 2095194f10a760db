#include "ui/plots/PlotBuilders.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/common/Error.h"
#include "core/report/ReportTables.h"

namespace lidarscope::ui {

namespace {
// Series in first-seen order, so the legend follows the table.
class SeriesByName {
 public:
  PlotSeries& operator[](const std::string& name) {
    const auto it = m_index.find(name);
    if (it != m_index.end()) {
      return m_series[it->second];
    }
    m_index.emplace(name, m_series.size());
    m_series.push_back({name, {}, {}, -1, 0, {}, {}});
    return m_series.back();
  }
  std::vector<PlotSeries> take() { return std::move(m_series); }

 private:
  std::map<std::string, std::size_t> m_index;
  std::vector<PlotSeries> m_series;
};

void sortByX(PlotSeries& s) {
  std::vector<std::size_t> order(s.x.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
  PlotSeries sorted = s;
  sorted.x.clear();
  sorted.y.clear();
  for (const std::size_t i : order) {
    sorted.x.push_back(s.x[i]);
    sorted.y.push_back(s.y[i]);
  }
  s = std::move(sorted);
}

std::string modelCellName(const CsvTable& table, std::size_t row, std::size_t model,
                          std::size_t cell) {
  return table.text(row, model) + " " + table.text(row, cell) + " m";
}

// Colour by model, dash by cell size, in first-seen order: twelve curves stay distinguishable.
void styleByModelAndCell(const CsvTable& table, std::size_t model, std::size_t cell,
                         std::vector<PlotSeries>& series) {
  std::vector<std::string> models;
  std::vector<std::string> cells;
  const auto indexOf = [](std::vector<std::string>& seen, const std::string& value) {
    const auto it = std::find(seen.begin(), seen.end(), value);
    if (it != seen.end()) return static_cast<int>(it - seen.begin());
    seen.push_back(value);
    return static_cast<int>(seen.size() - 1);
  };
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const std::string name = modelCellName(table, r, model, cell);
    for (PlotSeries& s : series) {
      if (s.name == name) {
        s.colorIndex = indexOf(models, table.text(r, model));
        s.dashIndex = indexOf(cells, table.text(r, cell)) % 4;
        s.family = table.text(r, model);
        s.member = table.text(r, cell) + " m";
      }
    }
  }
}

Plot supportPlot(const CsvTable& table, const char* id, const char* title, const char* yTitle,
                 const char* column, bool logY) {
  const std::size_t method = table.column("method");
  const std::size_t radius = table.column("radius");
  const std::size_t value = table.column(column);
  SeriesByName series;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    PlotSeries& s = series[table.text(r, method)];
    s.x.push_back(table.number(r, radius));
    s.y.push_back(table.number(r, value));
  }
  Plot plot{id,    title, "support radius (m)", yTitle, PlotStyle::Lines, logY,
            false, 0.0,   series.take()};
  for (PlotSeries& s : plot.series) sortByX(s);
  return plot;
}
}  // namespace

ReportTable detectTable(const CsvTable& table) {
  if (table.hasColumns({"method", "radius", "us_per_voxel", "reads_per_voxel"}))
    return ReportTable::SupportTiming;
  if (table.hasColumns({"method", "radius", "axis", "gap", "count"}))
    return ReportTable::GapHistogram;
  if (table.hasColumns({"model", "cell", "threshold", "tpr", "fpr"})) return ReportTable::Roc;
  if (table.hasColumns({"model", "cell", "threshold", "accuracy"})) return ReportTable::Accuracy;
  if (table.hasColumns({"model", "cell", "threshold", "precision"})) return ReportTable::Precision;
  if (table.hasColumns({"voxel", "created_s", "first_classified_s", "latency_ms"}))
    return ReportTable::VoxelTimes;
  if (table.hasColumns({"point", "iteration", "k", "target_k"})) return ReportTable::ScaleTrace;
  return ReportTable::Unknown;
}

std::vector<Plot> supportTimingPlots(const CsvTable& table) {
  return {supportPlot(table, "support-time", "Support sums: time per voxel", "time per voxel (us)",
                      "us_per_voxel", false),
          supportPlot(table, "support-reads", "Support sums: cell reads per voxel",
                      "reads per voxel", "reads_per_voxel", true),
          supportPlot(table, "support-reuse", "Support sums: voxels reusing a previous result",
                      "fraction of voxels", "reuse_fraction", false)};
}

std::vector<Plot> gapHistogramPlots(const CsvTable& table, double radius) {
  const std::size_t methodColumn = table.column("method");
  const std::size_t radiusColumn = table.column("radius");
  const std::size_t axisColumn = table.column("axis");
  const std::size_t gapColumn = table.column("gap");
  const std::size_t countColumn = table.column("count");
  if (radius <= 0.0) {
    for (std::size_t r = 0; r < table.rows(); ++r) {
      const double value = table.number(r, radiusColumn);
      if (std::abs(value - 0.4) < 1e-9) {
        radius = value;
        break;
      }
      radius = std::max(radius, value);
    }
  }
  std::vector<Plot> plots;
  for (const char axis : {'x', 'y', 'z'}) {
    // Per method: count per gap, and the voxels with no previous result within reach.
    std::map<std::string, std::map<int, double>> counts;
    std::map<std::string, double> none;
    std::map<std::string, double> total;
    std::vector<std::string> methods;
    for (std::size_t r = 0; r < table.rows(); ++r) {
      if (table.text(r, axisColumn) != std::string(1, axis) ||
          std::abs(table.number(r, radiusColumn) - radius) > 1e-9) {
        continue;
      }
      const std::string& method = table.text(r, methodColumn);
      if (std::find(methods.begin(), methods.end(), method) == methods.end())
        methods.push_back(method);
      const double count = table.number(r, countColumn);
      total[method] += count;
      if (table.text(r, gapColumn) == "none") {
        none[method] += count;
      } else {
        counts[method][static_cast<int>(table.number(r, gapColumn))] += count;
      }
    }
    if (methods.empty()) {
      continue;
    }
    char title[128];
    std::snprintf(title, sizeof title, "Gap to the previous result along %c (r = %g m)", axis,
                  radius);
    Plot plot{std::string("gaps-") + axis,
              title,
              "gap (voxels)",
              "% of voxels",
              PlotStyle::Bars,
              false,
              false,
              1.0,
              {}};
    for (const std::string& method : methods) {
      char name[128];
      std::snprintf(name, sizeof name, "%s (none in reach: %.0f %%)", method.c_str(),
                    100.0 * none[method] / total[method]);
      PlotSeries s{name, {}, {}, -1, 0, {}, {}};
      for (const auto& [gap, count] : counts[method]) {
        s.x.push_back(gap);
        s.y.push_back(100.0 * count / total[method]);
      }
      plot.series.push_back(std::move(s));
    }
    plots.push_back(std::move(plot));
  }
  return plots;
}

Plot rocPlot(const CsvTable& table) {
  const std::size_t model = table.column("model");
  const std::size_t cell = table.column("cell");
  const std::size_t tpr = table.column("tpr");
  const std::size_t fpr = table.column("fpr");
  SeriesByName series;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    PlotSeries& s = series[modelCellName(table, r, model, cell)];
    s.x.push_back(table.number(r, fpr));
    s.y.push_back(table.number(r, tpr));
  }
  Plot plot{"ndt-roc",
            "Occupancy ROC (cross-validated)",
            "false positive rate",
            "true positive rate",
            PlotStyle::Lines,
            false,
            true,
            0.0,
            series.take()};
  styleByModelAndCell(table, model, cell, plot.series);
  for (PlotSeries& s : plot.series) {
    // The corners every ROC curve runs between (threshold above every score, and below): the
    // segment to (1, 1) is the scores tied at the lowest threshold, which the AUC counts as half.
    s.x.insert(s.x.begin(), 0.0);
    s.y.insert(s.y.begin(), 0.0);
    s.x.push_back(1.0);
    s.y.push_back(1.0);
    sortByX(s);
  }
  return plot;
}

Plot thresholdPlot(const CsvTable& table, const std::string& column) {
  const std::size_t model = table.column("model");
  const std::size_t cell = table.column("cell");
  const std::size_t threshold = table.column("threshold");
  const std::size_t value = table.column(column);
  SeriesByName series;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    PlotSeries& s = series[modelCellName(table, r, model, cell)];
    s.x.push_back(table.number(r, threshold));
    s.y.push_back(table.number(r, value));
  }
  Plot plot{"ndt-" + column,
            "Occupancy " + column + " against the threshold",
            "occupancy threshold",
            column,
            PlotStyle::Lines,
            false,
            true,
            0.0,
            series.take()};
  styleByModelAndCell(table, model, cell, plot.series);
  for (PlotSeries& s : plot.series) sortByX(s);
  return plot;
}

Plot latencyPlot(std::vector<double> latenciesMs, std::size_t voxels) {
  Plot plot{"latency",
            "Creation to classification",
            "latency (ms)",
            "% of voxels classified",
            PlotStyle::Steps,
            false,
            false,
            0.0,
            {}};
  PlotSeries s{"voxels", {}, {}, -1, 0, {}, {}};
  std::sort(latenciesMs.begin(), latenciesMs.end());
  // At most 512 steps: the curve at evenly spaced ranks, and always its last point.
  const std::size_t n = latenciesMs.size();
  const std::size_t step = std::max<std::size_t>(1, n / 512);
  for (std::size_t i = 0; i < n; i += step) {
    s.x.push_back(latenciesMs[i]);
    s.y.push_back(100.0 * static_cast<double>(i + 1) / static_cast<double>(voxels));
  }
  if (n > 0 && (n - 1) % step != 0) {
    s.x.push_back(latenciesMs.back());
    s.y.push_back(100.0 * static_cast<double>(n) / static_cast<double>(voxels));
  }
  plot.series.push_back(std::move(s));
  return plot;
}

Plot latencyPlot(const CsvTable& table) {
  const std::size_t latency = table.column("latency_ms");
  std::vector<double> latencies;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (!table.isEmpty(r, latency)) {
      latencies.push_back(table.number(r, latency));
    }
  }
  return latencyPlot(std::move(latencies), table.rows());
}

Plot scaleTracePlot(const CsvTable& table) {
  const std::size_t point = table.column("point");
  const std::size_t iteration = table.column("iteration");
  const std::size_t k = table.column("k");
  const std::size_t target = table.column("target_k");
  SeriesByName series;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    PlotSeries& used = series["k used, point " + table.text(r, point)];
    used.x.push_back(table.number(r, iteration));
    used.y.push_back(table.number(r, k));
    PlotSeries& implied = series["k implied by r*, point " + table.text(r, point)];
    implied.x.push_back(table.number(r, iteration));
    implied.y.push_back(table.number(r, target));
  }
  return {"scale-trace",
          "Mitra iteration: scale against iteration",
          "iteration",
          "neighbours k",
          PlotStyle::Lines,
          false,
          false,
          0.0,
          series.take()};
}

Plot scaleTracePlot(std::uint32_t point, const std::vector<core::ScaleIteration>& trace,
                    int chosenK) {
  Plot plot = scaleTracePlot(CsvTable::parse(core::scaleTraceCsv({point}, {trace}), "trace"));
  if (chosenK > 0 && !trace.empty() && chosenK != trace.back().k) {
    const auto last = static_cast<double>(trace.size());
    PlotSeries refined;
    refined.name = "k after refinement, point " + std::to_string(point);
    refined.x = {last, last + 1.0};
    refined.y = {static_cast<double>(trace.back().k), static_cast<double>(chosenK)};
    plot.series.push_back(std::move(refined));
  }
  return plot;
}

Plot scaleHistogramPlot(const std::vector<float>& radii, int bins) {
  std::vector<float> chosen;
  for (const float r : radii) {
    if (std::isfinite(r) && r > 0.0F) chosen.push_back(r);
  }
  Plot plot{"scale-histogram",
            "Chosen support radius",
            "radius (m)",
            "points",
            PlotStyle::Bars,
            false,
            false,
            0.0,
            {}};
  if (chosen.empty() || bins < 1) {
    return plot;
  }
  // The bins span the radii up to the 99.5th percentile when the largest lie far beyond it: a few
  // isolated points whose radius grew to the search's limit would otherwise stretch the axis
  // tenfold and crush the rest into one bar. The last bar then holds those too, and the title
  // says so.
  const auto rank = static_cast<std::size_t>(0.995 * static_cast<double>(chosen.size() - 1));
  std::nth_element(chosen.begin(), chosen.begin() + static_cast<std::ptrdiff_t>(rank),
                   chosen.end());
  const float upper = chosen[rank];
  const float largest = *std::max_element(chosen.begin(), chosen.end());
  const bool farBeyond = chosen.size() >= 200 && largest > 2.0F * upper;
  const float span = farBeyond ? upper : largest;
  if (span < largest) {
    char title[96];
    std::snprintf(title, sizeof(title), "Chosen support radius (last bar: %.3g m and above)",
                  static_cast<double>(span) * (bins - 1) / bins);
    plot.title = title;
  }
  const double width = static_cast<double>(span) / bins;
  std::vector<double> counts(static_cast<std::size_t>(bins), 0.0);
  for (const float r : chosen) {
    counts[std::min<std::size_t>(static_cast<std::size_t>(r / width), counts.size() - 1)] += 1.0;
  }
  PlotSeries s{"points", {}, {}, -1, 0, {}, {}};
  for (std::size_t b = 0; b < counts.size(); ++b) {
    s.x.push_back(static_cast<double>(b) * width);
    s.y.push_back(counts[b]);
  }
  plot.binWidth = width;
  plot.series.push_back(std::move(s));
  return plot;
}

std::vector<Plot> plotsFromTable(const CsvTable& table) {
  switch (detectTable(table)) {
    case ReportTable::SupportTiming:
      return supportTimingPlots(table);
    case ReportTable::GapHistogram:
      return gapHistogramPlots(table);
    case ReportTable::Roc:
      return {rocPlot(table)};
    case ReportTable::Accuracy:
      return {thresholdPlot(table, "accuracy")};
    case ReportTable::Precision:
      return {thresholdPlot(table, "precision")};
    case ReportTable::VoxelTimes:
      return {latencyPlot(table)};
    case ReportTable::ScaleTrace:
      return {scaleTracePlot(table)};
    case ReportTable::Unknown:
      break;
  }
  throw core::IoError(
      table.source(), "header",
      "not one of lidarscope-cli's tables (bench-support, --histograms, ndt-eval, playback, "
      "scales --trace-out)");
}

}  // namespace lidarscope::ui
