// lidarscope-cli scales IN OUT: per-point scale selection; OUT gets the chosen radius and k, the
// curvature and density estimates, the oriented normal and every feature at the chosen scale.

#include <algorithm>
#include <cstdio>
#include <memory>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "app/cli/ScaleOptions.h"
#include "core/common/Error.h"
#include "core/io/AtomicFile.h"
#include "core/report/ReportTables.h"

namespace lidarscope::app {

namespace {
struct ScalesArguments {
  std::string input;
  std::string output;
  std::string select = "mitra";
  CommonOptions common;
  OutputOptions writing;
  ScaleOptions scale;
  std::vector<std::uint32_t> trace;
  std::string traceOutput;
};

void writeTraces(const std::string& path, const std::vector<std::uint32_t>& points,
                 const core::ScaleResult& result) {
  core::io::AtomicFile file(path);
  file.write(core::scaleTraceCsv(points, result.traces));
  file.commit();
}
}  // namespace

CommandRunner addScalesCommand(CLI::App& cli) {
  auto arguments = std::make_shared<ScalesArguments>();
  CLI::App* command = cli.add_subcommand(
      "scales", "Per-point scale selection (Mitra with dampening, eigenentropy, dimensionality)");
  command->add_option("input", arguments->input, "Input cloud")->required();
  command->add_option("output", arguments->output, "Output cloud with the scale and feature fields")
      ->required();
  command
      ->add_option("--select", arguments->select,
                   "mitra|eigenentropy|dimensionality|fixed-radius|fixed-count")
      ->check(CLI::IsMember(
          {"mitra", "eigenentropy", "dimensionality", "fixed-radius", "fixed-count"}));
  command->add_option("--fixed-radius", arguments->scale.parameters.fixedRadius,
                      "Radius of fixed-radius (m)");
  command->add_option("--fixed-count", arguments->scale.parameters.fixedCount, "k of fixed-count");
  command
      ->add_option("--trace", arguments->trace, "Point indices whose Mitra iterations are recorded")
      ->delimiter(',');
  command->add_option("--trace-out", arguments->traceOutput, "CSV of the traced iterations");
  addScaleFlags(*command, arguments->scale);
  addCommonFlags(*command, arguments->common);
  addWriteFlags(*command, arguments->writing);
  addReadFlags(*command, arguments->common);
  return [arguments]() {
    core::ScaleParameters parameters = scaleParametersFrom(
        arguments->scale, core::parseScaleMethod(arguments->select), arguments->common.threads);
    parameters.tracePoints = arguments->trace;
    if (!arguments->trace.empty() && arguments->traceOutput.empty()) {
      throw core::ParameterError("--trace needs --trace-out CSV");
    }
    auto task = makeTask(arguments->common);
    validateOutputOptions(arguments->writing);
    const auto start = std::chrono::steady_clock::now();
    auto read = readInputCloud(arguments->input, arguments->common, task);
    if (!parameters.sensorOrigin && read.cloud.sensorOrigin) {
      parameters.sensorOrigin = read.cloud.sensorOrigin;  // the file's viewpoint
    }
    const double readSeconds = secondsSince(start);
    const auto selectStart = std::chrono::steady_clock::now();
    const core::ScaleResult result = core::selectScales(read.cloud, parameters, task);
    const double selectSeconds = secondsSince(selectStart);
    core::attachScales(read.cloud, result, parameters.threads);
    if (!arguments->traceOutput.empty()) {
      writeTraces(arguments->traceOutput, arguments->trace, result);
    }
    writeOutputCloud(arguments->output, read.cloud, arguments->writing, {}, task);
    std::vector<double> radii;
    std::vector<double> ks;
    for (const core::PointScale& s : result.scales) {
      if (s.k > 0) {
        radii.push_back(s.radius);
        ks.push_back(s.k);
      }
    }
    const double totalSeconds = secondsSince(start);
    const double convergedFraction =
        result.scales.empty()
            ? 0.0
            : static_cast<double>(result.converged) / static_cast<double>(result.scales.size());
    if (arguments->common.json) {
      const nlohmann::json summary = {{"input", arguments->input},
                                      {"output", arguments->output},
                                      {"select", arguments->select},
                                      {"points", read.cloud.size()},
                                      {"with_scale", radii.size()},
                                      {"converged_fraction", convergedFraction},
                                      {"mean_iterations", result.meanIterations},
                                      {"median_radius", median(radii)},
                                      {"median_k", median(ks)},
                                      {"read_s", readSeconds},
                                      {"select_s", selectSeconds},
                                      {"total_s", totalSeconds}};
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf(
          "%zu points, %s: median radius %.3f m (k %.0f), %.1f %% converged in %.1f iterations on "
          "average; "
          "%.3f s; wrote %s\n",
          read.cloud.size(), arguments->select.c_str(), median(radii), median(ks),
          100.0 * convergedFraction, result.meanIterations, selectSeconds,
          arguments->output.c_str());
    }
    return 0;
  };
}

}  // namespace lidarscope::app
