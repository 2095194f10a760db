// lidarscope-cli compare-support IN: how far the voxel-cube support's eigenvalues are from exact
// per-point balls of the same radius (docs/benchmarks.md, "Cube against ball").

#include <cstdio>
#include <memory>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/analysis/CubeVsSphere.h"

namespace lidarscope::app {

namespace {
struct CompareArguments {
  std::string input;
  CommonOptions common;
  AnalysisOptions analysis;
  std::size_t stride = 10;
};

nlohmann::json toJson(const core::Quantiles& q) { return {{"median", q.median}, {"p90", q.p90}}; }
}  // namespace

CommandRunner addCompareSupportCommand(CLI::App& cli) {
  auto arguments = std::make_shared<CompareArguments>();
  CLI::App* command = cli.add_subcommand(
      "compare-support",
      "Voxel-cube support against exact per-point balls: eigenvalues, normals, saliency");
  command->add_option("input", arguments->input, "Input cloud")->required();
  command->add_option("--stride", arguments->stride, "Compare every N-th point (default 10)")
      ->check(kPositive);
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  addAnalysisFlags(*command, arguments->analysis);
  return [arguments]() {
    const core::AnalysisSettings settings = settingsFrom(arguments->analysis, arguments->common);
    auto task = makeTask(arguments->common);
    auto read = readInputCloud(arguments->input, arguments->common, task);
    core::FeatureRun run;
    run.run(read.cloud, settings, task);
    const auto start = std::chrono::steady_clock::now();
    const core::CubeVsSphereReport report =
        core::compareCubeWithSphere(read.cloud, run, arguments->stride, task);
    const double seconds = secondsSince(start);
    if (arguments->common.json) {
      const nlohmann::json summary = {
          {"input", arguments->input},
          {"radius", settings.supportRadius},
          {"voxel", settings.voxelSize},
          {"sampled", report.sampled},
          {"cube_to_ball_points", report.cubeToBallPoints},
          {"spread_ratio", report.spreadRatio},
          {"normalised_lambda_difference",
           {toJson(report.eigenvalueDifference[0]), toJson(report.eigenvalueDifference[1]),
            toJson(report.eigenvalueDifference[2])}},
          {"normal_angle_deg", toJson(report.normalAngleDegrees)},
          {"saliency_agreement", report.saliencyAgreement},
          {"ball_s", seconds}};
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf(
          "%zu points compared at r = %g m (cube holds %.2fx the ball's points, spread %.2fx):\n"
          "  |e_i(cube) - e_i(ball)|, e_i = l_i / sum l, median (p90): l0 %.4f (%.4f), l1 %.4f "
          "(%.4f), l2 %.4f (%.4f)\n"
          "  normal angle median %.2f deg (p90 %.2f); same dominant saliency %.1f %%\n",
          report.sampled, settings.supportRadius, report.cubeToBallPoints, report.spreadRatio,
          report.eigenvalueDifference[0].median, report.eigenvalueDifference[0].p90,
          report.eigenvalueDifference[1].median, report.eigenvalueDifference[1].p90,
          report.eigenvalueDifference[2].median, report.eigenvalueDifference[2].p90,
          report.normalAngleDegrees.median, report.normalAngleDegrees.p90,
          100.0 * report.saliencyAgreement);
    }
    return 0;
  };
}

}  // namespace lidarscope::app
