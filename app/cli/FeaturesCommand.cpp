// lidarscope-cli features IN OUT: voxelise, support sums, eigen features; per-point fields in OUT.

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/pipeline/FeaturePipeline.h"

namespace lidarscope::app {

namespace {
struct FeaturesArguments {
  std::string input;
  std::string output;
  CommonOptions common;
  OutputOptions writing;
  AnalysisOptions analysis;
  int repeat = 1;
  std::size_t pointsPerTile = core::kOneShotPointsPerTile;
};
}  // namespace

CommandRunner addFeaturesCommand(CLI::App& cli) {
  auto arguments = std::make_shared<FeaturesArguments>();
  CLI::App* command =
      cli.add_subcommand("features", "Per-point eigen features from voxel support regions");
  command->add_option("input", arguments->input, "Input cloud")->required();
  command->add_option("output", arguments->output, "Output cloud with the feature fields")
      ->required();
  addCommonFlags(*command, arguments->common);
  addWriteFlags(*command, arguments->writing);
  addReadFlags(*command, arguments->common);
  addAnalysisFlags(*command, arguments->analysis);
  addTilingFlag(*command, arguments->pointsPerTile);
  command
      ->add_option(
          "--repeat", arguments->repeat,
          "Also time N-1 warm reruns in the same process (buffers reused); JSON gets the medians")
      ->check(CLI::Range(1, 1000));
  return [arguments]() {
    const core::AnalysisSettings settings = settingsFrom(arguments->analysis, arguments->common);
    auto task = makeTask(arguments->common);
    validateOutputOptions(arguments->writing);
    const auto start = std::chrono::steady_clock::now();
    auto read = readInputCloud(arguments->input, arguments->common, task);
    const double readSeconds = secondsSince(start);
    core::FeatureRun run;
    // One run frees its scratch as it goes and holds a tile's grid at a time; warm reruns keep
    // the whole grid and its buffers (they measure the reuse).
    if (arguments->repeat == 1) {
      run.setBufferPolicy(core::BufferPolicy::Release);
      run.setTiling(arguments->pointsPerTile);
    }
    run.run(read.cloud, settings, task);
    const core::FeatureTimings cold = run.timings();
    std::vector<double> warmVoxelize;
    std::vector<double> warmSupport;
    std::vector<double> warmFeatures;
    std::vector<double> warmCompute;
    for (int r = 1; r < arguments->repeat; ++r) {
      run.run(read.cloud, settings, task);
      warmVoxelize.push_back(run.timings().voxelizeSeconds);
      warmSupport.push_back(run.timings().supportSeconds);
      warmFeatures.push_back(run.timings().featuresSeconds);
      warmCompute.push_back(run.timings().totalSeconds());
    }
    const auto attachStart = std::chrono::steady_clock::now();
    run.attachToPoints(read.cloud, core::FieldStorage::Computed);
    const double attachSeconds = secondsSince(attachStart);
    const auto writeStart = std::chrono::steady_clock::now();
    writeOutputCloud(arguments->output, read.cloud, arguments->writing, {}, task);
    const double writeSeconds = secondsSince(writeStart);
    std::size_t withFeatures = 0;
    for (const auto& f : run.features()) {
      withFeatures += f.valid ? 1 : 0;
    }
    const core::FeatureTimings& timings = cold;
    if (arguments->common.json) {
      nlohmann::json summary = {
          {"input", arguments->input},
          {"output", arguments->output},
          {"points", read.cloud.size()},
          {"voxels", run.grid().voxelCount()},
          {"voxels_with_features", withFeatures},
          {"method", std::string(core::methodName(settings.method))},
          {"radius", settings.supportRadius},
          {"voxel", settings.voxelSize},
          {"k", run.support().stats.k},
          {"reads_per_voxel", run.support().stats.readsPerVoxel()},
          {"read_s", readSeconds},
          {"voxelize_s", timings.voxelizeSeconds},
          {"support_s", timings.supportSeconds},
          {"features_s", timings.featuresSeconds},
          {"compute_s", timings.totalSeconds()},
          {"attach_s", attachSeconds},
          {"write_s", writeSeconds},
          {"total_s", readSeconds + timings.totalSeconds() + attachSeconds + writeSeconds}};
      if (!warmCompute.empty()) {
        summary["warm"] = {{"runs", warmCompute.size()},
                           {"voxelize_s", median(warmVoxelize)},
                           {"support_s", median(warmSupport)},
                           {"features_s", median(warmFeatures)},
                           {"compute_s", median(warmCompute)}};
      }
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf(
          "%zu points, %zu voxels (%zu with features), %s support r = %g m: "
          "voxelize %.3f s, support %.3f s, features %.3f s; wrote %s\n",
          read.cloud.size(), run.grid().voxelCount(), withFeatures,
          std::string(core::methodName(settings.method)).c_str(), settings.supportRadius,
          timings.voxelizeSeconds, timings.supportSeconds, timings.featuresSeconds,
          arguments->output.c_str());
    }
    return 0;
  };
}

}  // namespace lidarscope::app
