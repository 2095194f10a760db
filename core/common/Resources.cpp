#include "core/common/Resources.h"

#include <cstdlib>

namespace lidarscope::core {

std::string resourcePath(const std::string& relative) {
  const char* override = std::getenv("LIDARSCOPE_RESOURCES");
  return std::string(override != nullptr && *override != '\0' ? override : LIDARSCOPE_RESOURCE_DIR) + "/" + relative;
}

}  // namespace lidarscope::core
