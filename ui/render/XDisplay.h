#pragma once
// Debian's VTK 9.1 draws through an X server only (so does the window's xcb platform), and both
// abort the whole process when there is none. Rendering checks first and says what to do.

#include <string>

namespace lidarscope::ui {

/// Empty when the X display ($DISPLAY) opens; otherwise why not, and what to do.
std::string xDisplayProblem();

/// Throws std::runtime_error with xDisplayProblem() when there is one. A display that opened
/// once is not asked again.
void requireXDisplay();

}  // namespace lidarscope::ui
