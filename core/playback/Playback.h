#pragma once
// Playback of a cloud in acquisition order at a sensor rate, through a StreamingClassifier, with
// the latency from a voxel's creation (the arrival of its first point) to its classification.
// Time is simulated from the measured compute time of each chunk: a chunk is ready when its last
// point has arrived, starts when it is ready and the previous chunk is done, and classifies its
// dirty voxels when it finishes.

#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/common/TaskContext.h"
#include "core/pipeline/FeaturePipeline.h"
#include "core/playback/StreamingClassifier.h"

namespace lidarscope::core {

struct PlaybackOptions {
  AnalysisSettings settings;
  SupportMethod method = SupportMethod::Incremental;
  double rate = 100000.0;          ///< points per second; 0 = as fast as possible
  std::size_t chunkPoints = 1000;  ///< 10 ms of Lalonde et al.'s 100,000 points/s ladar
  /// Each update takes every point that arrived while the previous one ran (at least
  /// chunkPoints): what a live system does with a backlog, instead of queueing fixed chunks.
  /// Needs a rate (at 0 every point has arrived at the start).
  bool adaptiveChunks = false;
  void validate() const;
};

struct VoxelTimes {
  double created = 0.0;           ///< seconds from the start
  double firstClassified = -1.0;  ///< -1: never classified (support stayed too small)
  double lastClassified = -1.0;
};

struct PlaybackReport {
  std::size_t points = 0;
  std::size_t voxels = 0;
  std::size_t classifiedVoxels = 0;
  double t50 = 0.0;  ///< seconds from creation to first classification, median
  double t90 = 0.0;
  double wallSeconds = 0.0;     ///< simulated end of the last chunk
  double computeSeconds = 0.0;  ///< sum of the chunks' compute times
  /// Points per second of compute: the highest rate at which the queue does not grow.
  double sustainableRate = 0.0;
  std::uint64_t reads = 0;
  ChunkPhases phases;  ///< the chunks' compute seconds by phase
  std::size_t chunks = 0;
  std::size_t largestChunk = 0;   ///< points
  std::vector<VoxelTimes> times;  ///< per voxel of the final grid
};

/// A playback one chunk at a time: what playBack runs to the end and what the window steps
/// through as the user plays, pauses and seeks. The cloud and model must outlive the session.
class PlaybackSession {
 public:
  /// Throws ParameterError for bad options.
  PlaybackSession(const PointCloud& cloud, const PlaybackOptions& options,
                  const MixtureModel& model);
  /// Lets the engine's prefaulter finish with the times before they are freed.
  ~PlaybackSession();
  PlaybackSession(const PlaybackSession&) = delete;
  PlaybackSession& operator=(const PlaybackSession&) = delete;

  /// Back to the start of the cloud, to play it again at `rate` points/s (the other options as
  /// before; throws ParameterError as the constructor does). The engine and the per-voxel times
  /// keep their memory: a replay touches no fresh pages where the first run did.
  void restart(double rate);
  /// Ingests the next chunk; false when every point has arrived.
  bool step();
  /// Steps until at least `points` points have arrived or the cloud ends (cancellable, progress
  /// "playback" as the fraction of the cloud).
  void advanceTo(std::size_t points, TaskContext& task = TaskContext::none());

  std::size_t position() const noexcept { return m_position; }
  bool finished() const noexcept { return m_position >= m_cloud.size(); }
  const PointCloud& cloud() const noexcept { return m_cloud; }
  const StreamingClassifier& engine() const noexcept { return m_engine; }
  /// Per voxel of the grid so far.
  const std::vector<VoxelTimes>& times() const noexcept { return m_report.times; }
  /// Sum of the chunks' measured compute times so far.
  double computeSeconds() const noexcept { return m_report.computeSeconds; }
  /// The chunks' compute seconds so far, by phase.
  const ChunkPhases& phases() const noexcept { return m_report.phases; }
  /// Points in the largest chunk so far (adaptive chunks grow when the engine falls behind).
  std::size_t largestChunk() const noexcept { return m_report.largestChunk; }
  /// The report of the points played so far (quantiles over the voxels classified so far).
  PlaybackReport report() const;

 private:
  const PointCloud& m_cloud;
  PlaybackOptions m_options;
  StreamingClassifier m_engine;
  PlaybackReport m_report;
  std::size_t m_position = 0;
  double m_previousFinish = 0.0;
  std::vector<std::uint8_t> m_dated;
};

/// Plays `cloud` (acquisition order) through a new StreamingClassifier. Progress "playback".
PlaybackReport playBack(const PointCloud& cloud, const PlaybackOptions& options,
                        const MixtureModel& model, TaskContext& task = TaskContext::none());

/// Frame-by-frame playback (KITTI: one sweep per frame in the sensor frame, no poses): each frame
/// is voxelized, featured and classified on its own, and must be done before the next arrives.
struct FrameTiming {
  std::size_t points = 0;
  std::size_t voxels = 0;
  std::size_t classifiedVoxels = 0;
  double seconds = 0.0;  ///< voxelize + support + features + classes of the frame
};
/// Frames through the batch pipeline (a frame arrives whole: radix-sort voxelization, the
/// settings' support method, fast by default, features, mixture classes), reusing its buffers
/// from frame to frame so that a warm frame touches no fresh pages.
class FramePlayer {
 public:
  /// `model` must outlive the player. Throws ParameterError for bad settings.
  FramePlayer(const AnalysisSettings& settings, const MixtureModel& model);
  FrameTiming play(const PointCloud& frame);
  const VoxelClasses& classes() const noexcept { return m_classes; }
  /// The last frame's grid and features (its classes reach the points through the grid).
  const FeatureRun& run() const noexcept { return m_run; }

 private:
  AnalysisSettings m_settings;
  const MixtureModel& m_model;
  FeatureRun m_run;
  VoxelClasses m_classes;
};

/// The latency quantile q in [0, 1] (seconds) of the voxels classified at least once; with a
/// creation window, of those created in [from, to) only.
double latencyQuantile(const std::vector<VoxelTimes>& times, double q);
double latencyQuantile(const std::vector<VoxelTimes>& times, double q, double from, double to);

}  // namespace lidarscope::core
