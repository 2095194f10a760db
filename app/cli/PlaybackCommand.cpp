// lidarscope-cli playback IN: streams the cloud in acquisition order at a sensor rate through
// incremental voxelisation, features and classification; reports the creation-to-class latency.

#include <cstdio>
#include <memory>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "app/cli/ModelOptions.h"
#include "core/io/AtomicFile.h"
#include "core/playback/Playback.h"
#include "core/report/ReportTables.h"

namespace lidarscope::app {

namespace {
struct PlaybackArguments {
  std::string input;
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
}  // namespace

CommandRunner addPlaybackCommand(CLI::App& cli) {
  auto arguments = std::make_shared<PlaybackArguments>();
  CLI::App* command = cli.add_subcommand(
      "playback", "Stream a cloud in acquisition order: incremental features and classes, latency per voxel");
  command->add_option("input", arguments->input, "Cloud in acquisition order")->required();
  command->add_option("--rate", arguments->options.rate, "Points per second (default 100000; 0: as fast as possible)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--chunk", arguments->options.chunkPoints, "Points per chunk (default 1000)")
      ->check(CLI::PositiveNumber);
  command->add_option("--streaming", arguments->method,
                      "Support update: incremental (default), direct, or default (the seed's scan along --scan-axis)")
      ->check(CLI::IsMember({"incremental", "direct", "default"}));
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
    auto read = core::io::readCloud(arguments->input, readOptionsFrom(arguments->common), task);
    const core::PlaybackReport report = core::playBack(read.cloud, options, model, task);
    if (!arguments->output.empty()) {
      writeVoxelTimes(arguments->output, report);
    }
    if (arguments->common.json) {
      const nlohmann::json summary = {{"input", arguments->input},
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
