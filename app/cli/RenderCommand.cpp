// lidarscope-cli render IN --color FIELD --out PNG: an offscreen image drawn by the application's
// own scene code. Fields the file lacks (class, confidence, component, any feature) are computed
// first with the bundled model, so `render scan.pcd --color class` works on a raw scan.

#include <cstdio>
#include <memory>

#include "app/cli/ClassifierChoice.h"
#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/classify/Grouping.h"
#include "core/common/Error.h"
#include "core/index/PointHierarchy.h"
#include "core/ndt/NdtGrid.h"
#include "core/ndt/NdtOctree.h"
#include "ui/render/OffscreenRender.h"
#include "ui/render/XDisplay.h"

namespace lidarscope::app {

namespace {
struct RenderArguments {
  std::string input;
  std::string output;
  std::string color = "elevation";
  std::string camera = "iso";
  std::string palette = "viridis";
  std::vector<double> range;  ///< low high of a continuous colouring; empty: 2..98 %
  bool transparent = false;
  int width = 1280;
  int height = 800;
  float pointSize = 2.0F;
  bool eyeDome = false;
  std::string ellipsoids;  ///< "", "grid", "octree" or "voxels"
  std::string ellipsoidColor = "orientation-class";
  std::size_t maxEllipsoids = 200000;
  core::NdtOptions ndt;
  double sigma = 1.0;
  int frames = 0;              ///< > 0: also time this many orbit frames (interaction cost)
  std::vector<double> lookAt;  ///< world x y z the camera points at (with distance)
  double distance = 10.0;
  std::size_t pointBudget = ui::CloudScene::kDefaultPointBudget;
  std::string detail = "hierarchy";  ///< above the budget: "hierarchy" (by view) or "every-nth"
  ClassifierChoice classifier;
  CommonOptions common;
  AnalysisOptions analysis;
};

ui::CameraPreset presetFrom(const std::string& name) {
  return name == "top"    ? ui::CameraPreset::Top
         : name == "side" ? ui::CameraPreset::Side
                          : ui::CameraPreset::Iso;
}
}  // namespace

CommandRunner addRenderCommand(CLI::App& cli) {
  auto arguments = std::make_shared<RenderArguments>();
  CLI::App* command = cli.add_subcommand("render", "Offscreen PNG of a cloud coloured by a field");
  command->add_option("input", arguments->input, "Input cloud")->required();
  command->add_option("--out", arguments->output, "PNG to write")->required();
  command->add_option(
      "--color", arguments->color,
      "elevation, class, confidence, component, any feature or any field of the file");
  command
      ->add_option("--palette", arguments->palette,
                   "Colour map of a continuous --color: viridis (default), greys, turbo, "
                   "cool-warm")
      ->check(CLI::IsMember({"viridis", "greys", "turbo", "cool-warm"}));
  command
      ->add_option("--range", arguments->range,
                   "LOW HIGH mapped onto the palette's ends (default: the 2nd..98th percentile); "
                   "the legend says how much lies beyond")
      ->expected(2);
  command->add_flag("--transparent", arguments->transparent,
                    "Leave the background out (a PNG with alpha)");
  command->add_option("--width", arguments->width, "Image width in pixels (default 1280)");
  command->add_option("--height", arguments->height, "Image height in pixels (default 800)");
  command->add_option("--camera", arguments->camera, "top|side|iso (default iso)")
      ->check(CLI::IsMember({"top", "side", "iso"}));
  command->add_option("--point-size", arguments->pointSize, "Point size in pixels (default 2)");
  command->add_flag("--edl", arguments->eyeDome, "Eye-dome lighting");
  command
      ->add_option(
          "--ellipsoids", arguments->ellipsoids,
          "Draw ellipsoids: NDT cells (grid|octree, --cell) or the voxels' support covariances "
          "(voxels), --sigma, --ellipsoid-color")
      ->check(CLI::IsMember({"grid", "octree", "voxels"}));
  command->add_option(
      "--max-ellipsoids", arguments->maxEllipsoids,
      "Level of detail: above this many every n-th ellipsoid is drawn (default 200000; 0: all)");
  command->add_option(
      "--ellipsoid-color", arguments->ellipsoidColor,
      "orientation-class (default), points, linearity, planarity, scattering, verticality, "
      "point-colours (voxels: the mean colour of each voxel's points, as --color paints them)");
  command
      ->add_option(
          "--frames", arguments->frames,
          "Also time N frames orbiting the camera (JSON frame_ms: the cost of interaction)")
      ->check(CLI::Range(1, 10000));
  command
      ->add_option("--look-at", arguments->lookAt,
                   "World X Y Z the camera points at, from --distance metres, in the "
                   "--camera direction")
      ->expected(3);
  command
      ->add_option("--distance", arguments->distance,
                   "With --look-at: the camera's distance in metres (default 10)")
      ->check(kPositive);
  command->add_option("--point-budget", arguments->pointBudget,
                      "Level of detail: at most this many points drawn (default 1000000; 0: all)");
  command
      ->add_option("--detail", arguments->detail,
                   "Above the budget: hierarchy (the points the view needs, default) or every-nth "
                   "(an even subsample whatever the view)")
      ->check(CLI::IsMember({"hierarchy", "every-nth"}));
  command->add_option("--cell", arguments->ndt.cellSize, "NDT cell size in metres (default 1)");
  command
      ->add_option("--sigma", arguments->sigma,
                   "Ellipsoid semi-axes in standard deviations (default 1)")
      ->check(kPositive);
  addClassifierFlags(*command, arguments->classifier);
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  addAnalysisFlags(*command, arguments->analysis);
  return [arguments]() {
    const auto start = std::chrono::steady_clock::now();
    core::AnalysisSettings settings = settingsFrom(arguments->analysis, arguments->common);
    const ui::EllipsoidValue ellipsoidColor = ui::parseEllipsoidValue(arguments->ellipsoidColor);
    ui::ColorScale scale;
    scale.palette = *ui::paletteNamed(arguments->palette);
    if (!arguments->range.empty()) {
      if (!(arguments->range[1] > arguments->range[0])) {
        throw core::ParameterError("--range needs LOW < HIGH, got " +
                                   std::to_string(arguments->range[0]) + " " +
                                   std::to_string(arguments->range[1]));
      }
      scale.range = std::make_pair(arguments->range[0], arguments->range[1]);
    }
    if (!arguments->ellipsoids.empty()) {
      arguments->ndt.octreeRootSize =
          std::max(arguments->ndt.octreeRootSize, arguments->ndt.cellSize);
      arguments->ndt.validate();
    }
    auto task = makeTask(arguments->common);
    auto read = readInputCloud(arguments->input, arguments->common, task);
    ui::requireXDisplay();  // after the input is known good, before the features and classes
    core::PointCloud& cloud = read.cloud;
    const std::string& by = arguments->color;
    core::FeatureRun run;
    if (arguments->ellipsoids == "voxels") {
      run.run(cloud, settings, task);
    }
    if (by != "elevation" && cloud.findField(by) == nullptr) {
      // Compute what the colour needs: features, classes (bundled model unless told) and
      // components.
      arguments->classifier.prepare(arguments->analysis, settings);
      if (arguments->ellipsoids != "voxels") {
        run.run(cloud, settings, task);
      }
      run.attachToPoints(cloud);
      core::VoxelClasses classes;
      const core::ModelInputs inputs = arguments->classifier.modelInputs(run, task);
      core::classifyVoxels(run, arguments->classifier.voxelClassifier(&inputs), settings.threads,
                           classes, task);
      core::attachClassesToPoints(run.grid(), classes, cloud);
      core::VoxelGrouping grouping;
      core::groupVoxels(run.grid(), run.features(), classes, core::GroupingOptions{}, grouping,
                        task);
      core::attachComponentsToPoints(run.grid(), grouping, cloud);
    }
    ui::CloudScene scene;
    scene.setPointBudget(arguments->pointBudget);
    scene.setCloud(cloud);
    scene.setColors(ui::colorPoints(cloud, by, scale));
    // Above the budget the window draws every n-th point first, then by view once the hierarchy
    // is built: with --frames, time both, as the window shows them.
    const bool byView = arguments->detail == "hierarchy" && arguments->pointBudget != 0 &&
                        cloud.size() > arguments->pointBudget;
    double firstFrameSeconds = 0.0;
    if (arguments->frames > 0) {
      scene.setCamera(presetFrom(arguments->camera));
      ui::renderOffscreen(scene, arguments->width, arguments->height);
      firstFrameSeconds = secondsSince(start);
    }
    double hierarchySeconds = 0.0;
    if (byView) {
      const auto built = std::chrono::steady_clock::now();
      scene.setHierarchy(std::make_shared<const core::PointHierarchy>(cloud, task));
      hierarchySeconds = secondsSince(built);
    }
    scene.setPointSize(arguments->pointSize);
    scene.setEyeDomeLighting(arguments->eyeDome);
    std::vector<ui::Ellipsoid> glyphs;
    if (arguments->ellipsoids == "octree") {
      glyphs = ui::ndtEllipsoids(
          core::NdtOctree(cloud, arguments->ndt, settings.threads, task).cells(), arguments->sigma);
    } else if (arguments->ellipsoids == "grid") {
      glyphs = ui::ndtEllipsoids(
          core::NdtGrid(cloud, arguments->ndt, settings.threads, task).cells(), arguments->sigma);
    } else if (arguments->ellipsoids == "voxels") {
      glyphs = ui::featureEllipsoids(run.features(), arguments->sigma);
    }
    scene.ellipsoids().setMaxDrawn(arguments->maxEllipsoids);
    if (ellipsoidColor == ui::EllipsoidValue::PointColours) {
      if (arguments->ellipsoids != "voxels") {
        throw core::ParameterError(
            "--ellipsoid-color point-colours needs --ellipsoids voxels (NDT cells keep their "
            "classes)");
      }
      ui::colourEllipsoidsByPoints(glyphs, run.grid().pointVoxel(),
                                   ui::colorPoints(cloud, by, scale));
      scene.setEllipsoids(glyphs);  // the points' legend explains the colours
    } else if (!glyphs.empty()) {
      scene.setEllipsoids(glyphs, ui::colourEllipsoids(glyphs, ellipsoidColor));
    }
    const std::size_t ellipsoids = scene.ellipsoidCount();
    scene.setCamera(presetFrom(arguments->camera));
    if (!arguments->lookAt.empty()) {
      const Eigen::Vector3d world(arguments->lookAt[0], arguments->lookAt[1], arguments->lookAt[2]);
      scene.lookAt(world - cloud.origin(), arguments->distance);
    }
    const ui::RgbImage image =
        ui::renderOffscreen(scene, arguments->width, arguments->height, arguments->transparent);
    const double refinedSeconds = secondsSince(start);
    const std::size_t drawn = scene.drawnPointCount();
    const bool complete = scene.detailComplete();
    const ui::DetailMode mode = scene.detailMode();
    const ui::OrbitTiming orbit =
        arguments->frames > 0
            ? ui::orbitTiming(scene, arguments->width, arguments->height, arguments->frames)
            : ui::OrbitTiming{};
    ui::writePng(image, arguments->output);
    if (arguments->common.json) {
      const nlohmann::json summary = {
          {"input", arguments->input},
          {"output", arguments->output},
          {"points", cloud.size()},
          {"color", by},
          {"width", image.width},
          {"height", image.height},
          {"ellipsoids", ellipsoids},
          {"drawn_ellipsoids", scene.drawnEllipsoidCount()},
          {"point_budget", arguments->pointBudget},
          {"detail", ui::detailModeName(mode)},
          {"drawn_points", drawn},
          {"every_point_in_view_drawn", complete},
          {"hierarchy_s", hierarchySeconds},
          {"hierarchy_bytes", scene.hierarchy() ? scene.hierarchy()->memoryBytes() : 0},
          {"first_frame_s", firstFrameSeconds},
          {"refined_frame_s", refinedSeconds},
          {"frame_ms", 1000.0 * orbit.frameSeconds},
          {"refine_ms", 1000.0 * orbit.refineSeconds},
          {"total_s", secondsSince(start)}};
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf("rendered %zu points coloured by %s to %s (%dx%d)\n", cloud.size(), by.c_str(),
                  arguments->output.c_str(), image.width, image.height);
    }
    return 0;
  };
}

}  // namespace lidarscope::app
