#include "ui/render/FilesBeside.h"

#include <algorithm>
#include <filesystem>

namespace lidarscope::ui {

std::vector<std::string> filesBeside(const std::string& cloudPath,
                                     const std::vector<std::string>& endings) {
  namespace fs = std::filesystem;
  const fs::path folder =
      fs::path(cloudPath).parent_path().empty() ? fs::path(".") : fs::path(cloudPath).parent_path();
  std::vector<std::string> found;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    for (const std::string& ending : endings) {
      if (name.size() >= ending.size() &&
          name.compare(name.size() - ending.size(), ending.size(), ending) == 0) {
        found.push_back(entry.path().string());
        break;
      }
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace lidarscope::ui
