#include "core/report/ReportTables.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace lidarscope::core {

namespace {
// printf into a line buffer and append: the tables have up to millions of rows.
__attribute__((format(printf, 2, 3))) void appendLine(std::string& out, const char* format, ...) {
  char line[256];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  out.append(line, static_cast<std::size_t>(std::min(n, static_cast<int>(sizeof line) - 1)));
}

template <typename Value>
std::string curveCsv(const OccupancyEvaluation& report, const char* header, Value value) {
  std::string csv = header;
  for (const OccupancyModelResult& r : report.results) {
    const std::string model(occupancyModelName(r.model));
    for (const ThresholdPoint& p : r.curve) {
      value(csv, model.c_str(), r.cellSize, p);
    }
  }
  return csv;
}
}  // namespace

std::string supportTimingCsv(const std::vector<SupportTiming>& timings) {
  std::string csv = "method,radius,k,voxels,seconds,us_per_voxel,reads_per_voxel,reuse_fraction\n";
  for (const SupportTiming& t : timings) {
    const std::string name(methodName(t.method));
    appendLine(csv, "%s,%g,%d,%llu,%.6f,%.4f,%.2f,%.4f\n", name.c_str(), t.radius, t.stats.k,
               static_cast<unsigned long long>(t.stats.voxels), t.seconds,
               t.stats.voxels ? 1e6 * t.seconds / static_cast<double>(t.stats.voxels) : 0.0,
               t.stats.readsPerVoxel(), t.stats.reuseFraction());
  }
  return csv;
}

std::string gapHistogramCsv(const std::vector<SupportTiming>& timings) {
  std::string csv = "method,radius,axis,gap,count\n";
  for (const SupportTiming& t : timings) {
    const std::string name(methodName(t.method));
    for (int axis = 0; axis < 3; ++axis) {
      const auto& bins = t.stats.gapHistogram[axis];
      for (std::size_t gap = 0; gap < bins.size(); ++gap) {
        if (bins[gap] == 0) {
          continue;
        }
        const std::string gapText = gap + 1 == bins.size() ? "none" : std::to_string(gap);
        appendLine(csv, "%s,%g,%c,%s,%llu\n", name.c_str(), t.radius, "xyz"[axis], gapText.c_str(),
                   static_cast<unsigned long long>(bins[gap]));
      }
    }
  }
  return csv;
}

std::string rocCsv(const OccupancyEvaluation& report) {
  return curveCsv(report, "model,cell,threshold,tpr,fpr\n",
                  [](std::string& out, const char* model, double cell, const ThresholdPoint& p) {
                    appendLine(out, "%s,%g,%g,%.6f,%.6f\n", model, cell, p.threshold,
                               p.truePositiveRate, p.falsePositiveRate);
                  });
}

std::string accuracyCsv(const OccupancyEvaluation& report) {
  return curveCsv(report, "model,cell,threshold,accuracy\n",
                  [](std::string& out, const char* model, double cell, const ThresholdPoint& p) {
                    appendLine(out, "%s,%g,%g,%.6f\n", model, cell, p.threshold, p.accuracy);
                  });
}

std::string precisionCsv(const OccupancyEvaluation& report) {
  return curveCsv(report, "model,cell,threshold,precision\n",
                  [](std::string& out, const char* model, double cell, const ThresholdPoint& p) {
                    appendLine(out, "%s,%g,%g,%.6f\n", model, cell, p.threshold, p.precision);
                  });
}

std::string voxelTimesCsv(const std::vector<VoxelTimes>& times) {
  std::string csv = "voxel,created_s,first_classified_s,last_classified_s,latency_ms\n";
  for (std::size_t v = 0; v < times.size(); ++v) {
    const VoxelTimes& t = times[v];
    if (t.firstClassified >= 0.0) {
      appendLine(csv, "%zu,%.6f,%.6f,%.6f,%.3f\n", v, t.created, t.firstClassified,
                 t.lastClassified, 1000.0 * (t.firstClassified - t.created));
    } else {
      appendLine(csv, "%zu,%.6f,,,\n", v, t.created);
    }
  }
  return csv;
}

std::string scaleTraceCsv(const std::vector<std::uint32_t>& points,
                          const std::vector<std::vector<ScaleIteration>>& traces) {
  std::string csv = "point,iteration,k,curvature,density,optimal_radius,target_k\n";
  for (std::size_t t = 0; t < points.size() && t < traces.size(); ++t) {
    int iteration = 0;
    for (const ScaleIteration& step : traces[t]) {
      appendLine(csv, "%u,%d,%d,%.6g,%.6g,%.6g,%d\n", points[t], ++iteration, step.k,
                 step.curvature, step.density, step.optimalRadius, step.targetK);
    }
  }
  return csv;
}

}  // namespace lidarscope::core
