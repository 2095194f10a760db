#pragma once
// Registration of lidarscope-cli's subcommands; each returns the process exit code when run.

#include <CLI/CLI.hpp>
#include <functional>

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
#ifdef LIDARSCOPE_WITH_RENDER
CommandRunner addRenderCommand(CLI::App& cli);
#endif

}  // namespace lidarscope::app
