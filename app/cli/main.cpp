// lidarscope-cli: every core capability headless (../shared/docs/cli.md is the contract).

#include <cstdio>
#include <map>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/common/Error.h"

int main(int argc, char** argv) {
  using namespace lidarscope;
  CLI::App cli("LidarScope: look inside lidar point clouds", "lidarscope-cli");
  cli.require_subcommand(1);
  std::map<std::string, app::CommandRunner> runners;
  runners["info"] = app::addInfoCommand(cli);
  runners["convert"] = app::addConvertCommand(cli);
  runners["features"] = app::addFeaturesCommand(cli);
  runners["bench-support"] = app::addBenchSupportCommand(cli);
  runners["compare-support"] = app::addCompareSupportCommand(cli);
  runners["train"] = app::addTrainCommand(cli);
  runners["classify"] = app::addClassifyCommand(cli);
  runners["eval"] = app::addEvalCommand(cli);
  runners["scales"] = app::addScalesCommand(cli);
  runners["scale-eval"] = app::addScaleEvalCommand(cli);
  runners["synthetic"] = app::addSyntheticCommand(cli);
  runners["ndt"] = app::addNdtCommand(cli);
  runners["ndt-eval"] = app::addNdtEvalCommand(cli);
  runners["playback"] = app::addPlaybackCommand(cli);
#ifdef LIDARSCOPE_WITH_RENDER
  runners["render"] = app::addRenderCommand(cli);
#endif
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return cli.exit(error);
  }
  app::installSignalHandlers();
  const std::string name = cli.get_subcommands().front()->get_name();
  try {
    return runners.at(name)();
  } catch (const core::CancelledError& error) {
    std::fprintf(stderr, "lidarscope-cli %s: cancelled; no output written\n", name.c_str());
    return 130;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "lidarscope-cli %s: %s\n", name.c_str(), error.what());
    return 1;
  }
}
