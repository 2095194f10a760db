// The core must build without Qt and VTK: no core file includes them, the library links neither.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

TEST(CoreIsolation, NoCoreFileIncludesQtOrVtk) {
  const std::regex forbidden(
      R"(^\s*#\s*include\s*[<"](Q[A-Za-z]+|vtk[A-Za-z0-9_]*|QVTK\w*|pcl/visualization)[^>"]*[>"])");
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(LIDARSCOPE_CORE_DIR)) {
    if (!entry.is_regular_file()) {
      continue;
    }
    const auto extension = entry.path().extension().string();
    if (extension != ".h" && extension != ".cpp" && extension != ".hpp") {
      continue;
    }
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
      ++lineNumber;
      EXPECT_FALSE(std::regex_search(line, forbidden))
          << entry.path().string() << ":" << lineNumber << " includes Qt or VTK: " << line;
    }
  }
  EXPECT_GT(files, 10U) << "the core sources were not found at " << LIDARSCOPE_CORE_DIR;
}

TEST(CoreIsolation, CoreLibraryLinksNeitherQtNorVtk) {
  std::ifstream in(LIDARSCOPE_CORE_LINKS);
  ASSERT_TRUE(in) << "missing " << LIDARSCOPE_CORE_LINKS;
  std::stringstream text;
  text << in.rdbuf();
  const std::string links = text.str();
  EXPECT_FALSE(links.empty());
  const std::regex forbidden(R"((Qt5|Qt6|VTK::|vtk|pcl_visualization|pcl_io))", std::regex::icase);
  EXPECT_FALSE(std::regex_search(links, forbidden)) << "core links: " << links;
}

}  // namespace
