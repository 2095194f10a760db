#pragma once
// A small CSV table (header row, comma-separated, no quoting): the CLI's report tables as the
// plots read them. Errors name the source and the line.

#include <string>
#include <string_view>
#include <vector>

namespace lidarscope::ui {

class CsvTable {
 public:
  /// Parses `text`; `source` names it in errors. Throws core::IoError for an empty table or a row
  /// whose cell count differs from the header's.
  static CsvTable parse(std::string_view text, std::string source);
  /// Reads and parses a file (IoError when missing or unreadable).
  static CsvTable read(const std::string& path);

  const std::string& source() const { return m_source; }
  const std::vector<std::string>& header() const { return m_header; }
  std::size_t rows() const { return m_cells.size() / m_header.size(); }
  bool hasColumns(const std::vector<std::string>& names) const;
  /// The column's index; IoError naming the source when it is missing.
  std::size_t column(std::string_view name) const;
  const std::string& text(std::size_t row, std::size_t column) const {
    return m_cells[row * m_header.size() + column];
  }
  /// The cell as a number; IoError naming the source, line and column when it is not one.
  double number(std::size_t row, std::size_t column) const;
  bool isEmpty(std::size_t row, std::size_t column) const { return text(row, column).empty(); }

 private:
  std::string m_source;
  std::vector<std::string> m_header;
  std::vector<std::string> m_cells;  // row-major
};

}  // namespace lidarscope::ui
