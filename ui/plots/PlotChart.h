#pragma once
// A Plot as a Qt Charts chart, and the chart drawn into an image or an SVG: the view, the export
// and the tests all draw through here.

#include <QImage>
#include <QString>

#include "ui/plots/Plot.h"

namespace QtCharts {
class QChart;
}

namespace lidarscope::ui {

/// A new chart (caller owns) with the plot's series, axes, titles and legend; no animation.
QtCharts::QChart* buildChart(const Plot& plot);
/// The plot drawn at `width` x `height` pixels on white.
QImage renderPlot(const Plot& plot, int width, int height);
/// Writes the plot as PNG, SVG or CSV (by extension, case-insensitive) through a temporary file
/// renamed on success. Throws core::IoError naming the path on failure or an unknown extension.
void exportPlot(const Plot& plot, const QString& path, int width = 1200, int height = 800);

}  // namespace lidarscope::ui
