#include "core/playback/Playback.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/common/Error.h"

namespace lidarscope::core {

void PlaybackOptions::validate() const {
  settings.validate();
  if (!(rate >= 0.0) || !std::isfinite(rate)) {
    throw ParameterError(
        "playback: the rate must be >= 0 points per second (0: as fast as possible)");
  }
  if (chunkPoints == 0) {
    throw ParameterError("playback: chunks need at least one point");
  }
  if (adaptiveChunks && rate == 0.0) {
    throw ParameterError(
        "playback: adaptive chunks need a rate (at rate 0 every point has arrived at the start)");
  }
}

double latencyQuantile(const std::vector<VoxelTimes>& times, double q) {
  return latencyQuantile(times, q, -std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::infinity());
}

double latencyQuantile(const std::vector<VoxelTimes>& times, double q, double from, double to) {
  std::vector<double> latencies;
  for (const VoxelTimes& t : times) {
    if (t.firstClassified >= 0.0 && t.created >= from && t.created < to) {
      latencies.push_back(t.firstClassified - t.created);
    }
  }
  if (latencies.empty()) {
    return 0.0;
  }
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(latencies.size())));
  const std::size_t index = std::min(latencies.size() - 1, k == 0 ? 0 : k - 1);
  std::nth_element(latencies.begin(), latencies.begin() + static_cast<std::ptrdiff_t>(index),
                   latencies.end());
  return latencies[index];
}

PlaybackSession::PlaybackSession(const PointCloud& cloud, const PlaybackOptions& options,
                                 const MixtureModel& model)
    : m_cloud(cloud),
      m_options((options.validate(), options)),
      m_engine(options.settings, options.method, model) {
  m_report.points = cloud.size();
}

PlaybackSession::~PlaybackSession() { m_engine.prefaulter().flush(); }

void PlaybackSession::restart(double rate) {
  PlaybackOptions options = m_options;
  options.rate = rate;
  options.validate();
  m_options = options;
  m_engine.reset();
  std::vector<VoxelTimes> times = std::move(m_report.times);
  times.clear();
  m_report = PlaybackReport{};
  m_report.points = m_cloud.size();
  m_report.times = std::move(times);
  m_position = 0;
  m_previousFinish = 0.0;
}

bool PlaybackSession::step() {
  if (finished()) {
    return false;
  }
  const std::size_t begin = m_position;
  const double rate = m_options.rate;
  std::size_t end = std::min(m_cloud.size(), begin + m_options.chunkPoints);
  if (m_options.adaptiveChunks) {
    // Every point that arrived (p / rate <= t) by the time the engine is free.
    const double arrived = std::floor(m_previousFinish * rate) + 1.0;
    if (arrived > static_cast<double>(end)) {
      end = static_cast<std::size_t>(std::min(arrived, static_cast<double>(m_cloud.size())));
    }
  }
  // Arrival of point p: p / rate; as fast as possible: the chunk arrives when the engine is free.
  const auto arrival = [&](std::size_t p) {
    return rate > 0.0 ? static_cast<double>(p) / rate : m_previousFinish;
  };
  const double ready = arrival(end - 1);
  const std::size_t firstNewVoxel = m_engine.grid().voxelCount();
  const std::size_t firstPoint = m_engine.grid().pointCount();
  const auto start = std::chrono::steady_clock::now();
  const ChunkUpdate& update =
      m_engine.ingest(m_cloud.x().data() + begin, m_cloud.y().data() + begin,
                      m_cloud.z().data() + begin, end - begin);
  const double compute =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double finish = std::max(ready, m_previousFinish) + compute;
  m_report.computeSeconds += compute;
  m_report.reads += update.reads;
  m_report.phases += update.seconds;
  ++m_report.chunks;
  m_report.largestChunk = std::max(m_report.largestChunk, end - begin);
  if (m_report.times.capacity() < m_engine.grid().voxelCount()) {
    // As the engine's arrays: reserved address space instead of copies that touch every page.
    m_report.times.reserve(
        std::max<std::size_t>(2 * m_engine.grid().voxelCount(), std::size_t{1} << 22));
  }
  const std::size_t grown = m_engine.grid().voxelCount() - m_report.times.size();
  m_report.times.resize(m_engine.grid().voxelCount());
  m_engine.prefaulter().keepAhead(m_report.times, grown);
  // Creation: the arrival of the voxel's first point (the first point of the chunk that maps to
  // it).
  m_dated.assign(m_engine.grid().voxelCount() - firstNewVoxel, 0);
  for (std::size_t p = firstPoint; p < m_engine.grid().pointCount(); ++p) {
    const std::uint32_t v = m_engine.grid().pointVoxel()[p];
    if (v >= firstNewVoxel && m_dated[v - firstNewVoxel] == 0) {
      m_dated[v - firstNewVoxel] = 1;
      m_report.times[v].created = arrival(begin + (p - firstPoint));
    }
  }
  for (std::size_t d = 0; d < update.dirty.size(); ++d) {
    if (update.classified[d] != 0) {
      VoxelTimes& t = m_report.times[update.dirty[d]];
      if (t.firstClassified < 0.0) {
        t.firstClassified = finish;
      }
      t.lastClassified = finish;
    }
  }
  m_previousFinish = finish;
  m_position = end;
  return true;
}

void PlaybackSession::advanceTo(std::size_t points, TaskContext& task) {
  const double total = static_cast<double>(std::max<std::size_t>(1, m_cloud.size()));
  while (m_position < points && !finished()) {
    task.checkCancelled();
    step();
    task.reportProgress(static_cast<double>(m_position) / total, "playback");
  }
}

PlaybackReport PlaybackSession::report() const {
  PlaybackReport report = m_report;
  report.voxels = m_engine.grid().voxelCount();
  report.classifiedVoxels = 0;
  for (const VoxelTimes& t : report.times) {
    report.classifiedVoxels += t.firstClassified >= 0.0 ? 1 : 0;
  }
  report.t50 = latencyQuantile(report.times, 0.5);
  report.t90 = latencyQuantile(report.times, 0.9);
  report.wallSeconds = m_previousFinish;
  report.sustainableRate =
      report.computeSeconds > 0.0 ? static_cast<double>(m_position) / report.computeSeconds : 0.0;
  return report;
}

FramePlayer::FramePlayer(const AnalysisSettings& settings, const MixtureModel& model)
    : m_settings((settings.validate(), settings)), m_model(model) {}

FrameTiming FramePlayer::play(const PointCloud& frame) {
  const auto start = std::chrono::steady_clock::now();
  m_run.run(frame, m_settings);
  classifyByMixtures(m_model, m_run.features(), m_model.usePriors, m_settings.threads, m_classes);
  FrameTiming timing;
  timing.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  timing.points = frame.size();
  timing.voxels = m_run.grid().voxelCount();
  timing.classifiedVoxels =
      static_cast<std::size_t>(std::count_if(m_classes.label.begin(), m_classes.label.end(),
                                             [](std::uint8_t c) { return c != kUnknownClass; }));
  return timing;
}

PlaybackReport playBack(const PointCloud& cloud, const PlaybackOptions& options,
                        const MixtureModel& model, TaskContext& task) {
  PlaybackSession session(cloud, options, model);
  task.reportProgress(0.0, "playback");
  session.advanceTo(cloud.size(), task);
  return session.report();
}

}  // namespace lidarscope::core
