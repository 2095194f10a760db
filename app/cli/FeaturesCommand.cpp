// lidarscope-cli features IN OUT: voxelise, support sums, eigen features; per-point fields in OUT.
// With --radii, the features at each radius from one voxel grid (only the support sums and the
// features are recomputed per radius), in fields named for their radius.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/common/Error.h"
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
  std::string radiiText;  ///< several support radii; empty: --radius alone
};

/// The fields of one radius among several end in it, in whole centimetres ("_r80cm") or else
/// millimetres ("_r125mm"): names every format keeps as they are (PLY and PCD have no '.').
std::string radiusSuffix(double radius) {
  char text[48];
  const double centimetres = radius * 100.0;
  const double millimetres = radius * 1000.0;
  if (std::abs(centimetres - std::round(centimetres)) < 1e-6) {
    std::snprintf(text, sizeof text, "_r%.0fcm", centimetres);
  } else if (std::abs(millimetres - std::round(millimetres)) < 1e-6) {
    std::snprintf(text, sizeof text, "_r%.0fmm", millimetres);
  } else {
    std::snprintf(text, sizeof text, "_r%.0fum", radius * 1e6);
  }
  return text;
}

/// The features at every radius after the first, which run() computed: on the same grid when
/// it kept its moments, else (a run in tiles) a full run per radius. Their fields are attached
/// as computed ones, each radius keeping its own features. Returns each radius's seconds.
nlohmann::json addRadii(core::FeatureRun& run, core::PointCloud& cloud,
                        core::AnalysisSettings settings, const std::vector<double>& radii,
                        core::TaskContext& task) {
  nlohmann::json each = nlohmann::json::array();
  const auto timingOf = [&run](double radius) {
    return nlohmann::json{{"radius", radius},
                          {"k", run.support().stats.k},
                          {"reads_per_voxel", run.support().stats.readsPerVoxel()},
                          {"support_s", run.timings().supportSeconds},
                          {"features_s", run.timings().featuresSeconds}};
  };
  run.attachToPoints(cloud, core::FieldStorage::Computed, radiusSuffix(radii.front()));
  each.push_back(timingOf(radii.front()));
  for (std::size_t r = 1; r < radii.size(); ++r) {
    settings.supportRadius = radii[r];
    if (run.grid().hasMoments()) {
      run.rerunSupport(settings, task);
    } else {
      run.run(cloud, settings, task);
    }
    run.attachToPoints(cloud, core::FieldStorage::Computed, radiusSuffix(radii[r]));
    each.push_back(timingOf(radii[r]));
  }
  return each;
}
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
  command->add_option(
      "--radii", arguments->radiiText,
      "Several support radii (comma-separated, e.g. 0.2,0.4,0.8,1.6): the features at "
      "each from one voxel grid, in fields named for it (linearity_r80cm, ...)");
  command
      ->add_option(
          "--repeat", arguments->repeat,
          "Also time N-1 warm reruns in the same process (buffers reused); JSON gets the medians")
      ->check(CLI::Range(1, 1000));
  return [arguments]() {
    core::AnalysisSettings settings = settingsFrom(arguments->analysis, arguments->common);
    const std::vector<double> radii = parseRadii("--radii", arguments->radiiText);
    if (!radii.empty()) {
      if (arguments->analysis.radiusFlag->count() > 0) {
        throw core::ParameterError("give --radius or --radii, not both");
      }
      if (arguments->repeat > 1) {
        throw core::ParameterError("--repeat times one radius: drop it with --radii");
      }
      for (std::size_t r = 0; r < radii.size(); ++r) {
        if (std::find(radii.begin(), radii.begin() + static_cast<std::ptrdiff_t>(r), radii[r]) !=
            radii.begin() + static_cast<std::ptrdiff_t>(r)) {
          throw core::ParameterError("--radii lists " + std::to_string(radii[r]) + " twice");
        }
      }
      settings.supportRadius = radii.front();
      settings.validate();
    }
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
    nlohmann::json perRadius;
    if (radii.empty()) {
      run.attachToPoints(read.cloud, core::FieldStorage::Computed);
    } else {
      perRadius = addRadii(run, read.cloud, settings, radii, task);
    }
    const double attachSeconds = secondsSince(attachStart);
    const auto writeStart = std::chrono::steady_clock::now();
    keepTileCore(read.cloud, arguments->writing);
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
      if (!perRadius.is_null()) {
        // Per radius its support and features; compute_s the grid once and every radius.
        double compute = timings.voxelizeSeconds;
        for (const nlohmann::json& radius : perRadius) {
          compute += radius["support_s"].get<double>() + radius["features_s"].get<double>();
        }
        for (const char* single : {"radius", "k", "reads_per_voxel", "support_s", "features_s"}) {
          summary.erase(single);
        }
        summary["radii"] = perRadius;
        summary["compute_s"] = compute;
        summary["attach_s"] = attachSeconds - (compute - timings.totalSeconds());
        summary["total_s"] =
            readSeconds + compute + summary["attach_s"].get<double>() + writeSeconds;
      }
      if (!warmCompute.empty()) {
        summary["warm"] = {{"runs", warmCompute.size()},
                           {"voxelize_s", median(warmVoxelize)},
                           {"support_s", median(warmSupport)},
                           {"features_s", median(warmFeatures)},
                           {"compute_s", median(warmCompute)}};
      }
      std::printf("%s\n", summary.dump(2).c_str());
    } else if (!radii.empty()) {
      std::string list;
      for (const double radius : radii) {
        list += (list.empty() ? "" : ", ") + radiusSuffix(radius).substr(2);
      }
      std::printf("%zu points, %zu voxels, %s support at %zu radii (%s) from one grid; wrote %s\n",
                  read.cloud.size(), run.grid().voxelCount(),
                  std::string(core::methodName(settings.method)).c_str(), radii.size(),
                  list.c_str(), arguments->output.c_str());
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
