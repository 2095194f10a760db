// Without an X server VTK 9.1 aborts the process; the display check says why instead.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "ui/render/XDisplay.h"

namespace lidarscope::ui {
namespace {

/// Sets DISPLAY (or unsets it for nullptr) for the scope, restoring it after.
class DisplayOverride {
 public:
  explicit DisplayOverride(const char* value) {
    if (const char* old = std::getenv("DISPLAY"); old != nullptr) {
      m_saved = old;
      m_had = true;
    }
    if (value == nullptr) {
      unsetenv("DISPLAY");
    } else {
      setenv("DISPLAY", value, 1);
    }
  }
  ~DisplayOverride() {
    if (m_had) {
      setenv("DISPLAY", m_saved.c_str(), 1);
    } else {
      unsetenv("DISPLAY");
    }
  }
  DisplayOverride(const DisplayOverride&) = delete;
  DisplayOverride& operator=(const DisplayOverride&) = delete;

 private:
  std::string m_saved;
  bool m_had = false;
};

TEST(XDisplay, NamesAMissingOrUnreachableDisplayAndPassesAWorkingOne) {
  EXPECT_EQ(xDisplayProblem(), "") << "the render tests run under Xvfb";
  {
    const DisplayOverride none(nullptr);
    EXPECT_NE(xDisplayProblem().find("DISPLAY is unset"), std::string::npos) << xDisplayProblem();
  }
  {
    const DisplayOverride unreachable(":987");
    EXPECT_NE(xDisplayProblem().find("cannot open the X display ':987'"), std::string::npos)
        << xDisplayProblem();
  }
  EXPECT_EQ(xDisplayProblem(), "");
}

}  // namespace
}  // namespace lidarscope::ui
