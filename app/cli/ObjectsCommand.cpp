// lidarscope-cli objects IN --out objects.csv: poles, trunks, branches, wires and facades from the
// grouping components, measured by fitted models (core/objects), as CSV, GeoJSON and per-point
// fields; and the obstacle map for a vehicle (PNG, ASCII grids, OctoMap).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "app/cli/ClassifierChoice.h"
#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/classify/LabelMap.h"
#include "core/common/Error.h"
#include "core/common/Quantiles.h"
#include "core/io/CoordinateSystem.h"
#include "core/objects/ObjectExport.h"
#include "core/objects/ObjectScoring.h"
#include "core/objects/Objects.h"
#include "core/objects/ObstacleMap.h"
#include "core/pipeline/ClassificationPipeline.h"

namespace lidarscope::app {

namespace {
struct ObjectsArguments {
  std::string input;
  std::string csv;
  std::string geojson;
  std::string cloud;
  ClassifierChoice classifier;
  CommonOptions common;
  OutputOptions writing;
  AnalysisOptions analysis;
  core::GroupingOptions grouping = core::objectGroupingOptions();
  core::ObjectRules rules;
  std::string scoreMap;
  std::string labelField = "label";
  std::string obstaclePng;
  std::string obstacleGrid;
  std::string octomap;
  std::string occupiedVoxels;
  core::VehicleOptions vehicle;
};

double medianAbsolute(std::vector<double> errors) {
  for (double& e : errors) {
    e = std::fabs(e);
  }
  return errors.empty() ? std::nan("") : core::quantiles(errors).median;
}

nlohmann::json scoreJson(const core::KindScore& score) {
  return {{"references", score.references},
          {"detections", score.detections},
          {"precision", score.precision()},
          {"recall", score.recall()},
          {"height_median_abs_error", medianAbsolute(score.heightErrors)},
          {"diameter_median_abs_error", medianAbsolute(score.diameterErrors)}};
}

/// The objects scored against the cloud's labels named by `mapPath` (code -> name).
core::ObjectScores scoreAgainstLabels(const ObjectsArguments& arguments,
                                      const core::PointCloud& cloud,
                                      const core::ObjectExtraction& objects) {
  const core::LabelMap map = core::LabelMap::read(arguments.scoreMap, "name");
  const core::PointField* field = cloud.findField(arguments.labelField);
  if (field == nullptr) {
    throw core::ParameterError("--score-labels: the cloud has no '" + arguments.labelField +
                               "' field (--label-field names it)");
  }
  std::vector<std::int64_t> labels(cloud.size(), -1);
  std::vector<core::ObjectKind> kinds(cloud.size(), core::ObjectKind::None);
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    const auto code = static_cast<std::int64_t>(field->valueAsDouble(p));
    const std::optional<int> name = map.classOf(code);
    if (name) {
      labels[p] = code;
      kinds[p] = core::referenceKindOf(map.classes()[static_cast<std::size_t>(*name)]);
    }
  }
  return core::scoreObjects(cloud, objects, labels, kinds);
}
}  // namespace

