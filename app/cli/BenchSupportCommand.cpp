// lidarscope-cli bench-support IN --radii LIST --methods LIST --out CSV: time per voxel vs radius
// per method (Lalonde et al.'s figure), with reads, reuse and the gap histograms.

#include <cstdio>
#include <memory>
#include <sstream>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/common/Error.h"
#include "core/io/AtomicFile.h"
#include "core/report/ReportTables.h"
#include "core/support/SupportTiming.h"

namespace lidarscope::app {

namespace {
struct BenchArguments {
  std::string input;
  std::string radii = "0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1.0";
  std::string methods = "direct,default-scan,optimized-scan,fast";
  std::string output;
  std::string histogramOutput;
  int repeat = 1;
  CommonOptions common;
  AnalysisOptions analysis;
};

}  // namespace

CommandRunner addBenchSupportCommand(CLI::App& cli) {
  auto arguments = std::make_shared<BenchArguments>();
  CLI::App* command = cli.add_subcommand("bench-support", "Time the support-region methods");
  command->add_option("input", arguments->input, "Input cloud")->required();
  command->add_option("--radii", arguments->radii, "Comma-separated radii in metres");
  command->add_option("--methods", arguments->methods, "Comma-separated methods");
  command->add_option("--out", arguments->output, "CSV of the timings")->required();
  command->add_option("--histograms", arguments->histogramOutput,
                      "CSV of the gap-to-previous histograms (method,radius,axis,gap,count)");
  command
      ->add_option("--repeat", arguments->repeat, "Runs per method and radius; the median is kept")
      ->check(kPositive);
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  addAnalysisFlags(*command, arguments->analysis);
  return [arguments]() {
    const core::AnalysisSettings base = settingsFrom(arguments->analysis, arguments->common);
    core::SupportTimingOptions options;
    options.methods.clear();
    try {
      for (const auto& name : splitList(arguments->methods)) {
        options.methods.push_back(core::parseSupportMethod(name, false));
      }
    } catch (const core::ParameterError& error) {
      throw UsageError("--methods " + arguments->methods + ": " + error.what());
    }
    options.radii = parseRadii("--radii", arguments->radii);
    options.scanAxis = base.scanAxis;
    options.threads = base.threads;
    options.repeat = arguments->repeat;
    try {
      options.validate(base.voxelSize);
    } catch (const core::ParameterError& error) {
      throw UsageError("--radii " + arguments->radii + ": " + error.what());
    }
    auto task = makeTask(arguments->common);
    const auto read = readInputCloud(arguments->input, arguments->common, task);
    core::VoxelGrid grid(base.voxelSize);
    grid.build(read.cloud, task);
    const std::vector<core::SupportTiming> timings = core::timeSupportMethods(grid, options, task);
    const std::string csv = core::supportTimingCsv(timings);
    core::io::AtomicFile out(arguments->output);
    out.write(csv);
    out.commit();
    if (!arguments->histogramOutput.empty()) {
      core::io::AtomicFile hist(arguments->histogramOutput);
      hist.write(core::gapHistogramCsv(timings));
      hist.commit();
    }
    if (arguments->common.json) {
      nlohmann::json runs = nlohmann::json::array();
      for (const core::SupportTiming& t : timings) {
        runs.push_back({{"method", std::string(core::methodName(t.method))},
                        {"radius", t.radius},
                        {"k", t.stats.k},
                        {"seconds", t.seconds},
                        {"reads_per_voxel", t.stats.readsPerVoxel()},
                        {"reuse_fraction", t.stats.reuseFraction()}});
      }
      std::printf("%s\n",
                  nlohmann::json{
                      {"points", read.cloud.size()}, {"voxels", grid.voxelCount()}, {"runs", runs}}
                      .dump(2)
                      .c_str());
    } else {
      std::fprintf(stderr, "%s", csv.c_str());
    }
    return 0;
  };
}

}  // namespace lidarscope::app
