#include "ui/render/XDisplay.h"

#include <X11/Xlib.h>  // last: its macros (None, Status, Bool) collide with other headers

#include <atomic>
#include <cstdlib>
#include <stdexcept>

namespace lidarscope::ui {

std::string xDisplayProblem() {
  const char* name = std::getenv("DISPLAY");
  if (name == nullptr || *name == '\0') {
    return "no X display: DISPLAY is unset (VTK draws through X; on a server run under xvfb-run -a)";
  }
  Display* display = XOpenDisplay(name);
  if (display == nullptr) {
    return "cannot open the X display '" + std::string(name) +
           "' (VTK draws through X; on a server run under xvfb-run -a)";
  }
  XCloseDisplay(display);
  return {};
}

void requireXDisplay() {
  static std::atomic<bool> opened{false};
  if (opened) {
    return;
  }
  const std::string problem = xDisplayProblem();
  if (!problem.empty()) {
    throw std::runtime_error(problem);
  }
  opened = true;
}

}  // namespace lidarscope::ui
