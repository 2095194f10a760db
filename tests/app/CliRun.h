#pragma once
// Running lidarscope-cli as a user does, for the app tests: exit code, stdout and stderr.

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/support/TestData.h"

namespace {

struct CliRun {
  int exitCode = -1;
  std::string out;
  std::string err;
};

/// Runs the CLI with `arguments`; `prefix` goes before it (an environment change).
inline CliRun runCli(const std::string& arguments, const std::string& prefix = "") {
  const std::string dir = lidarscope::test::makeTempDir();
  const std::string command = prefix + std::string(LIDARSCOPE_CLI_PATH) + " " + arguments + " >" +
                              dir + "/out 2>" + dir + "/err";
  CliRun run;
  const int status = std::system(command.c_str());
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  run.out = slurp(dir + "/out");
  run.err = slurp(dir + "/err");
  return run;
}

}  // namespace
