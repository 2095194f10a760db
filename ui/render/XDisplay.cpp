#include "ui/render/XDisplay.h"

#include <X11/Xlib.h>  // last: its macros (None, Status, Bool) collide with other headers

#include <atomic>
#include <cstdlib>
#include <stdexcept>

namespace lidarscope::ui {

namespace {

/// Opens $DISPLAY, or says why not (and what to do) in `problem`.
Display* openDisplay(std::string& problem) {
  const char* name = std::getenv("DISPLAY");
  if (name == nullptr || *name == '\0') {
    problem =
        "no X display: DISPLAY is unset (VTK draws through X; on a server run under xvfb-run -a)";
    return nullptr;
  }
  Display* display = XOpenDisplay(name);
  if (display == nullptr) {
    problem = "cannot open the X display '" + std::string(name) +
              "' (VTK draws through X; on a server run under xvfb-run -a)";
  }
  return display;
}

}  // namespace

std::string xDisplayProblem() {
  std::string problem;
  if (Display* display = openDisplay(problem); display != nullptr) {
    XCloseDisplay(display);
  }
  return problem;
}

void requireXDisplay() {
  static std::atomic<bool> opened{false};
  if (opened) {
    return;
  }
  std::string problem;
  if (openDisplay(problem) == nullptr) {
    throw std::runtime_error(problem);
  }
  // The connection stays open for the process: an X server (xvfb-run's, by default) resets when
  // its last client leaves, and the reset drops a client that connected meanwhile, so closing it
  // here with VTK connecting right after made VTK abort now and then ("bad X server connection").
  opened = true;
}

}  // namespace lidarscope::ui
