#include "ui/plots/CsvTable.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/common/Error.h"

namespace lidarscope::ui {

namespace {
std::vector<std::string> splitRow(std::string_view line) {
  std::vector<std::string> cells;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    cells.emplace_back(line.substr(
        begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin));
    if (comma == std::string_view::npos) {
      return cells;
    }
    begin = comma + 1;
  }
}
}  // namespace

CsvTable CsvTable::parse(std::string_view text, std::string source) {
  CsvTable table;
  table.m_source = std::move(source);
  std::size_t lineNumber = 0;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) {
      end = text.size();
    }
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') {
      line.remove_suffix(1);
    }
    if (line.empty()) {
      continue;
    }
    std::vector<std::string> cells = splitRow(line);
    if (table.m_header.empty()) {
      table.m_header = std::move(cells);
      continue;
    }
    if (cells.size() != table.m_header.size()) {
      throw core::IoError(table.m_source, "line " + std::to_string(lineNumber),
                          std::to_string(cells.size()) + " cells where the header has " +
                              std::to_string(table.m_header.size()));
    }
    for (auto& cell : cells) {
      table.m_cells.push_back(std::move(cell));
    }
  }
  if (table.m_header.empty()) {
    throw core::IoError(table.m_source, "", "empty table (no header row)");
  }
  return table;
}

CsvTable CsvTable::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw core::IoError(path, "", "cannot be opened");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

bool CsvTable::hasColumns(const std::vector<std::string>& names) const {
  return std::all_of(names.begin(), names.end(), [&](const std::string& name) {
    return std::find(m_header.begin(), m_header.end(), name) != m_header.end();
  });
}

std::size_t CsvTable::column(std::string_view name) const {
  const auto it = std::find(m_header.begin(), m_header.end(), name);
  if (it == m_header.end()) {
    throw core::IoError(m_source, "header", "no column '" + std::string(name) + "'");
  }
  return static_cast<std::size_t>(it - m_header.begin());
}

double CsvTable::number(std::size_t row, std::size_t column) const {
  const std::string& cell = text(row, column);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE ||
      !std::isfinite(value)) {
    // +2: the header is line 1 (blank lines are not counted here).
    throw core::IoError(m_source,
                        "row " + std::to_string(row + 2) + ", column '" + m_header[column] + "'",
                        "'" + cell + "' is not a number");
  }
  return value;
}

}  // namespace lidarscope::ui
