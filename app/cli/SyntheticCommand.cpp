// lidarscope-cli synthetic SHAPE OUT: a sampled surface with its true normals, for scale-eval and
// for running the peers on the same cloud.

#include <cstdio>
#include <memory>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/analysis/SyntheticSurfaces.h"

namespace lidarscope::app {

namespace {
struct SyntheticArguments {
  std::string shape;
  std::string output;
  core::SyntheticOptions options;
  CommonOptions common;
  OutputOptions writing;
};
}  // namespace

CommandRunner addSyntheticCommand(CLI::App& cli) {
  auto arguments = std::make_shared<SyntheticArguments>();
  CLI::App* command =
      cli.add_subcommand("synthetic", "Write a sampled surface with ground-truth normals");
  command->add_option("shape", arguments->shape, "plane|sphere|cylinder|crease|junction")
      ->required()
      ->check(CLI::IsMember({"plane", "sphere", "cylinder", "crease", "junction"}));
  command->add_option("output", arguments->output, "Output cloud (normal_x/y/z and face fields)")
      ->required();
  command->add_option("--points", arguments->options.points, "Points (default 20000)")
      ->check(kPositive);
  command
      ->add_option("--noise", arguments->options.noise,
                   "Gaussian noise sigma in metres (default 0)")
      ->check(kNonNegative);
  command
      ->add_option("--density-ratio", arguments->options.densityRatio,
                   "Density at low x over density at high x, exponential falloff (default 1)")
      ->check(CLI::Range(1.0, 1e6));
  command->add_option("--seed", arguments->options.seed, "Random seed (default 1)");
  addCommonFlags(*command, arguments->common);
  addWriteFlags(*command, arguments->writing);
  return [arguments]() {
    arguments->options.shape = core::parseSyntheticShape(arguments->shape);
    core::PointCloud cloud = core::makeSyntheticSurface(arguments->options);
    auto task = makeTask(arguments->common);
    validateOutputOptions(arguments->writing);
    writeOutputCloud(arguments->output, cloud, arguments->writing, {}, task);
    if (arguments->common.json) {
      const nlohmann::json summary = {{"shape", arguments->shape},
                                      {"points", cloud.size()},
                                      {"noise", arguments->options.noise},
                                      {"density_ratio", arguments->options.densityRatio},
                                      {"output", arguments->output}};
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf("%zu points on a %s, noise %g m; wrote %s\n", cloud.size(),
                  arguments->shape.c_str(), arguments->options.noise, arguments->output.c_str());
    }
    return 0;
  };
}

}  // namespace lidarscope::app
