#include "tests/support/TestData.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <vector>

namespace lidarscope::test {

namespace fs = std::filesystem;

std::string sharedDataDir() {
  const char* override = std::getenv("LIDARSCOPE_SHARED_DATA");
  const fs::path dir =
      override != nullptr ? fs::path(override) : fs::path(LIDARSCOPE_SHARED_DATA_DIR);
  std::error_code error;
  return fs::is_directory(dir, error) ? dir.string() : std::string();
}

std::string sharedFile(const std::string& relative) {
  const std::string dir = sharedDataDir();
  if (dir.empty()) {
    return {};
  }
  const fs::path path = fs::path(dir) / relative;
  std::error_code error;
  return fs::exists(path, error) ? path.string() : std::string();
}

std::vector<std::string> oaklandBlocks() {
  std::vector<std::string> blocks;
  for (const char* suffix : {"aj", "ak", "al", "am", "an", "ao", "ap"}) {
    const std::string path =
        sharedFile(std::string("oakland/oakland_part3_") + suffix + ".xyz_label_conf");
    if (path.empty()) {
      return {};
    }
    blocks.push_back(path);
  }
  return blocks;
}

std::string fixture(const std::string& relative) {
  return (fs::path(LIDARSCOPE_TEST_DATA_DIR) / relative).string();
}

std::vector<unsigned char> readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

namespace {

/// The directories this process made, removed when it exits (LIDARSCOPE_KEEP_TEST_DIRS=1 keeps
/// them to look at a failure).
class TempDirs {
 public:
  ~TempDirs() {
    const char* keep = std::getenv("LIDARSCOPE_KEEP_TEST_DIRS");
    if (keep != nullptr && *keep != '\0' && *keep != '0') {
      return;
    }
    std::error_code ignored;
    for (const auto& dir : m_dirs) {
      fs::remove_all(dir, ignored);
    }
  }
  void add(const fs::path& dir) {
    const std::lock_guard<std::mutex> lock(m_mutex);
    m_dirs.push_back(dir);
  }

 private:
  std::mutex m_mutex;
  std::vector<fs::path> m_dirs;
};

TempDirs& tempDirs() {
  static TempDirs dirs;
  return dirs;
}

}  // namespace

std::string makeTempDir() {
  static std::atomic<int> counter{0};
  const fs::path dir =
      fs::temp_directory_path() / ("lidarscope-test-" + std::to_string(::getpid()) + "-" +
                                   std::to_string(counter.fetch_add(1)));
  fs::remove_all(dir);
  fs::create_directories(dir);
  tempDirs().add(dir);
  return dir.string();
}

}  // namespace lidarscope::test
