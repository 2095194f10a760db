// lidarscope-cli join-components MANIFEST --parts DIR --out DIR: the middle step of a tiled batch
// whose classifier reads the component context (core/batch/ComponentJoin.h), between classify
// --component-parts (each tile's parts) and classify --joined-components (each tile's classes).

#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/batch/ComponentJoin.h"
#include "core/batch/TileManifest.h"
#include "core/common/Error.h"

namespace lidarscope::app {

namespace {
struct JoinComponentsArguments {
  std::string manifest;
  std::string partsDir;
  std::string outputDir;
  CommonOptions common;
};
}  // namespace

CommandRunner addJoinComponentsCommand(CLI::App& cli) {
  auto arguments = std::make_shared<JoinComponentsArguments>();
  CLI::App* command = cli.add_subcommand(
      "join-components",
      "Join every tile's component parts: each tile's whole components, for classify");
  command->add_option("manifest", arguments->manifest, "The manifest.json of `tile`")->required();
  command
      ->add_option("--parts", arguments->partsDir,
                   "Folder of the tiles' parts, one per tile named after it (tile_3_-2.parts)")
      ->required();
  command
      ->add_option("--out", arguments->outputDir,
                   "Folder for the tiles' joined components (tile_3_-2.components)")
      ->required();
  addCommonFlags(*command, arguments->common);
  return [arguments]() {
    const auto start = std::chrono::steady_clock::now();
    auto task = makeTask(arguments->common);
    const core::TileManifest manifest = core::TileManifest::load(arguments->manifest);
    std::vector<core::TileComponentParts> tiles;
    // The join's name: a checksum over its parts, the same in every tile's joined file.
    std::uint64_t joinId = 0xcbf29ce484222325ULL;
    std::size_t parts = 0;
    for (const core::TileEntry& entry : manifest.tiles) {
      task.checkCancelled();
      const std::string path =
          (std::filesystem::path(arguments->partsDir) / core::componentPartsFile(entry.key))
              .string();
      if (!std::filesystem::exists(path)) {
        throw core::IoError(path, entry.key.name(),
                            "no parts of this tile (classify --component-parts writes them)");
      }
      tiles.push_back(core::TileComponentParts::load(path));
      if (!(tiles.back().tile == entry.key)) {
        throw core::IoError(path, entry.key.name(),
                            "holds " + tiles.back().tile.name() + "'s parts, not this tile's");
      }
      joinId = (joinId ^ core::fileChecksum(path)) * 0x100000001b3ULL;
      parts += tiles.back().parts.size();
    }
    const std::vector<core::TileJoinedComponents> joined = core::joinComponentParts(tiles, joinId);
    std::filesystem::create_directories(arguments->outputDir);
    for (const core::TileJoinedComponents& tile : joined) {
      tile.save(
          (std::filesystem::path(arguments->outputDir) / core::joinedComponentsFile(tile.tile))
              .string());
    }
    if (arguments->common.json) {
      const nlohmann::json summary = {{"manifest", arguments->manifest},
                                      {"tiles", joined.size()},
                                      {"parts", parts},
                                      {"join", core::checksumText(joinId)},
                                      {"total_s", secondsSince(start)}};
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf("joined %zu parts of %zu tiles; wrote %s/tile_*.components\n", parts,
                  joined.size(), arguments->outputDir.c_str());
    }
    return 0;
  };
}

}  // namespace lidarscope::app
