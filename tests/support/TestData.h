#pragma once
// Where tests find data: tests/data (tiny fixtures, always present) and ../shared/data (real
// clouds; tests that need it skip with a clear message when it is absent).

#include <string>
#include <vector>

namespace lidarscope::test {

/// Absolute path of ../shared/data (override with LIDARSCOPE_SHARED_DATA), or "" if missing.
std::string sharedDataDir();
/// sharedDataDir() + "/" + relative, or "" when the file is absent.
std::string sharedFile(const std::string& relative);
/// The seven Oakland part3 blocks, in name order; empty if absent.
std::vector<std::string> oaklandBlocks();
/// tests/data/<relative>.
std::string fixture(const std::string& relative);
/// A file's bytes ("" contents when it cannot be read).
std::vector<unsigned char> readFileBytes(const std::string& path);
/// A fresh empty directory under the system temp dir, unique per call; removed with its contents
/// when the test process exits.
std::string makeTempDir();

}  // namespace lidarscope::test

/// Skips the current test unless `path` (from sharedFile) exists.
#define LIDARSCOPE_REQUIRE_SHARED(path)                                                       \
  do {                                                                                        \
    if ((path).empty()) {                                                                     \
      GTEST_SKIP() << "shared data missing: expected ../shared/data beside the project (set " \
                      "LIDARSCOPE_SHARED_DATA to its location)";                              \
    }                                                                                         \
  } while (false)
