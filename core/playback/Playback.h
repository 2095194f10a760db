#pragma once
// Playback of a cloud in acquisition order at a sensor rate, through a StreamingClassifier, with
// the latency from a voxel's creation (the arrival of its first point) to its classification.
// Time is simulated from the measured compute time of each chunk: a chunk is ready when its last
// point has arrived, starts when it is ready and the previous chunk is done, and classifies its
// dirty voxels when it finishes.

#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/common/TaskContext.h"
#include "core/playback/StreamingClassifier.h"

namespace lidarscope::core {

struct PlaybackOptions {
  AnalysisSettings settings;
  StreamingMethod method = StreamingMethod::Incremental;
  double rate = 100000.0;         ///< points per second; 0 = as fast as possible
  std::size_t chunkPoints = 1000;  ///< 10 ms of the seed's 100,000 points/s ladar
  void validate() const;
};

struct VoxelTimes {
  double created = 0.0;               ///< seconds from the start
  double firstClassified = -1.0;      ///< -1: never classified (support stayed too small)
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
  std::vector<VoxelTimes> times;  ///< per voxel of the final grid
};

/// Plays `cloud` (acquisition order) through a new StreamingClassifier. Progress "playback".
PlaybackReport playBack(const PointCloud& cloud, const PlaybackOptions& options, const MixtureModel& model,
                        TaskContext& task = TaskContext::none());

/// The latency quantile q in [0, 1] (seconds) of the voxels classified at least once.
double latencyQuantile(const std::vector<VoxelTimes>& times, double q);

}  // namespace lidarscope::core
