#pragma once
// The highest rate a playback sustains: played with adaptive chunks (each update takes the whole
// backlog), a rate is sustained when the latency stays bounded over the run, i.e. the voxels
// created late in the stream wait no longer than those created early. Found by doubling, then
// bisection on a log scale.

#include <functional>
#include <vector>

#include "core/playback/Playback.h"

namespace lidarscope::core {

/// One playback at a trial rate.
struct RateProbe {
  double rate = 0.0;      ///< points per second
  double t90 = 0.0;       ///< seconds, every voxel
  double t90Early = 0.0;  ///< voxels created in the second quarter of the stream
  double t90Late = 0.0;   ///< voxels created in its last quarter
  double computeSeconds = 0.0;
  std::size_t largestChunk = 0;
  std::size_t points = 0;  ///< of the cloud played
  bool bounded = false;
};

struct SustainableRate {
  double rate = 0.0;              ///< the highest bounded rate probed (0: even the lowest was not)
  std::vector<RateProbe> probes;  ///< in the order played
};

/// Bounded: t90 of the last quarter <= 1.5 x t90 of the second quarter + 10 ms (falling behind
/// makes the late latencies grow with the run; the first quarter holds the start-up), and no
/// chunk took more than an eighth of the cloud (a stream swallowed by a few chunks says nothing
/// about keeping up: every voxel then waits alike).
bool latencyBounded(const RateProbe& probe);

/// The search: `play(rate)` from `lowest` up, doubling while bounded (at most 24 times), then
/// `refinements` bisection steps (geometric means) between the last bounded and the first not.
SustainableRate searchSustainableRate(const std::function<RateProbe(double rate)>& play,
                                      double lowest, int refinements);

/// Where the search's probes get their engine.
enum class ProbeEngine {
  /// One engine replayed from probe to probe (PlaybackSession::restart): its buffers stay mapped,
  /// as in a long-running process that has its memory. The first probe is cold.
  Warm,
  /// A new engine per probe: every page of its buffers is first touched during the stream,
  /// charged to the chunks that touch them.
  Cold,
};

/// The search over adaptive playbacks of `cloud` (options.rate ignored, adaptive chunks forced);
/// a rate that falls behind is played once more and counts as bounded if the second run is (one
/// stall of a noisy machine would otherwise end the search low). Cancellable, progress
/// "sustainable rate".
SustainableRate findSustainableRate(const PointCloud& cloud, const PlaybackOptions& options,
                                    const MixtureModel& model, double lowest = 100000.0,
                                    int refinements = 5, ProbeEngine engine = ProbeEngine::Warm,
                                    TaskContext& task = TaskContext::none());

}  // namespace lidarscope::core
