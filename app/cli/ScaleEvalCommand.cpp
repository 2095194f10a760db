// lidarscope-cli scale-eval IN: normal angle error of each scale selection and of fixed scales
// against the ground-truth normals IN carries (normal_x/y/z).

#include <cstdio>
#include <memory>
#include <sstream>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "app/cli/ScaleOptions.h"
#include "core/analysis/NormalError.h"

namespace lidarscope::app {

namespace {
struct ScaleEvalArguments {
  std::string input;
  std::vector<std::string> select = {"mitra",          "mitra-unrefined", "mitra-seed",
                                     "mitra-undamped", "eigenentropy",    "dimensionality"};
  std::vector<double> fixedRadii;
  std::vector<int> fixedCounts;
  CommonOptions common;
  ScaleOptions scale;
};

struct Candidate {
  std::string name;
  core::ScaleParameters parameters;
};

std::string formatNumber(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::vector<Candidate> candidatesFrom(const ScaleEvalArguments& a) {
  std::vector<Candidate> candidates;
  for (const std::string& name : a.select) {
    const bool undamped = name == "mitra-undamped";
    const bool seed = name == "mitra-seed";
    const bool unrefined = name == "mitra-unrefined";
    core::ScaleParameters p = scaleParametersFrom(
        a.scale, core::parseScaleMethod(undamped || seed || unrefined ? "mitra" : name),
        a.common.threads);
    if (unrefined || undamped ||
        seed) {  // the iteration's k as it stands (Lalonde et al.'s method)
      p.refineByPredictedError = false;
    }
    if (undamped) {  // Lalonde et al.'s iteration without dampening
      p.dampening = 1.0;
    }
    if (undamped || seed) {  // Lalonde et al.'s fixed gamma
      p.adaptiveDampening = false;
    }
    candidates.push_back({name, p});
  }
  for (double radius : a.fixedRadii) {
    core::ScaleParameters p =
        scaleParametersFrom(a.scale, core::ScaleMethod::FixedRadius, a.common.threads);
    p.fixedRadius = radius;
    p.validate();
    candidates.push_back({"fixed:" + formatNumber(radius), p});
  }
  for (int k : a.fixedCounts) {
    core::ScaleParameters p =
        scaleParametersFrom(a.scale, core::ScaleMethod::FixedCount, a.common.threads);
    p.fixedCount = k;
    p.validate();
    candidates.push_back({"knn:" + std::to_string(k), p});
  }
  return candidates;
}
}  // namespace

CommandRunner addScaleEvalCommand(CLI::App& cli) {
  auto arguments = std::make_shared<ScaleEvalArguments>();
  CLI::App* command = cli.add_subcommand(
      "scale-eval",
      "Normal error of scale selections and fixed scales against ground-truth normals");
  command->add_option("input", arguments->input, "Cloud with normal_x, normal_y, normal_z")
      ->required();
  command
      ->add_option(
          "--select", arguments->select,
          "Selections: mitra (LidarScope's: gamma halved on reversal, k refined by predicted "
          "error), mitra-unrefined (without the refinement), mitra-seed (Lalonde et al.: fixed "
          "gamma, unrefined), mitra-undamped (gamma 1, unrefined), eigenentropy, dimensionality")
      ->delimiter(',')
      ->check(CLI::IsMember({"mitra", "mitra-unrefined", "mitra-seed", "mitra-undamped",
                             "eigenentropy", "dimensionality"}));
  command->add_option("--fixed", arguments->fixedRadii, "Fixed radii to compare (m)")
      ->delimiter(',');
  command->add_option("--fixed-k", arguments->fixedCounts, "Fixed neighbour counts to compare")
      ->delimiter(',');
  addScaleFlags(*command, arguments->scale);
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  return [arguments]() {
    const std::vector<Candidate> candidates = candidatesFrom(*arguments);
    auto task = makeTask(arguments->common);
    auto read = readInputCloud(arguments->input, arguments->common, task);
    nlohmann::json results = nlohmann::json::object();
    std::string best;
    double bestMean = 1e300;
    for (const Candidate& candidate : candidates) {
      const auto start = std::chrono::steady_clock::now();
      const core::ScaleResult result = core::selectScales(read.cloud, candidate.parameters, task);
      const double seconds = secondsSince(start);
      const core::NormalErrorSummary error = core::normalError(read.cloud, result.features);
      std::vector<double> radii;
      for (const core::PointScale& s : result.scales) {
        if (s.k > 0) {
          radii.push_back(s.radius);
        }
      }
      results[candidate.name] = {
          {"mean_deg", error.meanDegrees},  {"median_deg", error.medianDegrees},
          {"p90_deg", error.p90Degrees},    {"missing", error.missing},
          {"median_radius", median(radii)}, {"select_s", seconds}};
      if (error.meanDegrees < bestMean) {
        bestMean = error.meanDegrees;
        best = candidate.name;
      }
      if (!arguments->common.json) {
        std::printf("%-16s mean %6.2f deg  median %6.2f  p90 %6.2f  radius %.3f m  %.2f s\n",
                    candidate.name.c_str(), error.meanDegrees, error.medianDegrees,
                    error.p90Degrees, median(radii), seconds);
      }
    }
    if (arguments->common.json) {
      const nlohmann::json summary = {{"input", arguments->input},
                                      {"points", read.cloud.size()},
                                      {"results", results},
                                      {"best", best}};
      std::printf("%s\n", summary.dump(2).c_str());
    }
    return 0;
  };
}

}  // namespace lidarscope::app
