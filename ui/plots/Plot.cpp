#include "ui/plots/Plot.h"

#include <algorithm>
#include <cstdio>

namespace lidarscope::ui {

bool Plot::empty() const {
  return std::all_of(series.begin(), series.end(), [](const PlotSeries& s) { return s.x.empty(); });
}

std::string plotCsv(const Plot& plot) {
  std::string csv = "series,x,y\n";
  char numbers[64];
  for (const PlotSeries& s : plot.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      std::snprintf(numbers, sizeof numbers, ",%.9g,%.9g\n", s.x[i], s.y[i]);
      csv += s.name;
      csv += numbers;
    }
  }
  return csv;
}

}  // namespace lidarscope::ui
