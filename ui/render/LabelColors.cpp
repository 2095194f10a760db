#include "ui/render/LabelColors.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/common/Error.h"
#include "ui/render/FilesBeside.h"

namespace lidarscope::ui {

LabelColors readLabelColors(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw core::IoError(path, "", "cannot be read");
  }
  LabelColors colors;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      continue;
    }
    std::istringstream fields(line);
    std::int64_t code = 0;
    std::string name;
    int rgb[3] = {-1, -1, -1};
    if (!(fields >> code >> name >> rgb[0] >> rgb[1] >> rgb[2]) ||
        std::any_of(rgb, rgb + 3, [](int c) { return c < 0 || c > 255; })) {
      throw core::IoError(path, "line " + std::to_string(number),
                          "expected code, name and red, green, blue in 0..255");
    }
    colors[code] = {static_cast<std::uint8_t>(rgb[0]), static_cast<std::uint8_t>(rgb[1]),
                    static_cast<std::uint8_t>(rgb[2])};
  }
  return colors;
}

std::optional<LabelColors> labelColorsBeside(const std::string& cloudPath) {
  for (const std::string& table : filesBeside(cloudPath, {"colors.tsv", "colours.tsv"})) {
    try {
      return readLabelColors(table);
    } catch (const std::exception&) {
      // Not a colour table: the next one, or the palette.
    }
  }
  return std::nullopt;
}

}  // namespace lidarscope::ui
