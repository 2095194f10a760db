#include "core/classify/LabelMap.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

#include "core/common/Error.h"

namespace lidarscope::core {

namespace {
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) {
      cell.pop_back();
    }
    cells.push_back(cell);
  }
  return cells;
}

int classIndex(std::vector<std::string>& classes, const std::string& name) {
  if (name == "ignore") {
    return -1;
  }
  const auto found = std::find(classes.begin(), classes.end(), name);
  if (found != classes.end()) {
    return static_cast<int>(found - classes.begin());
  }
  classes.push_back(name);
  return static_cast<int>(classes.size() - 1);
}
}  // namespace

LabelMap LabelMap::read(const std::string& path, const std::string& classColumn) {
  std::ifstream in(path);
  if (!in) {
    throw IoError(path, "", "cannot open the label map");
  }
  std::string line;
  if (!std::getline(in, line)) {
    throw IoError(path, "line 1", "empty label map (expected a header such as code,name,class)");
  }
  const std::vector<std::string> header = splitCsv(line);
  std::size_t column = header.size() - 1;
  if (!classColumn.empty()) {
    const auto found = std::find(header.begin(), header.end(), classColumn);
    if (found == header.end()) {
      throw IoError(path, "line 1", "no column named '" + classColumn + "' in the header");
    }
    column = static_cast<std::size_t>(found - header.begin());
  }
  if (header.size() < 2 || column == 0) {
    throw IoError(path, "line 1", "the class column must come after the code column");
  }
  LabelMap map;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    const std::vector<std::string> cells = splitCsv(line);
    const std::string where = "line " + std::to_string(number);
    if (cells.size() <= column) {
      throw IoError(path, where,
                    "expected " + std::to_string(header.size()) + " columns, found " +
                        std::to_string(cells.size()));
    }
    std::int64_t code = 0;
    const auto [end, error] =
        std::from_chars(cells[0].data(), cells[0].data() + cells[0].size(), code);
    if (error != std::errc() || end != cells[0].data() + cells[0].size()) {
      throw IoError(path, where, "label code '" + cells[0] + "' is not an integer");
    }
    if (cells[column].empty()) {
      throw IoError(path, where, "empty class name");
    }
    if (!map.m_codes.emplace(code, classIndex(map.m_classes, cells[column])).second) {
      throw IoError(path, where, "code " + cells[0] + " listed twice");
    }
  }
  if (map.m_classes.empty()) {
    throw IoError(path, "", "the label map names no class other than 'ignore'");
  }
  map.putGeometricClassesFirst();
  return map;
}

void LabelMap::putGeometricClassesFirst() {
  std::vector<std::string> ordered;
  for (const char* name : {"scatter", "linear", "surface"}) {
    if (std::find(m_classes.begin(), m_classes.end(), name) != m_classes.end()) {
      ordered.emplace_back(name);
    }
  }
  for (const std::string& name : m_classes) {
    if (std::find(ordered.begin(), ordered.end(), name) == ordered.end()) {
      ordered.push_back(name);
    }
  }
  for (auto& [code, index] : m_codes) {
    if (index >= 0) {
      index = static_cast<int>(
          std::find(ordered.begin(), ordered.end(), m_classes[static_cast<std::size_t>(index)]) -
          ordered.begin());
    }
  }
  m_classes = std::move(ordered);
}

LabelMap LabelMap::fromPairs(const std::vector<std::pair<std::int64_t, std::string>>& pairs) {
  LabelMap map;
  for (const auto& [code, name] : pairs) {
    map.m_codes[code] = classIndex(map.m_classes, name);
  }
  map.putGeometricClassesFirst();
  return map;
}

std::optional<int> LabelMap::classOf(std::int64_t code) const {
  const auto found = m_codes.find(code);
  if (found == m_codes.end() || found->second < 0) {
    return std::nullopt;
  }
  return found->second;
}

}  // namespace lidarscope::core
