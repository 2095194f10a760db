// lidarscope-cli playback IN: streams the cloud in acquisition order at a sensor rate through
// incremental voxelisation, features and classification; reports the creation-to-class latency.

#include <algorithm>
#include <cstdio>
#include <memory>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "app/cli/ModelOptions.h"
#include "core/analysis/Quantiles.h"
#include "core/common/Error.h"
#include "core/io/AtomicFile.h"
#include "core/playback/Playback.h"
#include "core/report/ReportTables.h"

namespace lidarscope::app {

namespace {
struct PlaybackArguments {
  std::vector<std::string> inputs;
  double frameRate = 0.0;  ///< > 0: every input is one frame, arriving at this rate (Hz)
  std::string output;
  std::string method = "incremental";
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
int playFrames(const PlaybackArguments& arguments, const core::PlaybackOptions& options, const core::MixtureModel& model,
               core::TaskContext& task) {
  const double period = 1.0 / arguments.frameRate;
  std::vector<double> seconds;
  std::size_t late = 0;
  std::size_t points = 0;
  std::size_t voxels = 0;
  std::size_t classified = 0;
  core::FramePlayer player(options.settings, model);
  for (std::size_t f = 0; f < arguments.inputs.size(); ++f) {
    task.checkCancelled();
    const auto read = core::io::readCloud(arguments.inputs[f], readOptionsFrom(arguments.common), task);
    const core::FrameTiming frame = player.play(read.cloud);
    seconds.push_back(frame.seconds);
    late += frame.seconds > period ? 1 : 0;
    points += frame.points;
    voxels += frame.voxels;
    classified += frame.classifiedVoxels;
    task.reportProgress(static_cast<double>(f + 1) / static_cast<double>(arguments.inputs.size()), "frames");
  }
  std::vector<double> sorted = seconds;
  const core::Quantiles q = core::quantiles(sorted);
  const double worst = *std::max_element(seconds.begin(), seconds.end());
  if (arguments.common.json) {
    const nlohmann::json summary = {{"frames", seconds.size()},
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
    std::printf("%zu frames at %g Hz (batch per frame): %.1f ms per frame median, %.1f ms p90, %.1f ms worst; %zu of %zu frames "
                "took longer than the %.0f ms between frames\n",
                seconds.size(), arguments.frameRate, 1000.0 * q.median, 1000.0 * q.p90,
                1000.0 * worst, late, seconds.size(), 1000.0 * period);
  }
  return 0;
}
}  // namespace

CommandRunner addPlaybackCommand(CLI::App& cli) {
  auto arguments = std::make_shared<PlaybackArguments>();
  CLI::App* command = cli.add_subcommand(
      "playback", "Stream a cloud in acquisition order: incremental features and classes, latency per voxel");
  command->add_option("inputs", arguments->inputs,
                      "Cloud in acquisition order; with --frame-rate, one frame per file (KITTI sweeps)")
      ->required();
  command->add_option("--frame-rate", arguments->frameRate,
                      "Frame by frame: each input is a frame arriving at this rate in Hz (KITTI: 10), "
                      "voxelized, featured and classified on its own in the sensor frame")
      ->check(CLI::PositiveNumber);
  command->add_option("--rate", arguments->options.rate, "Points per second (default 100000; 0: as fast as possible)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--chunk", arguments->options.chunkPoints, "Points per chunk (default 1000)")
      ->check(CLI::PositiveNumber);
  command->add_option("--streaming", arguments->method,
                      "Support update: incremental (default), direct, default (the seed's scan along --scan-axis), "
                      "optimized (its scan reusing along any axis) or fast (row prefix sums over the dirty voxels)")
      ->check(CLI::IsMember({"incremental", "direct", "default", "optimized", "fast"}));
  command->add_option("--out", arguments->output, "CSV per voxel: creation, first and last classification times");
  addModelFlags(*command, arguments->model);
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  addAnalysisFlags(*command, arguments->analysis);
  return [arguments]() {
    core::AnalysisSettings settings = settingsFrom(arguments->analysis, arguments->common);
    const core::MixtureModel model = loadModel(arguments->model, arguments->analysis, settings);
    core::PlaybackOptions options = arguments->options;
    options.settings = settings;
    options.method = core::parseStreamingMethod(arguments->method);
    options.validate();
    auto task = makeTask(arguments->common);
    if (arguments->frameRate > 0.0) {
      return playFrames(*arguments, options, model, task);
    }
    if (arguments->inputs.size() != 1) {
      throw core::ParameterError("playback takes one cloud (or frames with --frame-rate HZ)");
    }
    const std::string& input = arguments->inputs.front();
    auto read = core::io::readCloud(input, readOptionsFrom(arguments->common), task);
    const core::PlaybackReport report = core::playBack(read.cloud, options, model, task);
    if (!arguments->output.empty()) {
      writeVoxelTimes(arguments->output, report);
    }
    if (arguments->common.json) {
      const nlohmann::json summary = {{"input", input},
                                      {"streaming", arguments->method},
                                      {"rate", options.rate},
                                      {"chunk", options.chunkPoints},
                                      {"points", report.points},
                                      {"voxels", report.voxels},
                                      {"classified_voxels", report.classifiedVoxels},
                                      {"t50_ms", 1000.0 * report.t50},
                                      {"t90_ms", 1000.0 * report.t90},
                                      {"wall_s", report.wallSeconds},
                                      {"compute_s", report.computeSeconds},
                                      {"sustainable_rate", report.sustainableRate},
                                      {"reads", report.reads}};
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf("%zu points in chunks of %zu at %g points/s (%s): %zu voxels, %zu classified; "
                  "latency t50 %.1f ms, t90 %.1f ms; compute %.3f s (sustains %.3g points/s)\n",
                  report.points, options.chunkPoints, options.rate, arguments->method.c_str(), report.voxels,
                  report.classifiedVoxels, 1000.0 * report.t50, 1000.0 * report.t90, report.computeSeconds,
                  report.sustainableRate);
    }
    return 0;
  };
}

}  // namespace lidarscope::app
