// Text clouds (.xyz .txt .asc .csv .pts .xyz_label_conf): one point per line, values separated by
// spaces, tabs, commas or semicolons; lines starting with '#' are comments.
//
// Column names come from, in order: ReadOptions::columns; our own "# lidarscope columns:" comment
// (written by TextWriter, with types); a first line of names ("x y z intensity"); the extension
// (.xyz_label_conf: x,y,z,label,confidence); else x,y,z then intensity (4 columns) or column_N.

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <type_traits>

#include "core/io/ReaderSupport.h"

namespace lidarscope::core::io::detail {

namespace {

constexpr std::string_view kTypedHeader = "lidarscope columns:";

struct TextColumn {
  std::string name;
  std::optional<ScalarType> type;  // from our typed header; else chosen by name
};

/// The word as a number, as strtod reads it: a leading '+' allowed, values too small for the type
/// underflow to zero or a subnormal and too large ones become infinite (then dropped as
/// non-finite coordinates), where from_chars refuses all three.
template <typename T>
bool parseNumber(std::string_view word, T& value) {
  const char* begin = word.data();
  const char* end = begin + word.size();
  if (begin != end && *begin == '+' && begin + 1 != end && begin[1] != '-' && begin[1] != '+') {
    ++begin;
  }
  const auto result = std::from_chars(begin, end, value);
  if (result.ptr != end) {
    return false;
  }
  if (result.ec == std::errc::result_out_of_range) {
    const std::string copy(begin, end);
    value = std::is_same_v<T, float> ? static_cast<T>(std::strtof(copy.c_str(), nullptr))
                                     : static_cast<T>(std::strtod(copy.c_str(), nullptr));
    return true;
  }
  return result.ec == std::errc();
}

bool isNumber(std::string_view word) {
  double value = 0;
  return parseNumber(word, value);
}

ScalarType defaultTypeFor(const std::string& name) {
  static const char* kIntegerNames[] = {"label",     "class", "classification", "ring",
                                        "component", "id",    "segment"};
  for (const char* integer : kIntegerNames) {
    if (name == integer) {
      return ScalarType::Int32;
    }
  }
  if (name == "time" || name == "gps_time" || name == "timestamp") {
    return ScalarType::Float64;
  }
  return ScalarType::Float32;
}

bool endsWith(const std::string& text, std::string_view suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string lowered(std::string_view word) {
  std::string text(word);
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

}  // namespace

PointCloud readText(const MappedFile& file, const ReadOptions& options, ReadReport& report,
                    TaskContext& task) {
  const std::string& path = file.path();
  if (file.size() == 0) {
    throw IoError(path, "", "empty file");
  }
  const auto* text = reinterpret_cast<const char*>(file.data());
  const std::size_t size = file.size();
  const std::size_t probe = std::min<std::size_t>(size, 1 << 16);
  if (const void* nul = std::memchr(text, 0, probe)) {
    throw IoError(path, "byte " + std::to_string(static_cast<const char*>(nul) - text),
                  "binary data (a NUL byte) in a text cloud file: not a text point cloud");
  }

  std::vector<TextColumn> columns;
  for (const auto& name : options.columns) {
    columns.push_back({name, std::nullopt});
  }
  bool namesFromFile = false;
  std::string namesLine;  // "line N ...: names" when a first line named the columns

  // Pass over leading comments and the first data line to settle the columns (after a UTF-8
  // byte order mark, which editors on Windows put first).
  std::size_t pos = size >= 3 && std::memcmp(text, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;
  std::size_t lineNumber = 0;
  std::size_t firstDataPos = size;
  std::size_t firstDataLine = 0;
  // Lines end at '\n' (a '\r' before it is blank space), or at '\r' in files with carriage
  // returns and no line feed in their first 64 KB (classic Mac OS text), which would otherwise
  // read as one point with thousands of columns.
  const char terminator =
      std::memchr(text, '\n', probe) == nullptr && std::memchr(text, '\r', probe) != nullptr ? '\r'
                                                                                             : '\n';
  while (pos < size) {
    std::size_t end = pos;
    while (end < size && text[end] != terminator) {
      ++end;
    }
    ++lineNumber;
    std::string_view line(text + pos, end - pos);
    const std::size_t lineStart = pos;
    pos = end + 1;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) {
      continue;
    }
    line.remove_prefix(first);
    if (line[0] == '#') {
      const auto tag = line.find(kTypedHeader);
      if (tag != std::string_view::npos && columns.empty()) {
        for (auto word : splitWords(line.substr(tag + kTypedHeader.size()))) {
          const auto colon = word.rfind(':');
          TextColumn column{std::string(word.substr(0, colon)), std::nullopt};
          if (colon != std::string_view::npos) {
            column.type = scalarFromName(word.substr(colon + 1));
          }
          columns.push_back(std::move(column));
        }
        namesFromFile = true;
      }
      continue;
    }
    const auto words = splitWords(line, true);
    if (words.empty()) {
      continue;  // only separators (",,;") count as a blank line
    }
    if (columns.empty()) {
      requireFieldLimit(path, "line " + std::to_string(lineNumber), words.size(), "columns");
    }
    if (!isNumber(words[0])) {
      if (!columns.empty() || namesFromFile) {
        throw IoError(path, "line " + std::to_string(lineNumber) + ", column 1",
                      "'" + std::string(words[0]) + "' is not a number");
      }
      std::string names;
      for (auto word : words) {
        std::string name(word);
        const std::string lower = lowered(word);
        if (lower == "x" || lower == "y" || lower == "z") {
          name = lower;
        }
        names += (names.empty() ? "" : " ") + name;
        columns.push_back({name, std::nullopt});
      }
      report.notes.push_back("line " + std::to_string(lineNumber) + " taken as column names (" +
                             names + "); --columns names them otherwise");
      namesLine = "line " + std::to_string(lineNumber) + " was taken as column names: " + names;
      namesFromFile = true;
      continue;
    }
    firstDataPos = lineStart;
    firstDataLine = lineNumber - 1;
    if (columns.empty()) {
      std::string lower = lowered(path);
      if (endsWith(lower, ".xyz_label_conf")) {
        for (const char* name : {"x", "y", "z", "label", "confidence"}) {
          columns.push_back({name, std::nullopt});
        }
      } else {
        for (std::size_t c = 0; c < words.size(); ++c) {
          std::string name =
              c < 3 ? std::string(1, char('x' + c))
                    : (words.size() == 4 ? "intensity" : "column_" + std::to_string(c));
          columns.push_back({name, std::nullopt});
        }
      }
    }
    break;
  }
  if (firstDataPos == size) {
    throw IoError(path, "", "the file holds no points (only comments or blank lines)");
  }

  // Bind columns: positions, skipped columns and fields.
  PointCloud cloud;
  constexpr int kSkip = -1;
  constexpr int kField = 3;
  std::vector<int> roles;
  std::vector<std::size_t> fieldOf(columns.size(), 0);
  bool hasAxis[3] = {false, false, false};
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const std::string& name = columns[c].name;
    if (name == "x" || name == "y" || name == "z") {
      const int axis = name[0] - 'x';
      if (hasAxis[axis]) {
        throw IoError(path, "", "column '" + name + "' is given twice");
      }
      hasAxis[axis] = true;
      roles.push_back(axis);
    } else if (name == "_" || name == "skip" || name.empty()) {
      roles.push_back(kSkip);
    } else {
      if (cloud.findField(name) != nullptr) {
        throw IoError(path, "", "column '" + name + "' is given twice");
      }
      cloud.addField(name, columns[c].type.value_or(defaultTypeFor(name)));
      fieldOf[c] = cloud.fields().size() - 1;
      roles.push_back(kField);
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (!hasAxis[axis]) {
      throw IoError(path, "",
                    std::string("no '") + char('x' + axis) + "' column (" +
                        (namesLine.empty() ? "" : namesLine + "; ") +
                        "name the columns with --columns x,y,z,...)");
    }
  }

  // Parse the data lines.
  const std::size_t firstLineBytes = std::max<std::size_t>(
      1, std::string_view(text + firstDataPos, size - firstDataPos).find(terminator));
  cloud.reserve(std::min<std::size_t>((size - firstDataPos) / firstLineBytes + 16, 1 << 26));
  pos = firstDataPos;
  lineNumber = firstDataLine;
  std::size_t point = 0;
  std::vector<std::string_view> words;
  words.reserve(columns.size() + 1);
  Eigen::Vector3d world;
  const std::size_t expected = columns.size();
  while (pos < size) {
    std::size_t end = pos;
    const void* newline = std::memchr(text + pos, terminator, size - pos);
    end = newline != nullptr ? static_cast<std::size_t>(static_cast<const char*>(newline) - text)
                             : size;
    ++lineNumber;
    std::string_view line(text + pos, end - pos);
    pos = end + 1;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '#') {
      continue;
    }
    words.clear();
    {
      std::size_t i = first;
      while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' ||
                                   line[i] == ',' || line[i] == ';')) {
          ++i;
        }
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' &&
               line[i] != ',' && line[i] != ';') {
          ++i;
        }
        if (i > start) {
          words.push_back(line.substr(start, i - start));
        }
      }
    }
    if (words.empty()) {
      continue;  // a line of separators only
    }
    if (words.size() != expected) {
      throw IoError(path, "line " + std::to_string(lineNumber),
                    std::to_string(words.size()) + " values, expected " + std::to_string(expected));
    }
    cloud.resize(point + 1);
    for (std::size_t c = 0; c < expected; ++c) {
      const int role = roles[c];
      if (role == kSkip) {
        continue;
      }
      const auto word = words[c];
      bool ok = false;
      if (role == kField && cloud.fields()[fieldOf[c]].type() == ScalarType::Float32) {
        float value = 0;
        ok = parseNumber(word, value);
        if (ok) {
          cloud.fields()[fieldOf[c]].data<float>()[point] = value;
        }
      } else {
        double value = 0;
        ok = parseNumber(word, value);
        if (ok && role == kField) {
          cloud.fields()[fieldOf[c]].setFromDouble(point, value);
        } else if (ok) {
          world[role] = value;
        }
      }
      if (!ok) {
        throw IoError(path,
                      "line " + std::to_string(lineNumber) + ", column " + std::to_string(c + 1),
                      "'" + std::string(word) + "' is not a number");
      }
    }
    if (point == 0) {
      cloud.setOrigin(originFor(options, world));
    }
    cloud.setWorldPoint(point, world);
    ++point;
    if ((point & 0xFFFF) == 0) {
      task.checkCancelled();
      task.reportProgress(static_cast<double>(pos) / static_cast<double>(size), "read");
    }
  }
  return cloud;
}

}  // namespace lidarscope::core::io::detail
