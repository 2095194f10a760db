// lidarscope-cli classify IN OUT: features + classes; OUT gets class, confidence and the features.
// A batch tile's two passes when its classifier reads the component context: --component-parts
// (then join-components), --joined-components.

#include <cstdio>
#include <memory>
#include <optional>

#include "app/cli/ClassifierChoice.h"
#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/batch/ComponentJoin.h"
#include "core/batch/TileManifest.h"
#include "core/classify/Grouping.h"
#include "core/common/Error.h"
#include "core/io/AtomicFile.h"
#include "core/pipeline/ClassificationPipeline.h"

namespace lidarscope::app {

namespace {
struct ClassifyArguments {
  std::string input;
  std::string output;
  ClassifierChoice classifier;
  CommonOptions common;
  OutputOptions writing;
  AnalysisOptions analysis;
  bool group = false;
  std::string componentsCsv;
  core::GroupingOptions grouping;
  std::size_t pointsPerTile = core::kOneShotPointsPerTile;
  std::string joinedComponents;
  std::string componentParts;
  std::string manifest;
};

/// The first pass of a batch tile whose classifier reads the component context: the parts of the
/// components crossing its border, for join-components; nothing else is computed. For another
/// classifier it says there is nothing to join (the cloud unread).
int writeComponentParts(const ClassifyArguments& arguments, const core::PointCloud& cloud,
                        double voxelSize, core::TaskContext& task,
                        std::chrono::steady_clock::time_point start) {
  const core::ForestModel* forest = arguments.classifier.forestReadingComponents();
  std::size_t parts = 0;
  std::size_t band = 0;
  if (forest != nullptr) {
    const core::TileManifest manifest = core::TileManifest::load(arguments.manifest);
    const core::TileComponentParts tile = core::componentPartsOf(
        cloud, core::componentJoinSettings(cloud, voxelSize, forest->context, manifest.tileSize),
        task);
    for (const core::ComponentPart& part : tile.parts) {
      band += part.band.size();
    }
    parts = tile.parts.size();
    tile.save(arguments.componentParts);
  }
  if (arguments.common.json) {
    const nlohmann::json summary = {{"input", arguments.input},
                                    {"component_context", forest != nullptr},
                                    {"output", forest != nullptr ? arguments.componentParts : ""},
                                    {"parts", parts},
                                    {"band_voxels", band},
                                    {"total_s", secondsSince(start)}};
    std::printf("%s\n", summary.dump(2).c_str());
  } else if (forest != nullptr) {
    std::printf("%zu components cross the tile's border (%zu voxels on it); wrote %s\n", parts,
                band, arguments.componentParts.c_str());
  } else {
    std::printf("the classifier (%s) reads no component context: no parts to join\n",
                arguments.classifier.describe().c_str());
  }
  return 0;
}

/// What a batch tile's run needs of the join for a classifier that reads the component context
/// (null when it reads none): the tile's joined components.
struct TileJoin {
  std::unique_ptr<const core::TileJoinedComponents> joined;  ///< where `components` points
  std::optional<core::TileComponents> components;
};

TileJoin tileJoinFor(const ClassifyArguments& arguments, const core::PointCloud& cloud,
                     double voxelSize) {
  TileJoin out;
  const core::ForestModel* forest = arguments.classifier.forestReadingComponents();
  if (!arguments.joinedComponents.empty()) {
    if (forest == nullptr) {
      throw core::ParameterError("--joined-components: the classifier (" +
                                 arguments.classifier.describe() + ") reads no component context");
    }
    out.joined = std::make_unique<const core::TileJoinedComponents>(
        core::TileJoinedComponents::load(arguments.joinedComponents));
    out.components =
        core::tileComponentsOf(*out.joined, cloud,
                               core::componentJoinSettings(cloud, voxelSize, forest->context,
                                                           out.joined->settings.tileSize));
  } else if (forest != nullptr && cloud.findField(core::kTileHaloField) != nullptr) {
    throw core::ParameterError(
        arguments.input +
        " is a batch's tile and the classifier reads the component context, which crosses "
        "tiles: classify every tile with --component-parts, join-components, then classify "
        "with --joined-components (scripts/batch/lidarscope_batch.py does)");
  }
  return out;
}

// World-frame extents, so the table lines up with the exported cloud.
void writeComponentsCsv(const std::string& path, const core::VoxelGrouping& grouping,
                        const core::VoxelClasses& classes, const Eigen::Vector3d& origin) {
  core::io::AtomicFile file(path);
  file.write("id,class,voxels,points,min_x,min_y,min_z,max_x,max_y,max_z,dir_x,dir_y,dir_z\n");
  char line[512];
  for (std::size_t c = 0; c < grouping.components.size(); ++c) {
    const core::VoxelComponent& k = grouping.components[c];
    const Eigen::Vector3d low = k.min + origin;
    const Eigen::Vector3d high = k.max + origin;
    std::snprintf(
        line, sizeof(line), "%zu,%s,%zu,%zu,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f\n", c + 1,
        classes.nameOf(k.classLabel).c_str(), k.voxels, k.points, low.x(), low.y(), low.z(),
        high.x(), high.y(), high.z(), k.direction.x(), k.direction.y(), k.direction.z());
    file.write(line);
  }
  file.commit();
}
/// Points per class (last entry: unknown); classes indexed by pointToClass[p], or by p when null.
/// A batch tile's halo points are not its results: only its core points count.
std::vector<std::size_t> pointsPerClass(const core::VoxelClasses& classes,
                                        const std::vector<std::uint32_t>* pointToClass,
                                        const core::PointCloud& cloud) {
  const core::PointField* halo = cloud.findField(core::kTileHaloField);
  const std::uint8_t* isHalo = halo != nullptr && halo->type() == core::ScalarType::UInt8
                                   ? halo->data<std::uint8_t>()
                                   : nullptr;
  std::vector<std::size_t> counts(classes.names.size() + 1, 0);
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    if (isHalo != nullptr && isHalo[p] != 0) {
      continue;
    }
    const std::uint8_t label = classes.label[pointToClass != nullptr ? (*pointToClass)[p] : p];
    ++counts[label == core::kUnknownClass ? classes.names.size() : label];
  }
  return counts;
}
}  // namespace

