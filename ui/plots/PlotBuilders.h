#pragma once
// The analysis plots, built from the CLI's report tables (core/report/ReportTables) or straight
// from the core's results: support timing (Lalonde et al.'s figure), gap histograms, NDT ROC /
// accuracy / precision, playback latency, the chosen scales and the Mitra convergence trace.

#include <vector>

#include "core/scale/ScaleSelection.h"
#include "ui/plots/CsvTable.h"
#include "ui/plots/Plot.h"

namespace lidarscope::ui {

enum class ReportTable {
  SupportTiming,
  GapHistogram,
  Roc,
  Accuracy,
  Precision,
  VoxelTimes,
  ScaleTrace,
  Unknown
};

/// Which of the CLI's tables this is, by its columns.
ReportTable detectTable(const CsvTable& table);

/// Time per voxel, reads per voxel and reuse fraction against the radius, one series per method.
std::vector<Plot> supportTimingPlots(const CsvTable& table);
/// Per scan axis: % of voxels at each gap to the previous result, one bar series per method, at
/// `radius` (<= 0: 0.4 m when present, else the largest radius in the table).
std::vector<Plot> gapHistogramPlots(const CsvTable& table, double radius = 0.0);
/// True-positive against false-positive rate, one series per model and cell size.
Plot rocPlot(const CsvTable& table);
/// `column` ("accuracy" or "precision") against the threshold, one series per model and cell size.
Plot thresholdPlot(const CsvTable& table, const std::string& column);
/// Cumulative % of all voxels classified against latency (ms): Lalonde et al.'s playback figure.
Plot latencyPlot(const CsvTable& table);
/// The same from latencies in ms of the classified voxels among `voxels` created ones.
Plot latencyPlot(std::vector<double> latenciesMs, std::size_t voxels);
/// k used and k implied by the optimal radius against the iteration, per traced point.
Plot scaleTracePlot(const CsvTable& table);
/// With `chosenK` > 0 and not the iteration's last k, one more step from there to it: the
/// refinement by predicted error.
Plot scaleTracePlot(std::uint32_t point, const std::vector<core::ScaleIteration>& trace,
                    int chosenK = 0);
/// Histogram of the chosen radii (m), `bins` equal bins from 0 to the largest, or to the 99.5th
/// percentile when a few radii lie far beyond it (the last bin then holds them; the title says).
Plot scaleHistogramPlot(const std::vector<float>& radii, int bins = 30);

/// Every plot the table makes (an IoError naming the file when it is none of the CLI's tables).
std::vector<Plot> plotsFromTable(const CsvTable& table);

}  // namespace lidarscope::ui
