#pragma once
// Registration of lidarscope-cli's subcommands; each returns the process exit code when run.

#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <string>

namespace lidarscope::app {

using CommandRunner = std::function<int()>;

CommandRunner addInfoCommand(CLI::App& cli);
CommandRunner addConvertCommand(CLI::App& cli);
CommandRunner addFeaturesCommand(CLI::App& cli);
CommandRunner addBenchSupportCommand(CLI::App& cli);
CommandRunner addCompareSupportCommand(CLI::App& cli);
CommandRunner addTrainCommand(CLI::App& cli);
CommandRunner addClassifyCommand(CLI::App& cli);
CommandRunner addEvalCommand(CLI::App& cli);
CommandRunner addScalesCommand(CLI::App& cli);
CommandRunner addScaleEvalCommand(CLI::App& cli);
CommandRunner addSyntheticCommand(CLI::App& cli);
CommandRunner addNdtCommand(CLI::App& cli);
CommandRunner addNdtEvalCommand(CLI::App& cli);
CommandRunner addPlaybackCommand(CLI::App& cli);
CommandRunner addTileCommand(CLI::App& cli);
CommandRunner addMergeCommand(CLI::App& cli);
CommandRunner addJoinComponentsCommand(CLI::App& cli);
CommandRunner addObjectsCommand(CLI::App& cli);
CommandRunner addRenderCommand(CLI::App& cli);  ///< in lidarscope-render only

/// lidarscope-cli's `render`: listed among its commands, run by lidarscope-render.
void listRenderCommand(CLI::App& cli);
/// Replaces this process by lidarscope-render (beside this executable) with the same arguments;
/// returns only when that fails, with exit code 1 after saying why.
int runRenderExecutable(char** argv);

/// Parses the command line, installs the signal handlers, runs the chosen command and turns its
/// errors into one line on stderr and an exit code (1; 130 when cancelled).
int runCommandLine(CLI::App& cli, const std::map<std::string, CommandRunner>& runners, int argc,
                   char** argv);

}  // namespace lidarscope::app
