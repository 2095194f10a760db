// lidarscope-cli ndt-eval IN: the ICRA 2011 cross-validated accuracy of NDT maps against OctoMap;
// DIR gets roc.csv, accuracy.csv and precision.csv.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/common/Error.h"
#include "core/io/AtomicFile.h"
#include "core/ndt/OccupancyEvaluation.h"
#include "core/report/ReportTables.h"

namespace lidarscope::app {

namespace {
struct NdtEvalArguments {
  std::string input;
  std::string origin;
  std::string outputDir;
  std::vector<std::string> models = {"ndt-grid", "ndt-octree", "ndt-interp", "octomap"};
  core::OccupancyEvaluationOptions options;
  CommonOptions common;
};

std::string cellName(double cell) {
  std::ostringstream text;
  text << cell;
  return text.str();
}

void writeCurves(const std::string& dir, const core::OccupancyEvaluation& report) {
  std::filesystem::create_directories(dir);
  core::io::AtomicFile roc(dir + "/roc.csv");
  core::io::AtomicFile accuracy(dir + "/accuracy.csv");
  core::io::AtomicFile precision(dir + "/precision.csv");
  roc.write(core::rocCsv(report));
  accuracy.write(core::accuracyCsv(report));
  precision.write(core::precisionCsv(report));
  roc.commit();
  accuracy.commit();
  precision.commit();
}
}  // namespace

CommandRunner addNdtEvalCommand(CLI::App& cli) {
  auto arguments = std::make_shared<NdtEvalArguments>();
  CLI::App* command = cli.add_subcommand(
      "ndt-eval",
      "Cross-validated accuracy of NDT-Grid / Octree / Interpolated against OctoMap (ICRA 2011)");
  command->add_option("input", arguments->input, "One scan taken from one position")->required();
  command->add_option("--origin", arguments->origin,
                      "Sensor position X,Y,Z (default: the file's viewpoint)");
  command
      ->add_option("--cells", arguments->options.cellSizes,
                   "Cell sizes in metres (default 0.5,1,2,4)")
      ->delimiter(',');
  command
      ->add_option("--models", arguments->models,
                   "ndt-grid,ndt-octree,ndt-interp,octomap (default all)")
      ->delimiter(',')
      ->check(CLI::IsMember({"ndt-grid", "ndt-octree", "ndt-interp", "octomap"}));
  command->add_option("--folds", arguments->options.folds, "Cross-validation folds (default 10)");
  command->add_option("--seed", arguments->options.seed, "Fold and negative seed (default 1)");
  command->add_option("--ndt-threshold", arguments->options.ndtThreshold,
                      "NDT operating threshold (default 0.1)");
  command->add_option("--out", arguments->outputDir,
                      "Folder for roc.csv, accuracy.csv, precision.csv");
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  return [arguments]() {
    core::OccupancyEvaluationOptions options = arguments->options;
    options.models.clear();
    for (const std::string& name : arguments->models) {
      options.models.push_back(core::parseOccupancyModel(name));
    }
    options.threads = arguments->common.threads;
    options.validate();
    auto task = makeTask(arguments->common);
    const auto start = std::chrono::steady_clock::now();
    auto read = readInputCloud(arguments->input, arguments->common, task);
    Eigen::Vector3d origin;
    if (!arguments->origin.empty()) {
      origin = parsePoint(arguments->origin, "--origin");
    } else if (read.cloud.sensorOrigin) {
      origin = *read.cloud.sensorOrigin;
    } else {
      throw core::ParameterError(arguments->input +
                                 " says nothing about the sensor position: give --origin X,Y,Z");
    }
    const core::OccupancyEvaluation report =
        core::evaluateOccupancy(read.cloud, origin, options, task);
    if (!arguments->outputDir.empty()) {
      writeCurves(arguments->outputDir, report);
    }
    if (arguments->common.json) {
      nlohmann::json models = nlohmann::json::object();
      for (const core::OccupancyModelResult& r : report.results) {
        models[std::string(core::occupancyModelName(r.model))][cellName(r.cellSize)] = {
            {"auc", r.auc},
            {"accuracy", r.accuracy},
            {"precision", r.precision},
            {"threshold", r.threshold},
            {"build_s", r.buildSeconds},
            {"queries_per_s", r.queriesPerSecond},
            {"cells", r.cells}};
      }
      const nlohmann::json summary = {
          {"input", arguments->input}, {"points", report.points},
          {"folds", options.folds},    {"origin", {origin.x(), origin.y(), origin.z()}},
          {"models", models},          {"total_s", secondsSince(start)}};
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf("%zu points, %d folds, sensor at (%g, %g, %g):\n", report.points, options.folds,
                  origin.x(), origin.y(), origin.z());
      std::printf("  %-11s %6s %7s %9s %10s %9s %12s\n", "model", "cell", "AUC", "accuracy",
                  "precision", "build ms", "queries/s");
      for (const core::OccupancyModelResult& r : report.results) {
        std::printf("  %-11s %6g %7.4f %9.4f %10.4f %9.2f %12.3g\n",
                    std::string(core::occupancyModelName(r.model)).c_str(), r.cellSize, r.auc,
                    r.accuracy, r.precision, 1000.0 * r.buildSeconds, r.queriesPerSecond);
      }
    }
    return 0;
  };
}

}  // namespace lidarscope::app
