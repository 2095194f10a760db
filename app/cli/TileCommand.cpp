// lidarscope-cli tile IN... --out DIR: the inputs cut into square tiles with a halo, written as
// LAS/LAZ (halo points flagged, each point's input index kept) with a manifest.json.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/batch/TileGrid.h"
#include "core/batch/TileManifest.h"
#include "core/classify/ForestModel.h"
#include "core/cloud/CloudSubset.h"
#include "core/common/Error.h"
#include "core/io/CloudIo.h"

namespace lidarscope::app {

namespace {
struct TileArguments {
  std::vector<std::string> inputs;
  std::string outputDir;
  double tileSize = 0.0;
  std::size_t pointsPerTile = 2'000'000;
  double halo = -1.0;
  std::string format = "las";
  CommonOptions common;
};

/// What the bundled default forest reads: its largest radius, its voxel and its column context.
core::TileHaloBasis defaultHaloBasis() {
  const core::ForestModel model;
  const core::ColumnContextOptions context;
  core::TileHaloBasis basis;
  for (const double radius : core::ForestModel::defaultRadii()) {
    basis.largestRadius = std::max(basis.largestRadius, radius);
  }
  basis.voxelSize = model.voxelSize;
  basis.contextCell = context.cellSize;
  basis.groundReach = context.groundReach;
  return basis;
}

double haloFor(const core::TileHaloBasis& basis) {
  return core::tileHaloFor(basis.largestRadius, basis.voxelSize, basis.contextCell,
                           basis.groundReach);
}
}  // namespace

CommandRunner addTileCommand(CLI::App& cli) {
  auto arguments = std::make_shared<TileArguments>();
  CLI::App* command = cli.add_subcommand(
      "tile", "Cut clouds into square tiles with a halo, for batches (see merge)");
  command->add_option("inputs", arguments->inputs, "Input clouds (one survey)")->required();
  command->add_option("--out", arguments->outputDir, "Folder for the tiles and manifest.json")
      ->required();
  command->add_option(
      "--tile-size", arguments->tileSize,
      "Tile side in metres, a whole number of metres (default: from --tile-points)");
  command->add_option("--tile-points", arguments->pointsPerTile,
                      "About this many points a tile when no --tile-size (default 2000000)");
  command->add_option("--halo", arguments->halo,
                      "Halo in metres (default: the reach of the bundled forest, " +
                          std::to_string(haloFor(defaultHaloBasis())).substr(0, 4) + " m)");
  command->add_option("--format", arguments->format, "las or laz (default las)")
      ->check(CLI::IsMember({"las", "laz"}));
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  return [arguments]() {
    const auto start = std::chrono::steady_clock::now();
    auto task = makeTask(arguments->common);
    core::PointCloud all;
    core::TileManifest manifest;
    for (const std::string& path : arguments->inputs) {
      auto read = readInputCloud(path, arguments->common, task);
      manifest.inputs.push_back({path, read.cloud.size(), core::fileChecksum(path)});
      if (all.empty()) {
        all = std::move(read.cloud);
      } else {
        try {
          all.append(read.cloud);
        } catch (const std::invalid_argument&) {
          throw core::IoError(path, "",
                              "its fields differ from " + arguments->inputs.front() +
                                  "'s: tile clouds of one survey");
        }
      }
    }
    if (all.findField(core::kTileHaloField) != nullptr) {
      throw core::ParameterError("the input is a tile already (it has a '" +
                                 std::string(core::kTileHaloField) + "' field)");
    }
    auto* source =
        all.addField(core::kTileSourceField, core::ScalarType::UInt64).data<std::uint64_t>();
    for (std::size_t p = 0; p < all.size(); ++p) {
      source[p] = p;
    }
    const double size = arguments->tileSize > 0.0
                            ? arguments->tileSize
                            : core::TileGrid::sizeForPoints(all.bounds(), all.size(),
                                                            arguments->pointsPerTile, 1.0);
    if (size != std::floor(size)) {
      throw core::ParameterError("--tile-size " + std::to_string(size) +
                                 ": a whole number of metres (tiles cut along voxel and column "
                                 "cell borders)");
    }
    manifest.haloBasis = defaultHaloBasis();
    manifest.haloBasis.given = arguments->halo >= 0.0;
    const double halo = manifest.haloBasis.given ? arguments->halo : haloFor(manifest.haloBasis);
    const core::TileGrid grid(size, halo);
    const std::vector<core::TileMembers> tiles = core::assignToTiles(all, grid);
    std::filesystem::create_directories(arguments->outputDir);
    manifest.origin = all.origin();
    manifest.tileSize = size;
    manifest.halo = halo;
    manifest.points = all.size();
    std::size_t written = 0;
    for (const core::TileMembers& members : tiles) {
      task.checkCancelled();
      task.reportProgress(static_cast<double>(written) / static_cast<double>(tiles.size()),
                          "writing tiles");
      core::PointCloud tile = core::gatherPoints(all, members.points);
      std::copy(members.halo.begin(), members.halo.end(),
                tile.addField(core::kTileHaloField, core::ScalarType::UInt8).data<std::uint8_t>());
      const std::string file = members.tile.name() + "." + arguments->format;
      const std::string path = (std::filesystem::path(arguments->outputDir) / file).string();
      core::io::writeCloud(path, tile, task);
      manifest.tiles.push_back({members.tile, file, members.points.size(), members.corePoints,
                                core::fileChecksum(path)});
      written += members.points.size();
    }
    manifest.save((std::filesystem::path(arguments->outputDir) / "manifest.json").string());
    if (arguments->common.json) {
      const nlohmann::json summary = {{"inputs", arguments->inputs},
                                      {"points", all.size()},
                                      {"tiles", tiles.size()},
                                      {"tile_size", size},
                                      {"halo", halo},
                                      {"points_written", written},
                                      {"total_s", secondsSince(start)}};
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf(
          "cut %zu points into %zu tiles of %.0f m with a %.2f m halo (%zu points "
          "written, %.1f %% halo); wrote %s/manifest.json\n",
          all.size(), tiles.size(), size, halo, written,
          all.empty()
              ? 0.0
              : 100.0 * static_cast<double>(written - all.size()) / static_cast<double>(all.size()),
          arguments->outputDir.c_str());
      if (!manifest.origin.isZero()) {
        // The frame the whole cloud was read in: a tile read in another rounds differently.
        std::printf("run each tile with --frame-origin %.17g,%.17g,%.17g\n", manifest.origin.x(),
                    manifest.origin.y(), manifest.origin.z());
      }
    }
    return 0;
  };
}

}  // namespace lidarscope::app