CommandRunner addObjectsCommand(CLI::App& cli) {
  auto arguments = std::make_shared<ObjectsArguments>();
  CLI::App* command = cli.add_subcommand(
      "objects",
      "Poles, trunks, branches, wires and facades, measured by fitted models; an obstacle map");
  command->add_option("input", arguments->input, "Input cloud")->required();
  command->add_option("--out", arguments->csv, "The objects as CSV (one row an object)");
  command->add_option("--geojson", arguments->geojson,
                      "The objects as GeoJSON too (bases, wire curves, facade footprints)");
  command->add_option("--cloud", arguments->cloud,
                      "The cloud with per-point 'object' and 'object_kind' (and class) fields");
  command->add_option("--min-points", arguments->rules.minPoints,
                      "Fewest points an object has (default 20)");
  command->add_option("--wire-height", arguments->rules.minWireHeight,
                      "A wire's lowest point is at least this high above the ground (m, "
                      "default 2.5)");
  command->add_option("--group-gap", arguments->grouping.maxGapVoxels,
                      "Grouping: largest gap in voxels (default 4: a sparse scan's wire)");
  command->add_option("--group-angle", arguments->grouping.angleDegrees,
                      "Grouping: largest direction difference of surfaces in degrees (default 20; "
                      "linear voxels join whatever their direction)");
  command->add_option("--obstacles", arguments->obstaclePng,
                      "The obstacle map as PNG (a pixel a cell: free grey by height, vegetation "
                      "green, obstacles red, unknown black)");
  command->add_option("--obstacle-grid", arguments->obstacleGrid,
                      "The obstacle map as ESRI ASCII grids: the ground (this file) and the "
                      "states (the same name with _states)");
  command->add_option("--octomap", arguments->octomap,
                      "The occupied voxels within the vehicle's height as OctoMap .bt (local "
                      "frame)");
  command->add_option("--occupied-voxels", arguments->occupiedVoxels,
                      "The occupied voxels within the vehicle's height as a cloud with their "
                      "class (LAS/LAZ: as the classification; the input's CRS kept)");
  command->add_option("--vehicle-height", arguments->vehicle.height,
                      "Obstacle map: the height the vehicle needs free (m, default 2)");
  command->add_option("--clearance", arguments->vehicle.clearance,
                      "Obstacle map: what the vehicle drives over (m, default 0.3)");
  command->add_option("--cell", arguments->vehicle.cellSize,
                      "Obstacle map: cell size (m, default 0.5)");
  command->add_option("--score-labels", arguments->scoreMap,
                      "Score the poles, trunks and wires against the labels' reference objects: "
                      "the label map (code,name,...: Oakland's classes.csv)");
  command->add_option("--label-field", arguments->labelField,
                      "With --score-labels: the field of label codes (default label)");
  addClassifierFlags(*command, arguments->classifier);
  addCommonFlags(*command, arguments->common);
  addWriteFlags(*command, arguments->writing);
  addReadFlags(*command, arguments->common);
  addAnalysisFlags(*command, arguments->analysis);
  return [arguments]() {
    const auto start = std::chrono::steady_clock::now();
    core::AnalysisSettings settings = settingsFrom(arguments->analysis, arguments->common);
    arguments->classifier.prepare(arguments->analysis, settings);
    arguments->grouping.validate();
    const bool mapWanted = !arguments->obstaclePng.empty() || !arguments->obstacleGrid.empty() ||
                           !arguments->octomap.empty() || !arguments->occupiedVoxels.empty();
    if (arguments->csv.empty() && !mapWanted) {
      throw core::ParameterError(
          "nothing to write: give --out (objects) or an obstacle map "
          "(--obstacles, --obstacle-grid, --octomap, --occupied-voxels)");
    }
    arguments->vehicle.validate();
    arguments->rules.validate();
    arguments->rules.maxGapVoxels = arguments->grouping.maxGapVoxels;
    validateOutputOptions(arguments->writing);
    for (const std::string& path : {arguments->cloud, arguments->occupiedVoxels}) {
      if (!path.empty()) {
        checkWritableCloudPath(path);
      }
    }
    if (!arguments->classifier.scaleSelection().empty()) {
      throw core::ParameterError("objects need voxel features; this model classifies points at " +
                                 arguments->classifier.scaleSelection() + " scales");
    }
    auto task = makeTask(arguments->common);
    auto read = readInputCloud(arguments->input, arguments->common, task);
    core::PointCloud& cloud = read.cloud;
    core::FeatureRun run;
    run.setFurtherRadii(arguments->classifier.furtherRadii());
    run.run(cloud, settings, task);
    const core::ModelInputs inputs = arguments->classifier.modelInputs(run, task);
    const auto classified =
        core::classifyGroupAndAttach(run, arguments->classifier.voxelClassifier(&inputs),
                                     &arguments->grouping, settings.threads, cloud, task);
    const core::ObjectExtraction objects = core::extractObjects(
        {&cloud, &run.grid(), &run.features(), &classified->classes, &classified->grouping},
        arguments->rules, task);
    if (!arguments->csv.empty()) {
      core::writeObjectsCsv(arguments->csv, objects, cloud.origin());
    }
    std::optional<core::ObstacleMap> map;
    if (mapWanted) {
      map = core::buildObstacleMap(run.grid(), classified->classes, arguments->vehicle);
      if (!arguments->obstaclePng.empty()) {
        core::writeObstaclePng(arguments->obstaclePng, *map);
      }
      if (!arguments->obstacleGrid.empty()) {
        core::writeObstacleAsciiGrids(arguments->obstacleGrid,
                                      core::obstacleStatesPath(arguments->obstacleGrid), *map,
                                      cloud.origin());
      }
      if (!arguments->octomap.empty()) {
        core::writeObstacleOctomap(arguments->octomap, *map, run.grid().voxelSize());
      }
      if (!arguments->occupiedVoxels.empty()) {
        core::PointCloud voxels = core::obstacleVoxelCloud(*map, cloud.origin());
        voxels.las = cloud.las;  // its CRS
        writeOutputCloud(arguments->occupiedVoxels, voxels, arguments->writing,
                         classified->classes.names, task);
      }
    }
    if (!arguments->geojson.empty()) {
      core::writeObjectsGeoJson(
          arguments->geojson, objects, cloud.origin(),
          cloud.las ? core::io::describeCrs(cloud.las->records) : std::nullopt);
    }
    if (!arguments->cloud.empty()) {
      core::attachObjectsToPoints(objects, cloud);
      writeOutputCloud(arguments->cloud, cloud, arguments->writing, classified->classes.names,
                       task);
    }
    std::optional<core::ObjectScores> scores;
    if (!arguments->scoreMap.empty()) {
      scores = scoreAgainstLabels(*arguments, cloud, objects);
    }
    std::map<std::string, std::size_t> kinds;
    for (const core::MeasuredObject& object : objects.objects) {
      ++kinds[std::string(core::objectKindName(object.kind))];
    }
    if (arguments->common.json) {
      nlohmann::json summary = {{"input", arguments->input},
                                {"output", arguments->csv},
                                {"points", cloud.size()},
                                {"classifier", arguments->classifier.describe()},
                                {"components", classified->grouping.components.size()},
                                {"objects", objects.objects.size()},
                                {"kinds", kinds},
                                {"total_s", secondsSince(start)}};
      if (map) {
        summary["obstacle_map"] = {{"cells", map->state.size()},
                                   {"free", map->count(core::CellState::Free)},
                                   {"vegetation", map->count(core::CellState::Vegetation)},
                                   {"obstacle", map->count(core::CellState::Obstacle)},
                                   {"unknown", map->count(core::CellState::Unknown)},
                                   {"occupied_voxels", map->occupied.size()}};
      }
      if (scores) {
        summary["scores"] = {{"pillars", scoreJson(scores->pillars)},
                             {"wires", scoreJson(scores->wires)}};
      }
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf("%zu objects from %zu components:", objects.objects.size(),
                  classified->grouping.components.size());
      for (const auto& [kind, count] : kinds) {
        std::printf(" %s %zu,", kind.c_str(), count);
      }
      std::printf(" wrote %s\n", arguments->csv.empty() ? "no table" : arguments->csv.c_str());
      if (map) {
        std::printf(
            "obstacle map: %d x %d cells of %.2f m: free %zu, vegetation %zu, obstacle "
            "%zu, unknown %zu\n",
            map->columns, map->rows, map->cellSize, map->count(core::CellState::Free),
            map->count(core::CellState::Vegetation), map->count(core::CellState::Obstacle),
            map->count(core::CellState::Unknown));
      }
      if (scores) {
        for (const auto& [name, score] :
             {std::pair<const char*, const core::KindScore*>{"poles and trunks", &scores->pillars},
              {"wires", &scores->wires}}) {
          std::printf("%s: precision %.3f, recall %.3f (%zu detected, %zu references)\n", name,
                      score->precision(), score->recall(), score->detections, score->references);
        }
      }
    }
    return 0;
  };
}

}  // namespace lidarscope::app
