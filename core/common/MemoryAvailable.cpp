#include "core/common/MemoryAvailable.h"

#include <sys/resource.h>

#include <algorithm>
#include <fstream>
#include <string>

namespace lidarscope::core {

namespace {

/// A "Name:   123 kB" line of a /proc file, in bytes.
std::optional<std::uint64_t> procKilobytes(const char* path, const std::string& name) {
  std::ifstream in(path);
  const std::string prefix = name + ":";
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, prefix.size(), prefix) == 0) {
      return std::stoull(line.substr(prefix.size())) * 1024;  // "   123 kB"
    }
  }
  return std::nullopt;
}

/// What is left under a limit on `resource` when `used` bytes are taken.
std::optional<std::uint64_t> headroom(int resource, std::optional<std::uint64_t> used) {
  rlimit limit{};
  if (getrlimit(resource, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY || !used) {
    return std::nullopt;
  }
  return limit.rlim_cur > *used ? limit.rlim_cur - *used : 0;
}

}  // namespace

std::optional<std::uint64_t> memoryAvailableBytes() {
  std::optional<std::uint64_t> available = procKilobytes("/proc/meminfo", "MemAvailable");
  for (const std::optional<std::uint64_t> limit :
       {headroom(RLIMIT_AS, procKilobytes("/proc/self/status", "VmSize")),
        headroom(RLIMIT_DATA, procKilobytes("/proc/self/status", "VmData"))}) {
    if (limit) {
      available = available ? std::min(*available, *limit) : *limit;
    }
  }
  return available;
}

}  // namespace lidarscope::core
