#include "core/playback/SustainableRate.h"

#include <cmath>
#include <memory>

#include "core/common/Error.h"

namespace lidarscope::core {

namespace {

/// Plays the whole cloud in `session` (just constructed or restarted at the probe's rate).
RateProbe probe(PlaybackSession& session, const PointCloud& cloud, double rate, TaskContext& task) {
  session.advanceTo(cloud.size(), task);
  const PlaybackReport report = session.report();
  const double duration = static_cast<double>(cloud.size() - 1) / rate;  // last arrival
  RateProbe result;
  result.rate = rate;
  result.t90 = report.t90;
  result.t90Early = latencyQuantile(report.times, 0.9, 0.25 * duration, 0.5 * duration);
  result.t90Late = latencyQuantile(report.times, 0.9, 0.75 * duration, duration + 1.0);
  result.computeSeconds = report.computeSeconds;
  result.largestChunk = report.largestChunk;
  result.points = cloud.size();
  result.bounded = latencyBounded(result);
  return result;
}

}  // namespace

bool latencyBounded(const RateProbe& probe) {
  return probe.t90Late <= 1.5 * probe.t90Early + 0.010 && 8 * probe.largestChunk <= probe.points;
}

SustainableRate searchSustainableRate(const std::function<RateProbe(double rate)>& play,
                                      double lowest, int refinements) {
  if (!(lowest > 0.0) || !std::isfinite(lowest) || refinements < 0) {
    throw ParameterError(
        "sustainable rate: the lowest rate must be positive and the refinements >= 0");
  }
  SustainableRate result;
  const auto bounded = [&](double rate) {
    result.probes.push_back(play(rate));
    return result.probes.back().bounded;
  };
  double good = 0.0;
  double bad = lowest;
  for (int doubling = 0; doubling < 24 && bounded(bad); ++doubling) {
    good = bad;
    bad *= 2.0;
  }
  if (good == 0.0) {
    return result;  // not even the lowest
  }
  for (int step = 0; step < refinements; ++step) {
    const double middle = std::sqrt(good * bad);
    if (bounded(middle)) {
      good = middle;
    } else {
      bad = middle;
    }
  }
  result.rate = good;
  return result;
}

SustainableRate findSustainableRate(const PointCloud& cloud, const PlaybackOptions& options,
                                    const MixtureModel& model, double lowest, int refinements,
                                    ProbeEngine engine, TaskContext& task) {
  if (cloud.size() < 2) {
    throw ParameterError("sustainable rate: the cloud needs at least two points");
  }
  PlaybackOptions adaptive = options;
  adaptive.adaptiveChunks = true;
  adaptive.rate = lowest;
  std::unique_ptr<PlaybackSession> session;  // kept from probe to probe when warm
  const auto play = [&](double rate) {
    if (session == nullptr || engine == ProbeEngine::Cold) {
      adaptive.rate = rate;
      session.reset();  // the old engine's memory goes before the new one's is touched
      session = std::make_unique<PlaybackSession>(cloud, adaptive, model);
    } else {
      session->restart(rate);
    }
    return probe(*session, cloud, rate, task);
  };
  const double most = 24.0 + refinements;
  std::size_t played = 0;
  return searchSustainableRate(
      [&](double rate) {
        task.reportProgress(static_cast<double>(played++) / most, "sustainable rate");
        const RateProbe first = play(rate);
        if (first.bounded) {
          return first;
        }
        // This machine stalls now and then; a rate counts as too fast only if it falls behind
        // twice.
        const RateProbe again = play(rate);
        return again.bounded || again.t90Late < first.t90Late ? again : first;
      },
      lowest, refinements);
}

}  // namespace lidarscope::core
