// lidarscope-cli playback IN: streams the cloud in acquisition order at a sensor rate through
// incremental voxelisation, features and classification; reports the creation-to-class latency.

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "app/cli/ModelOptions.h"
#include "core/common/Error.h"
#include "core/common/Quantiles.h"
#include "core/io/AtomicFile.h"
#include "core/playback/Playback.h"
#include "core/playback/SustainableRate.h"
#include "core/report/ReportTables.h"

namespace lidarscope::app {

namespace {
struct PlaybackArguments {
  std::vector<std::string> inputs;
  double frameRate = 0.0;  ///< > 0: every input is one frame, arriving at this rate (Hz)
  std::string output;
  std::string method = "incremental";
  bool findRate = false;
  bool coldProbes = false;
  int repeat = 1;
  core::PlaybackOptions options;
  ModelOptions model;
  CommonOptions common;
  AnalysisOptions analysis;
};

void writeVoxelTimes(const std::string& path, const core::PlaybackReport& report) {
  core::io::AtomicFile file(path);
  file.write(core::voxelTimesCsv(report.times));
  file.commit();
}
// Frame by frame: each frame on its own, due before the next one arrives.
int playFrames(const PlaybackArguments& arguments, const core::PlaybackOptions& options,
               const core::MixtureModel& model, core::TaskContext& task) {
  const double period = 1.0 / arguments.frameRate;
  std::vector<double> seconds;
  std::size_t late = 0;
  std::size_t points = 0;
  std::size_t voxels = 0;
  std::size_t classified = 0;
  core::FramePlayer player(options.settings, model);
  for (std::size_t f = 0; f < arguments.inputs.size(); ++f) {
    task.checkCancelled();
    const auto read = readInputCloud(arguments.inputs[f], arguments.common, task);
    const core::FrameTiming frame = player.play(read.cloud);
    seconds.push_back(frame.seconds);
    late += frame.seconds > period ? 1 : 0;
    points += frame.points;
    voxels += frame.voxels;
    classified += frame.classifiedVoxels;
    task.reportProgress(static_cast<double>(f + 1) / static_cast<double>(arguments.inputs.size()),
                        "frames");
  }
  std::vector<double> sorted = seconds;
  const core::Quantiles q = core::quantiles(sorted);
  const double worst = *std::max_element(seconds.begin(), seconds.end());
  if (arguments.common.json) {
    const nlohmann::json summary = {
        {"frames", seconds.size()},
        {"frame_rate_hz", arguments.frameRate},
        {"pipeline", "batch per frame (support method " +
                         std::string(core::methodName(options.settings.method)) + ")"},
        {"points", points},
        {"voxels", voxels},
        {"classified_voxels", classified},
        {"frame_ms_median", 1000.0 * q.median},
        {"frame_ms_p90", 1000.0 * q.p90},
        {"frame_ms_max", 1000.0 * worst},
        {"late_frames", late},
        {"frame_ms", [&] {
           nlohmann::json each = nlohmann::json::array();
           for (const double s : seconds) each.push_back(1000.0 * s);
           return each;
         }()}};
    std::printf("%s\n", summary.dump(2).c_str());
  } else {
    std::printf(
        "%zu frames at %g Hz (batch per frame): %.1f ms per frame median, %.1f ms p90, %.1f ms "
        "worst; %zu of %zu frames "
        "took longer than the %.0f ms between frames\n",
        seconds.size(), arguments.frameRate, 1000.0 * q.median, 1000.0 * q.p90, 1000.0 * worst,
        late, seconds.size(), 1000.0 * period);
  }
  return 0;
}
// --find-rate: adaptive playbacks at rising rates, the highest with bounded latency.
int findRate(const PlaybackArguments& arguments, const core::PlaybackOptions& options,
             const core::MixtureModel& model, const core::PointCloud& cloud,
             core::TaskContext& task) {
  const core::ProbeEngine engine =
      arguments.coldProbes ? core::ProbeEngine::Cold : core::ProbeEngine::Warm;
  const core::SustainableRate found =
      core::findSustainableRate(cloud, options, model, 100000.0, 5, engine, task);
  const char* engineName = arguments.coldProbes ? "cold" : "warm";
  if (arguments.common.json) {
    nlohmann::json probes = nlohmann::json::array();
    for (const core::RateProbe& p : found.probes) {
      probes.push_back({{"rate", p.rate},
                        {"t90_ms", 1000.0 * p.t90},
                        {"t90_second_quarter_ms", 1000.0 * p.t90Early},
                        {"t90_last_quarter_ms", 1000.0 * p.t90Late},
                        {"compute_s", p.computeSeconds},
                        {"largest_chunk", p.largestChunk},
                        {"bounded", p.bounded}});
    }
    const nlohmann::json summary = {{"input", arguments.inputs.front()},
                                    {"streaming", arguments.method},
                                    {"points", cloud.size()},
                                    {"min_chunk", options.chunkPoints},
                                    {"engine", engineName},
                                    {"sustainable_rate", found.rate},
                                    {"probes", probes}};
    std::printf("%s\n", summary.dump(2).c_str());
  } else {
    for (const core::RateProbe& p : found.probes) {
      const char* verdict = p.bounded                       ? "bounded"
                            : 8 * p.largestChunk > p.points ? "a chunk took over 1/8 of the cloud"
                                                            : "falls behind";
      std::printf(
          "%12.0f points/s: t90 %.1f ms (second quarter %.1f, last %.1f), largest chunk %zu: %s\n",
          p.rate, 1000.0 * p.t90, 1000.0 * p.t90Early, 1000.0 * p.t90Late, p.largestChunk, verdict);
    }
    std::printf(
        "highest sustainable rate (%s, adaptive chunks of at least %zu points, %s engine): %.3g "
        "points/s\n",
        arguments.method.c_str(), options.chunkPoints, engineName, found.rate);
  }
  return 0;
}
}  // namespace

CommandRunner addPlaybackCommand(CLI::App& cli) {
  auto arguments = std::make_shared<PlaybackArguments>();
  CLI::App* command = cli.add_subcommand(
      "playback",
      "Stream a cloud in acquisition order: incremental features and classes, latency per voxel");
  command
      ->add_option(
          "inputs", arguments->inputs,
          "Cloud in acquisition order; with --frame-rate, one frame per file (KITTI sweeps)")
      ->required();
  command
      ->add_option("--frame-rate", arguments->frameRate,
                   "Frame by frame: each input is a frame arriving at this rate in Hz (KITTI: 10), "
                   "voxelized, featured and classified on its own in the sensor frame")
      ->check(kPositive);
  command
      ->add_option("--rate", arguments->options.rate,
                   "Points per second (default 100000; 0: as fast as possible)")
      ->check(kNonNegative);
  command->add_option("--chunk", arguments->options.chunkPoints, "Points per chunk (default 1000)")
      ->check(kPositive);
  command->add_flag(
      "--adaptive", arguments->options.adaptiveChunks,
      "Each update takes every point that arrived while the previous one ran (at least --chunk): "
      "a live system's way with a backlog");
  command->add_flag(
      "--find-rate", arguments->findRate,
      "Find the highest rate with bounded latency: adaptive playbacks from 100,000 points/s, "
      "doubling, then bisection (t90 of the last quarter within 1.5x that of the second + 10 ms; a "
      "rate "
      "that falls behind is tried twice). The probes replay one engine, its buffers kept (warm)");
  command->add_flag(
      "--cold", arguments->coldProbes,
      "With --find-rate: a new engine per probe, its pages first touched during the stream");
  command
      ->add_option(
          "--repeat", arguments->repeat,
          "Also time N-1 warm replays in the same engine (buffers reused); JSON gets their medians")
      ->check(CLI::Range(1, 1000));
  command
      ->add_option("--streaming", arguments->method,
                   "Support update (default incremental; --method M picks the same on a cloud): " +
                       supportMethodHelp(true))
      ->check(supportMethodValidator(true));
  command->add_option("--out", arguments->output,
                      "CSV per voxel: creation, first and last classification times");
  arguments->model.bundled = core::mixturesModelPath();  // playback streams with mixtures
  addModelFlags(*command, arguments->model);
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  addAnalysisFlags(*command, arguments->analysis);
  return [arguments, command]() {
    core::AnalysisSettings settings = settingsFrom(arguments->analysis, arguments->common);
    const core::ClassifierModel loaded = loadModel(arguments->model, arguments->analysis, settings);
    if (loaded.mixtures() == nullptr) {
      throw core::ParameterError(
          "playback classifies with mixtures (one radius, updated as "
          "points arrive); this is a " +
          core::modelKindName(loaded.kind()) + " model");
    }
    const core::MixtureModel& model = *loaded.mixtures();
    core::PlaybackOptions options = arguments->options;
    options.settings = settings;
    // A cloud streams with --streaming; --method names the same four methods (the one the frames
    // of --frame-rate use in batch), so on a cloud it picks the streaming method too.
    if (arguments->frameRate == 0.0 && command->count("--method") > 0) {
      if (command->count("--streaming") > 0 &&
          core::parseSupportMethod(arguments->method, true) !=
              core::parseSupportMethod(arguments->analysis.method, true)) {
        throw core::ParameterError("--method " + arguments->analysis.method + " and --streaming " +
                                   arguments->method + " disagree: give one");
      }
      arguments->method = arguments->analysis.method;
    }
    options.method = core::parseSupportMethod(arguments->method, true);
    options.validate();
    auto task = makeTask(arguments->common);
    if (arguments->findRate &&
        (arguments->frameRate > 0.0 || !arguments->output.empty() || arguments->repeat > 1)) {
      throw core::ParameterError(
          "--find-rate plays one cloud many times and writes no --out; drop --frame-rate / --out / "
          "--repeat");
    }
    if (arguments->coldProbes && !arguments->findRate) {
      throw core::ParameterError("--cold applies to --find-rate only");
    }
    if (arguments->repeat > 1 && arguments->frameRate > 0.0) {
      throw core::ParameterError(
          "--repeat replays one cloud; frames (--frame-rate) reuse their buffers already");
    }
    if (arguments->frameRate > 0.0) {
      return playFrames(*arguments, options, model, task);
    }
    if (arguments->inputs.size() != 1) {
      throw core::ParameterError("playback takes one cloud (or frames with --frame-rate HZ)");
    }
    const std::string& input = arguments->inputs.front();
    auto read = readInputCloud(input, arguments->common, task);
    if (arguments->findRate) {
      return findRate(*arguments, options, model, read.cloud, task);
    }
    core::PlaybackSession session(read.cloud, options, model);
    task.reportProgress(0.0, "playback");
    session.advanceTo(read.cloud.size(), task);
    const core::PlaybackReport report = session.report();  // the first run: cold
    std::vector<double> warmCompute;
    std::vector<core::ChunkPhases> warmPhases;
    for (int r = 1; r < arguments->repeat; ++r) {
      session.restart(options.rate);
      session.advanceTo(read.cloud.size(), task);
      warmCompute.push_back(session.computeSeconds());
      warmPhases.push_back(session.phases());
    }
    const auto warmMedian = [&](double core::ChunkPhases::*phase) {
      std::vector<double> values;
      for (const core::ChunkPhases& p : warmPhases) values.push_back(p.*phase);
      return median(values);
    };
    if (!arguments->output.empty()) {
      writeVoxelTimes(arguments->output, report);
    }
    if (arguments->common.json) {
      nlohmann::json summary = {{"input", input},
                                {"streaming", arguments->method},
                                {"rate", options.rate},
                                {"chunk", options.chunkPoints},
                                {"adaptive", options.adaptiveChunks},
                                {"points", report.points},
                                {"voxels", report.voxels},
                                {"classified_voxels", report.classifiedVoxels},
                                {"t50_ms", 1000.0 * report.t50},
                                {"t90_ms", 1000.0 * report.t90},
                                {"wall_s", report.wallSeconds},
                                {"compute_s", report.computeSeconds},
                                {"sustainable_rate", report.sustainableRate},
                                {"reads", report.reads},
                                {"chunks", report.chunks},
                                {"largest_chunk", report.largestChunk},
                                {"phase_s",
                                 {{"insert", report.phases.insert},
                                  {"support", report.phases.support},
                                  {"features", report.phases.features},
                                  {"classes", report.phases.classes}}}};
      if (!warmCompute.empty()) {
        summary["warm"] = {{"runs", warmCompute.size()},
                           {"compute_s", median(warmCompute)},
                           {"phase_s",
                            {{"insert", warmMedian(&core::ChunkPhases::insert)},
                             {"support", warmMedian(&core::ChunkPhases::support)},
                             {"features", warmMedian(&core::ChunkPhases::features)},
                             {"classes", warmMedian(&core::ChunkPhases::classes)}}}};
      }
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      const std::string chunks = options.adaptiveChunks
                                     ? "adaptive chunks (at least " +
                                           std::to_string(options.chunkPoints) + ", largest " +
                                           std::to_string(report.largestChunk) + ")"
                                     : "chunks of " + std::to_string(options.chunkPoints);
      std::printf(
          "%zu points in %s at %g points/s (%s): %zu voxels, %zu classified; "
          "latency t50 %.1f ms, t90 %.1f ms; compute %.3f s (sustains %.3g points/s)\n",
          report.points, chunks.c_str(), options.rate, arguments->method.c_str(), report.voxels,
          report.classifiedVoxels, 1000.0 * report.t50, 1000.0 * report.t90, report.computeSeconds,
          report.sustainableRate);
      if (!warmCompute.empty()) {
        std::printf("%zu warm replays (the engine's buffers reused): compute %.3f s median\n",
                    warmCompute.size(), median(warmCompute));
      }
    }
    return 0;
  };
}

}  // namespace lidarscope::app
