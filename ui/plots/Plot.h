#pragma once
// What a chart shows, as plain data: titled axes and named series of (x, y). Built from the core's
// results or the CLI's CSV tables (PlotBuilders), drawn by PlotView, exported as CSV from here.

#include <string>
#include <vector>

namespace lidarscope::ui {

enum class PlotStyle {
  Lines,  ///< x ascending, joined (curves against radius or threshold)
  Steps,  ///< cumulative distributions (latency)
  Bars,   ///< histograms; x are the bin starts, the bins share one width
};

struct PlotSeries {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
  /// Families of curves (model x cell size): one colour per model, one dash per cell size.
  /// -1: the chart's own colour cycle.
  int colorIndex = -1;
  int dashIndex = 0;  ///< 0 solid, 1 dashed, 2 dotted, 3 dash-dot
  /// What the colour and the dash stand for ("ndt-grid", "0.5 m"): a legend of many families
  /// lists each once (a key) instead of every curve.
  std::string family;
  std::string member;
};

struct Plot {
  std::string id;  ///< short, file-name safe ("support-time")
  std::string title;
  std::string xTitle;
  std::string yTitle;
  PlotStyle style = PlotStyle::Lines;
  bool logY = false;
  bool fractionY = false;  ///< y is a rate: the axis spans exactly 0..1
  double binWidth = 0.0;   ///< Bars
  std::vector<PlotSeries> series;

  bool empty() const;
};

/// series,x,y: every point of every series, what the chart draws.
std::string plotCsv(const Plot& plot);

}  // namespace lidarscope::ui
