// lidarscope-render: the `render` command of lidarscope-cli, which runs this executable with its
// own arguments (see RenderDelegate.cpp); on its own it takes the same command line.

#include <map>

#include "app/cli/Commands.h"

int main(int argc, char** argv) {
  using namespace lidarscope;
  CLI::App cli("LidarScope: look inside lidar point clouds", "lidarscope-cli");
  cli.require_subcommand(1);
  std::map<std::string, app::CommandRunner> runners;
  runners["render"] = app::addRenderCommand(cli);
  return app::runCommandLine(cli, runners, argc, argv);
}
