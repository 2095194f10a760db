// `lidarscope-cli render` runs lidarscope-render, built beside this executable, with the same
// arguments: only rendering loads VTK, whose many shared libraries would slow every other
// command's start-up.

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>

#include "app/cli/Commands.h"

namespace lidarscope::app {

namespace {
constexpr const char* kRenderExecutable = "lidarscope-render";
constexpr const char* kRenderSummary = "Offscreen PNG of a cloud coloured by a field";
}  // namespace

void listRenderCommand(CLI::App& cli) {
  // Listed in --help only: main hands `render` over before parsing.
  cli.add_subcommand("render", kRenderSummary)->prefix_command()->set_help_flag();
}

int runRenderExecutable(char** argv) {
  char self[PATH_MAX];
  const ssize_t length = ::readlink("/proc/self/exe", self, sizeof(self) - 1);
  std::string path = kRenderExecutable;
  if (length > 0) {
    const std::string here(self, static_cast<std::size_t>(length));
    path = here.substr(0, here.find_last_of('/') + 1) + kRenderExecutable;
  }
  ::execv(path.c_str(), argv);  // returns only on failure
  const int error = errno;
  std::fprintf(stderr,
               "lidarscope-cli render: cannot run %s (%s); it is built with the UI "
               "(LIDARSCOPE_BUILD_UI)\n",
               path.c_str(), std::strerror(error));
  return 1;
}

}  // namespace lidarscope::app
