#include "core/common/Resources.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace lidarscope::core {

namespace {

/// The installed layout's resources relative to the running executable, or "" when there are none.
std::string installedResources() {
  char self[4096];
  const ssize_t length = ::readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (length <= 0) {
    return {};
  }
  self[length] = '\0';
  const std::filesystem::path dir = std::filesystem::path(self).parent_path().parent_path() /
                                    "share" / "lidarscope" / "resources";
  std::error_code error;
  return std::filesystem::is_directory(dir, error) ? dir.string() : std::string();
}

}  // namespace

std::string resourceDir() {
  const char* override = std::getenv("LIDARSCOPE_RESOURCES");
  if (override != nullptr && *override != '\0') {
    return override;
  }
  static const std::string installed = installedResources();
  return installed.empty() ? std::string(LIDARSCOPE_RESOURCE_DIR) : installed;
}

std::string resourcePath(const std::string& relative) { return resourceDir() + "/" + relative; }

std::string samplePath(const std::string& relative) {
  return resourceDir() + "/../samples/" + relative;
}

}  // namespace lidarscope::core
