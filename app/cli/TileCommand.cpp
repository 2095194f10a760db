// lidarscope-cli tile IN... --out DIR: the inputs cut into square tiles with a halo, written as
// LAS/LAZ (halo points flagged, each point's input index kept) with a manifest.json; one input
// in memory at a time (core/batch/TileSpool).

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/batch/TileGrid.h"
#include "core/batch/TileManifest.h"
#include "core/batch/TileSpool.h"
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
    core::TileManifest manifest;
    // Without --tile-size, the size follows the survey's extent and count: read them first
    // (a single input is kept for the cut, several are read again one at a time).
    std::optional<core::io::ReadResult> kept;
    double size = arguments->tileSize;
    if (!(size > 0.0)) {
      core::Bounds bounds;
      std::size_t points = 0;
      for (const std::string& path : arguments->inputs) {
        auto read = readInputCloud(path, arguments->common, task);
        const core::Bounds b = read.cloud.bounds();
        bounds.min = bounds.empty ? b.min : Eigen::Vector3d(bounds.min.cwiseMin(b.min));
        bounds.max = bounds.empty ? b.max : Eigen::Vector3d(bounds.max.cwiseMax(b.max));
        bounds.empty = bounds.empty && b.empty;
        points += read.cloud.size();
        if (arguments->inputs.size() == 1) {
          kept = std::move(read);
        }
      }
      size = core::TileGrid::sizeForPoints(bounds, points, arguments->pointsPerTile, 1.0);
    }
    if (size != std::floor(size)) {
      throw core::ParameterError("--tile-size " + std::to_string(size) +
                                 ": a whole number of metres (tiles cut along voxel and column "
                                 "cell borders)");
    }
    manifest.haloBasis = defaultHaloBasis();
    manifest.haloBasis.given = arguments->halo >= 0.0;
    const double halo = manifest.haloBasis.given ? arguments->halo : haloFor(manifest.haloBasis);
    const core::TileGrid grid(size, halo);
    std::filesystem::create_directories(arguments->outputDir);
    std::size_t written = 0;
    const auto writeTile = [&](const core::TileKey& key, const core::PointCloud& tile,
                               std::size_t cores) {
      const std::string file = key.name() + "." + arguments->format;
      const std::string path = (std::filesystem::path(arguments->outputDir) / file).string();
      core::io::writeCloud(path, tile, task);
      manifest.tiles.push_back({key, file, tile.size(), cores, core::fileChecksum(path)});
      written += tile.size();
    };
    // Input by input: with several, each one's share of every tile it touches goes to the
    // tile's spool, so memory holds one input, not the survey; one input is cut directly.
    const bool oneInput = arguments->inputs.size() == 1;
    std::optional<core::TileSpool> spool;
    if (!oneInput) {
      spool.emplace((std::filesystem::path(arguments->outputDir) / ".tile-spool").string());
    }
    std::map<core::TileKey, std::size_t> corePoints;
    std::size_t offset = 0;
    CommonOptions reading = arguments->common;
    for (std::size_t i = 0; i < arguments->inputs.size(); ++i) {
      const std::string& path = arguments->inputs[i];
      task.reportProgress(static_cast<double>(i) / static_cast<double>(arguments->inputs.size()),
                          "cutting " + path);
      core::io::ReadResult read = kept ? std::move(*kept) : readInputCloud(path, reading, task);
      kept.reset();
      core::PointCloud& cloud = read.cloud;
      if (cloud.findField(core::kTileHaloField) != nullptr) {
        throw core::ParameterError(path + " is a tile already (it has a '" +
                                   std::string(core::kTileHaloField) + "' field)");
      }
      if (i == 0) {
        // Every input in the first one's local frame: the tiles' floats round as one cloud's.
        manifest.origin = cloud.origin();
        reading.frameOrigin = frameOriginText(manifest.origin);
      }
      manifest.inputs.push_back({path, cloud.size(), core::fileChecksum(path)});
      auto* source =
          cloud.addField(core::kTileSourceField, core::ScalarType::UInt64).data<std::uint64_t>();
      for (std::size_t p = 0; p < cloud.size(); ++p) {
        source[p] = offset + p;
      }
      offset += cloud.size();
      for (const core::TileMembers& members : core::assignToTiles(cloud, grid, !oneInput)) {
        task.checkCancelled();
        core::PointCloud share = core::gatherPoints(cloud, members.points);
        std::copy(
            members.halo.begin(), members.halo.end(),
            share.addField(core::kTileHaloField, core::ScalarType::UInt8).data<std::uint8_t>());
        if (oneInput) {
          writeTile(members.tile, share, members.corePoints);
          continue;
        }
        try {
          spool->append(members.tile, share);
        } catch (const core::ParameterError&) {
          throw core::IoError(path, "",
                              "its fields differ from " + arguments->inputs.front() +
                                  "'s: tile clouds of one survey");
        }
        corePoints[members.tile] += members.corePoints;
      }
    }
    manifest.tileSize = size;
    manifest.halo = halo;
    manifest.points = offset;
    std::size_t done = 0;
    for (const auto& [key, cores] : corePoints) {
      task.checkCancelled();
      task.reportProgress(static_cast<double>(done++) / static_cast<double>(corePoints.size()),
                          "writing tiles");
      if (cores > 0) {  // a halo alone is nobody's work (its spool goes with the folder)
        writeTile(key, spool->take(key), cores);
      }
    }
    manifest.save((std::filesystem::path(arguments->outputDir) / "manifest.json").string());
    if (arguments->common.json) {
      const nlohmann::json summary = {{"inputs", arguments->inputs},
                                      {"points", manifest.points},
                                      {"tiles", manifest.tiles.size()},
                                      {"tile_size", size},
                                      {"halo", halo},
                                      {"points_written", written},
                                      {"total_s", secondsSince(start)}};
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf(
          "cut %zu points into %zu tiles of %.0f m with a %.2f m halo (%zu points "
          "written, %.1f %% halo); wrote %s/manifest.json\n",
          manifest.points, manifest.tiles.size(), size, halo, written,
          manifest.points == 0 ? 0.0
                               : 100.0 * static_cast<double>(written - manifest.points) /
                                     static_cast<double>(manifest.points),
          arguments->outputDir.c_str());
      if (!manifest.origin.isZero()) {
        // The frame the whole cloud was read in: a tile read in another rounds differently.
        std::printf("run each tile with --frame-origin %s\n",
                    frameOriginText(manifest.origin).c_str());
      }
    }
    return 0;
  };
}

}  // namespace lidarscope::app
