// lidarscope-cli convert IN OUT: any readable format to any writable one, every field kept.

#include <cstdio>
#include <memory>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/common/Error.h"

namespace lidarscope::app {

namespace {
struct ConvertArguments {
  std::string input;
  std::string output;
  CommonOptions common;
  OutputOptions writing;
};
}  // namespace

CommandRunner addConvertCommand(CLI::App& cli) {
  auto arguments = std::make_shared<ConvertArguments>();
  CLI::App* command = cli.add_subcommand("convert", "Convert a cloud to another format");
  command->add_option("input", arguments->input, "Input cloud")->required();
  command
      ->add_option("output", arguments->output,
                   "Output cloud (.pcd .ply .las .laz or text .xyz/.txt/.asc/.csv)")
      ->required();
  addCommonFlags(*command, arguments->common);
  addWriteFlags(*command, arguments->writing);
  addReadFlags(*command, arguments->common);
  return [arguments]() {
    auto task = makeTask(arguments->common);
    validateOutputOptions(arguments->writing);
    checkWritableCloudPath(arguments->output);  // before spending time on reading
    const auto start = std::chrono::steady_clock::now();
    auto result = readInputCloud(arguments->input, arguments->common, task);
    const double readSeconds = secondsSince(start);
    const auto writeStart = std::chrono::steady_clock::now();
    writeOutputCloud(arguments->output, result.cloud, arguments->writing, {}, task);
    const double writeSeconds = secondsSince(writeStart);
    if (arguments->common.json) {
      const nlohmann::json summary = {{"input", arguments->input},
                                      {"output", arguments->output},
                                      {"points", result.cloud.size()},
                                      {"dropped_non_finite", result.report.droppedNonFinite},
                                      {"fields", result.cloud.fields().size()},
                                      {"read_s", readSeconds},
                                      {"write_s", writeSeconds},
                                      {"total_s", secondsSince(start)}};
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf("wrote %zu points to %s\n", result.cloud.size(), arguments->output.c_str());
    }
    return 0;
  };
}

}  // namespace lidarscope::app