CommandRunner addClassifyCommand(CLI::App& cli) {
  auto arguments = std::make_shared<ClassifyArguments>();
  CLI::App* command =
      cli.add_subcommand("classify", "Features and scatter / linear / surface classes per point");
  command->add_option("input", arguments->input, "Input cloud")->required();
  command->add_option("output", arguments->output,
                      "Output cloud with class, confidence and features (none with "
                      "--component-parts)");
  addClassifierFlags(*command, arguments->classifier);
  addTilingFlag(*command, arguments->pointsPerTile);
  command->add_flag("--group", arguments->group,
                    "Also group voxels into components (per-point 'component')");
  command->add_option("--group-angle", arguments->grouping.angleDegrees,
                      "Grouping: largest direction difference in degrees (default 20; 90 = none)");
  command->add_option("--group-gap", arguments->grouping.maxGapVoxels,
                      "Grouping: largest gap in voxels (default 1)");
  command->add_option(
      "--components-out", arguments->componentsCsv,
      "With --group: CSV of the components (id, class, voxels, points, extent, direction)");
  command->add_option("--group-min", arguments->grouping.minVoxels,
                      "Grouping: fewest voxels per component (default 5)");
  command->add_option("--joined-components", arguments->joinedComponents,
                      "A batch tile's joined components (join-components), for a classifier "
                      "that reads the component context");
  command->add_option("--component-parts", arguments->componentParts,
                      "A batch tile's first pass: write the parts of its components that cross "
                      "its border (for join-components) instead of classifying");
  command->add_option("--manifest", arguments->manifest,
                      "With --component-parts: the batch's manifest.json");
  addCommonFlags(*command, arguments->common);
  addWriteFlags(*command, arguments->writing);
  addReadFlags(*command, arguments->common);
  addAnalysisFlags(*command, arguments->analysis);
  return [arguments]() {
    const auto start = std::chrono::steady_clock::now();
    core::AnalysisSettings settings = settingsFrom(arguments->analysis, arguments->common);
    arguments->classifier.prepare(arguments->analysis, settings);
    auto task = makeTask(arguments->common);
    validateOutputOptions(arguments->writing);
    if (arguments->componentParts.empty() == arguments->output.empty()) {
      throw core::ParameterError(arguments->output.empty()
                                     ? "no output cloud given"
                                     : "--component-parts writes a tile's parts instead of its "
                                       "classes: no output cloud");
    }
    if (!arguments->componentParts.empty() && arguments->manifest.empty()) {
      throw core::ParameterError("--component-parts needs the batch's --manifest");
    }
    if (!arguments->componentParts.empty() &&
        arguments->classifier.forestReadingComponents() == nullptr) {
      return writeComponentParts(*arguments, core::PointCloud(), settings.voxelSize, task, start);
    }
    auto read = readInputCloud(arguments->input, arguments->common, task);
    if (!arguments->componentParts.empty()) {
      return writeComponentParts(*arguments, read.cloud, settings.voxelSize, task, start);
    }
    const TileJoin join = tileJoinFor(*arguments, read.cloud, settings.voxelSize);
    // Per voxel, or per point for a model trained at selected scales.
    std::shared_ptr<const core::ClassifiedVoxels> classified;
    std::vector<std::size_t> perClass;
    double featuresSeconds = 0.0;
    double classifySeconds = 0.0;
    std::string componentJoin;  ///< the join a tile's components come from
    if (!arguments->componentsCsv.empty() && !arguments->group) {
      throw core::ParameterError("--components-out needs --group");
    }
    if (!arguments->classifier.scaleSelection().empty()) {
      if (arguments->group) {
        throw core::ParameterError(
            "--group needs voxel features; this model classifies points at " +
            arguments->classifier.scaleSelection() + " scales");
      }
      const auto featuresStart = std::chrono::steady_clock::now();
      const core::ScaleResult scales = core::selectScales(
          read.cloud, arguments->classifier.scaleParameters(settings.threads), task);
      featuresSeconds = secondsSince(featuresStart);
      const auto classifyStart = std::chrono::steady_clock::now();
      auto perPoint = std::make_shared<core::ClassifiedVoxels>();
      arguments->classifier.classifyScales(scales, settings.threads, perPoint->classes, task);
      classifySeconds = secondsSince(classifyStart);
      core::attachScales(read.cloud, scales, settings.threads);
      core::attachClassesToPoints(nullptr, perPoint->classes, read.cloud);
      perClass = pointsPerClass(perPoint->classes, nullptr, read.cloud);
      classified = std::move(perPoint);
    } else {
      core::FeatureRun run;
      run.setBufferPolicy(core::BufferPolicy::Release);
      run.setTiling(arguments->pointsPerTile);
      run.setFurtherRadii(arguments->classifier.furtherRadii());  // in each tile too
      const auto featuresStart = std::chrono::steady_clock::now();
      run.run(read.cloud, settings, task);
      const core::ModelInputs inputs = arguments->classifier.modelInputs(
          run, task, join.components ? &*join.components : nullptr);
      if (join.joined) {
        componentJoin = core::checksumText(join.joined->joinId);
      }
      featuresSeconds = secondsSince(featuresStart);
      run.attachToPoints(read.cloud, core::FieldStorage::Computed);
      const auto classifyStart = std::chrono::steady_clock::now();
      classified = core::classifyGroupAndAttach(run, arguments->classifier.voxelClassifier(&inputs),
                                                arguments->group ? &arguments->grouping : nullptr,
                                                settings.threads, read.cloud, task);
      classifySeconds = secondsSince(classifyStart);
      if (!arguments->componentsCsv.empty()) {
        writeComponentsCsv(arguments->componentsCsv, classified->grouping, classified->classes,
                           read.cloud.origin());
      }
      perClass = pointsPerClass(classified->classes, &run.grid().pointVoxel(), read.cloud);
    }
    const core::VoxelClasses& classes = classified->classes;
    keepTileCore(read.cloud, arguments->writing);
    writeOutputCloud(arguments->output, read.cloud, arguments->writing, classes.names, task);
    if (arguments->common.json) {
      nlohmann::json counts = nlohmann::json::object();
      for (std::size_t c = 0; c < classes.names.size(); ++c) {
        counts[classes.names[c]] = perClass[c];
      }
      counts["unknown"] = perClass.back();
      nlohmann::json summary = {{"input", arguments->input},
                                {"output", arguments->output},
                                {"points", read.cloud.size()},
                                {"classifier", arguments->classifier.describe()},
                                {"voxel", settings.voxelSize},
                                {"radius", settings.supportRadius},
                                {"classes", counts},
                                {"components", classified->grouping.components.size()},
                                {"features_s", featuresSeconds},
                                {"classify_s", classifySeconds},
                                {"total_s", secondsSince(start)}};
      if (!componentJoin.empty()) {
        summary["component_join"] = componentJoin;
      }
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf("%zu points classified (%s):", read.cloud.size(),
                  arguments->classifier.describe().c_str());
      for (std::size_t c = 0; c < classes.names.size(); ++c) {
        std::printf(" %s %zu,", classes.names[c].c_str(), perClass[c]);
      }
      std::printf(" unknown %zu; wrote %s\n", perClass.back(), arguments->output.c_str());
    }
    return 0;
  };
}

}  // namespace lidarscope::app
