#include "core/playback/Playback.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/common/Error.h"

namespace lidarscope::core {

void PlaybackOptions::validate() const {
  settings.validate();
  if (!(rate >= 0.0) || !std::isfinite(rate)) {
    throw ParameterError("playback: the rate must be >= 0 points per second (0: as fast as possible)");
  }
  if (chunkPoints == 0) {
    throw ParameterError("playback: chunks need at least one point");
  }
}

double latencyQuantile(const std::vector<VoxelTimes>& times, double q) {
  std::vector<double> latencies;
  for (const VoxelTimes& t : times) {
    if (t.firstClassified >= 0.0) {
      latencies.push_back(t.firstClassified - t.created);
    }
  }
  if (latencies.empty()) {
    return 0.0;
  }
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(latencies.size()))) ;
  const std::size_t index = std::min(latencies.size() - 1, k == 0 ? 0 : k - 1);
  std::nth_element(latencies.begin(), latencies.begin() + static_cast<std::ptrdiff_t>(index), latencies.end());
  return latencies[index];
}

PlaybackReport playBack(const PointCloud& cloud, const PlaybackOptions& options, const MixtureModel& model,
                        TaskContext& task) {
  options.validate();
  StreamingClassifier engine(options.settings, options.method, model);
  PlaybackReport report;
  report.points = cloud.size();
  double previousFinish = 0.0;
  task.reportProgress(0.0, "playback");
  for (std::size_t begin = 0; begin < cloud.size(); begin += options.chunkPoints) {
    task.checkCancelled();
    const std::size_t end = std::min(cloud.size(), begin + options.chunkPoints);
    // Arrival of point p: p / rate; as fast as possible: the chunk arrives when the engine is free.
    const auto arrival = [&](std::size_t p) {
      return options.rate > 0.0 ? static_cast<double>(p) / options.rate : previousFinish;
    };
    const double ready = options.rate > 0.0 ? arrival(end - 1) : previousFinish;
    const std::size_t firstNewVoxel = engine.grid().voxelCount();
    const std::size_t firstPoint = engine.grid().pointCount();
    const auto start = std::chrono::steady_clock::now();
    const ChunkUpdate& update =
        engine.ingest(cloud.x().data() + begin, cloud.y().data() + begin, cloud.z().data() + begin, end - begin);
    const double compute = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double finish = std::max(ready, previousFinish) + compute;
    report.computeSeconds += compute;
    report.reads += update.reads;
    report.times.resize(engine.grid().voxelCount());
    // Creation: the arrival of the voxel's first point (the first point of the chunk that maps to it).
    std::vector<std::uint8_t> dated(engine.grid().voxelCount() - firstNewVoxel, 0);
    for (std::size_t p = firstPoint; p < engine.grid().pointCount(); ++p) {
      const std::uint32_t v = engine.grid().pointVoxel()[p];
      if (v >= firstNewVoxel && dated[v - firstNewVoxel] == 0) {
        dated[v - firstNewVoxel] = 1;
        report.times[v].created = arrival(begin + (p - firstPoint));
      }
    }
    for (std::size_t d = 0; d < update.dirty.size(); ++d) {
      if (update.classified[d] != 0) {
        VoxelTimes& t = report.times[update.dirty[d]];
        if (t.firstClassified < 0.0) {
          t.firstClassified = finish;
        }
        t.lastClassified = finish;
      }
    }
    previousFinish = finish;
    task.reportProgress(static_cast<double>(end) / static_cast<double>(cloud.size()), "playback");
  }
  report.voxels = engine.grid().voxelCount();
  for (const VoxelTimes& t : report.times) {
    report.classifiedVoxels += t.firstClassified >= 0.0 ? 1 : 0;
  }
  report.t50 = latencyQuantile(report.times, 0.5);
  report.t90 = latencyQuantile(report.times, 0.9);
  report.wallSeconds = previousFinish;
  report.sustainableRate = report.computeSeconds > 0.0 ? static_cast<double>(cloud.size()) / report.computeSeconds : 0.0;
  return report;
}

}  // namespace lidarscope::core
