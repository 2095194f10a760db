// lidarscope-cli: every core capability headless (../shared/docs/cli.md is the contract).

#include <map>
#include <string_view>

#include "app/cli/Commands.h"
#include "core/io/AtomicFile.h"

int main(int argc, char** argv) {
  using namespace lidarscope;
  if (argc > 1 && std::string_view(argv[1]) == "render") {
    return app::runRenderExecutable(argv);
  }
  CLI::App cli("LidarScope: look inside lidar point clouds", "lidarscope-cli");
  cli.require_subcommand(1);
  // Global, after any command: an option a command does not know falls through to here.
  cli.fallthrough();
  cli.add_flag_callback(
      "--force", [] { core::io::AtomicFile::setReplaceWriteProtected(true); },
      "Replace output files that are write-protected");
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
  runners["objects"] = app::addObjectsCommand(cli);
  runners["tile"] = app::addTileCommand(cli);
  runners["join-components"] = app::addJoinComponentsCommand(cli);
  runners["merge"] = app::addMergeCommand(cli);
  app::listRenderCommand(cli);
  return app::runCommandLine(cli, runners, argc, argv);
}
