// lidarscope-cli bench-support IN --radii LIST --methods LIST --out CSV: time per voxel vs radius
// per method (the seed's figure), with reads, reuse and the gap histograms.

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/common/Error.h"
#include "core/io/AtomicFile.h"
#include "core/support/SupportSums.h"

namespace lidarscope::app {

namespace {
struct BenchArguments {
  std::string input;
  std::string radii = "0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1.0";
  std::string methods = "direct,default,optimized,fast";
  std::string output;
  std::string histogramOutput;
  int repeat = 1;
  CommonOptions common;
  AnalysisOptions analysis;
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    if (!item.empty()) {
      items.push_back(item);
    }
  }
  return items;
}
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
  command->add_option("--repeat", arguments->repeat, "Runs per method and radius; the median is kept")
      ->check(CLI::PositiveNumber);
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  addAnalysisFlags(*command, arguments->analysis);
  return [arguments]() {
    const core::AnalysisSettings base = settingsFrom(arguments->analysis, arguments->common);
    std::vector<core::SupportMethod> methods;
    for (const auto& name : splitList(arguments->methods)) {
      const auto method = core::methodFromName(name);
      if (!method) {
        throw core::ParameterError("unknown method '" + name + "' (direct, default, optimized, fast)");
      }
      methods.push_back(*method);
    }
    std::vector<double> radii;
    for (const auto& text : splitList(arguments->radii)) {
      radii.push_back(std::stod(text));
      core::supportHalfWidth(radii.back(), base.voxelSize);
    }
    auto task = makeTask(arguments->common);
    const auto read = core::io::readCloud(arguments->input, readOptionsFrom(arguments->common), task);
    core::VoxelGrid grid(base.voxelSize);
    grid.build(read.cloud, task);
    grid.find({0, 0, 0});  // the hash index, outside the timings
    std::string csv = "method,radius,k,voxels,seconds,us_per_voxel,reads_per_voxel,reuse_fraction\n";
    std::string histograms = "method,radius,axis,gap,count\n";
    nlohmann::json runs = nlohmann::json::array();
    core::SupportResult result;
    for (const double radius : radii) {
      for (const auto method : methods) {
        core::SupportParameters parameters;
        parameters.radius = radius;
        parameters.method = method;
        parameters.scanAxis = base.scanAxis;
        parameters.threads = base.threads;
        std::vector<double> seconds;
        for (int r = 0; r < arguments->repeat; ++r) {
          core::computeSupportSums(grid, parameters, result, task);
          seconds.push_back(result.stats.seconds);
        }
        const double medianSeconds = median(seconds);
        const auto& stats = result.stats;
        const std::string name(core::methodName(method));
        char line[256];
        std::snprintf(line, sizeof(line), "%s,%g,%d,%llu,%.6f,%.4f,%.2f,%.4f\n", name.c_str(), radius,
                      stats.k, static_cast<unsigned long long>(stats.voxels), medianSeconds,
                      1e6 * medianSeconds / static_cast<double>(stats.voxels), stats.readsPerVoxel(),
                      stats.reuseFraction());
        csv += line;
        for (int axis = 0; axis < 3; ++axis) {
          for (std::size_t gap = 0; gap < stats.gapHistogram[axis].size(); ++gap) {
            if (stats.gapHistogram[axis][gap] > 0) {
              histograms += name + "," + std::to_string(radius) + "," + "xyz"[axis] + "," +
                            (gap + 1 == stats.gapHistogram[axis].size() ? std::string("none")
                                                                       : std::to_string(gap)) +
                            "," + std::to_string(stats.gapHistogram[axis][gap]) + "\n";
            }
          }
        }
        runs.push_back({{"method", name}, {"radius", radius}, {"k", stats.k},
                        {"seconds", medianSeconds}, {"reads_per_voxel", stats.readsPerVoxel()},
                        {"reuse_fraction", stats.reuseFraction()}});
        if (!arguments->common.json) {
          std::fprintf(stderr, "%s", line);
        }
      }
    }
    core::io::AtomicFile out(arguments->output);
    out.write(csv);
    out.commit();
    if (!arguments->histogramOutput.empty()) {
      core::io::AtomicFile hist(arguments->histogramOutput);
      hist.write(histograms);
      hist.commit();
    }
    if (arguments->common.json) {
      std::printf("%s\n", nlohmann::json{{"points", read.cloud.size()},
                                         {"voxels", grid.voxelCount()},
                                         {"runs", runs}}
                                .dump(2)
                                .c_str());
    }
    return 0;
  };
}

}  // namespace lidarscope::app
