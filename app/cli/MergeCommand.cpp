// lidarscope-cli merge MANIFEST --outputs DIR [--out OUT]: checks a tiled batch's outputs
// against its manifest (every tile there once, with its core points only) and joins them into
// one cloud in the inputs' order; without --out the outputs stay as tiles, checked.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/batch/TileManifest.h"
#include "core/cloud/CloudSubset.h"
#include "core/common/Error.h"
#include "core/io/CloudIo.h"

namespace lidarscope::app {

namespace {
struct MergeArguments {
  std::string manifest;
  std::string outputsDir;
  std::string output;
  CommonOptions common;
  OutputOptions writing;
};

/// The clouds in `dir` by stem (tile_3_-2 -> its files), listed once: a batch has thousands of
/// tiles.
std::map<std::string, std::vector<std::string>> outputsByStem(const std::string& dir) {
  std::map<std::string, std::vector<std::string>> outputs;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() != ".json") {
      outputs[entry.path().stem().string()].push_back(entry.path().string());
    }
  }
  return outputs;
}

/// The one output of `tile`. Throws IoError naming the tile.
std::string outputOf(const std::map<std::string, std::vector<std::string>>& outputs,
                     const std::string& dir, const core::TileKey& tile) {
  const auto found = outputs.find(tile.name());
  if (found == outputs.end()) {
    throw core::IoError(dir, tile.name(),
                        "no output of this tile (a cloud named " + tile.name() + ".*)");
  }
  if (found->second.size() > 1) {
    throw core::IoError(
        dir, tile.name(),
        "two outputs of this tile: " + found->second[0] + " and " + found->second[1]);
  }
  return found->second.front();
}

/// The settings in a tile output's summary (the command's --json beside it, as the batch driver
/// writes it), null when there is none.
nlohmann::json settingsOf(const std::string& output) {
  const std::filesystem::path summary = std::filesystem::path(output).replace_extension(".json");
  if (!std::filesystem::exists(summary)) {
    return nullptr;
  }
  std::ifstream in(summary);
  nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
  if (json.is_discarded() || !json.is_object()) {
    throw core::IoError(summary.string(), "", "not a command's JSON summary");
  }
  nlohmann::json settings = nlohmann::json::object();
  for (const char* key :
       {"classifier", "voxel", "radius", "radii", "method", "min_support", "component_join"}) {
    if (json.contains(key)) {
      settings[key] = json[key];
    }
  }
  return settings;
}
}  // namespace

CommandRunner addMergeCommand(CLI::App& cli) {
  auto arguments = std::make_shared<MergeArguments>();
  CLI::App* command = cli.add_subcommand(
      "merge", "Check a tiled batch's outputs against its manifest and join them into one cloud");
  command->add_option("manifest", arguments->manifest, "The manifest.json of `tile`")->required();
  command
      ->add_option("--outputs", arguments->outputsDir,
                   "Folder of the tiles' outputs, one per tile named after it (tile_3_-2.las)")
      ->required();
  command->add_option("--out", arguments->output,
                      "The joined cloud; without it the outputs are checked and stay as tiles");
  addCommonFlags(*command, arguments->common);
  addWriteFlags(*command, arguments->writing);
  return [arguments]() {
    const auto start = std::chrono::steady_clock::now();
    auto task = makeTask(arguments->common);
    validateOutputOptions(arguments->writing);
    const core::TileManifest manifest = core::TileManifest::load(arguments->manifest);
    core::PointCloud joined;
    nlohmann::json firstSettings;
    std::string firstTile;
    const auto outputs = outputsByStem(arguments->outputsDir);
    for (const core::TileEntry& tile : manifest.tiles) {
      task.checkCancelled();
      const std::string path = outputOf(outputs, arguments->outputsDir, tile.key);
      // Every tile computed with the same settings, when their summaries say.
      const nlohmann::json settings = settingsOf(path);
      if (firstTile.empty()) {
        firstSettings = settings;
        firstTile = tile.key.name();
      } else if (settings != firstSettings) {
        throw core::IoError(
            path, tile.key.name(),
            "computed with other settings than " + firstTile + " (" +
                (settings.is_null() ? std::string("no summary") : settings.dump()) + " against " +
                (firstSettings.is_null() ? std::string("no summary") : firstSettings.dump()) + ")");
      }
      auto read = readInputCloud(path, arguments->common, task);
      if (read.cloud.size() != tile.corePoints) {
        throw core::IoError(path, tile.key.name(),
                            "holds " + std::to_string(read.cloud.size()) +
                                " points, the tile's core has " + std::to_string(tile.corePoints) +
                                " (an output with its halo, or of another batch)");
      }
      if (read.cloud.findField(core::kTileSourceField) == nullptr) {
        throw core::IoError(path, tile.key.name(),
                            std::string("has no '") + core::kTileSourceField +
                                "' field: not an output of this batch's tiles");
      }
      if (joined.empty()) {
        joined = std::move(read.cloud);
      } else {
        try {
          joined.append(read.cloud);
        } catch (const std::invalid_argument&) {
          throw core::IoError(path, tile.key.name(),
                              "its fields differ from the other tiles' outputs (computed with "
                              "other settings?)");
        }
      }
    }
    // Back in the inputs' order; every input point exactly once.
    const core::PointField& source = joined.field(core::kTileSourceField);
    std::vector<std::uint32_t> order(manifest.points, UINT32_MAX);
    for (std::size_t p = 0; p < joined.size(); ++p) {
      const auto index = static_cast<std::size_t>(source.valueAsDouble(p));
      if (index >= order.size() || order[index] != UINT32_MAX) {
        throw core::IoError(arguments->outputsDir, "point " + std::to_string(index),
                            "an input point twice or out of range: the outputs are not of "
                            "this manifest's tiles");
      }
      order[index] = static_cast<std::uint32_t>(p);
    }
    if (arguments->output.empty()) {
      std::printf("%zu tiles checked: %zu points, each once\n", manifest.tiles.size(),
                  joined.size());
      return 0;
    }
    core::PointCloud merged = core::gatherPoints(joined, order);
    merged.removeField(core::kTileSourceField);
    merged.removeField(core::kTileHaloField);
    writeOutputCloud(arguments->output, merged, arguments->writing, {}, task);
    if (arguments->common.json) {
      const nlohmann::json summary = {{"manifest", arguments->manifest},
                                      {"output", arguments->output},
                                      {"tiles", manifest.tiles.size()},
                                      {"points", merged.size()},
                                      {"total_s", secondsSince(start)}};
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf("merged %zu tiles, %zu points; wrote %s\n", manifest.tiles.size(), merged.size(),
                  arguments->output.c_str());
    }
    return 0;
  };
}

}  // namespace lidarscope::app
