// PCD reader: ascii, binary and binary_compressed (LZF, field-major), per the PCL file format
// (pointclouds.org, "The PCD file format"). Trusts the header's POINTS: bytes after the last
// record (the KITTI frames carry padding) are ignored.

#include <charconv>
#include <cmath>
#include <optional>

#include "core/common/HugePages.h"
#include "core/io/Lzf.h"
#include "core/io/ReaderSupport.h"

namespace lidarscope::core::io::detail {

namespace {

enum class Destination { X, Y, Z, Skip, Field };

/// One scalar element of a record: where it is and where it goes.
struct PcdElement {
  std::string name;
  char type = 'F';
  unsigned size = 4;
  Destination destination = Destination::Field;
  std::size_t fieldIndex = 0;
  std::size_t rowOffset = 0;     // binary: offset inside the point record
  std::size_t columnOffset = 0;  // binary_compressed: offset of the column block per point
  std::size_t columnCount = 1;   // elements per point in this element's column
  std::size_t indexInColumn = 0;
};

struct PcdHeader {
  std::vector<PcdElement> elements;
  std::uint64_t width = 0;
  std::uint64_t height = 1;
  bool hasWidth = false;
  std::optional<std::uint64_t> points;
  std::string data;
  std::optional<Eigen::Vector3d> viewpoint;
  std::size_t dataOffset = 0;
  std::size_t dataLine = 0;
  std::size_t rowBytes = 0;
};

std::optional<ScalarType> pcdScalarType(char type, unsigned size) {
  switch (type) {
    case 'F':
      return size == 4   ? std::optional(ScalarType::Float32)
             : size == 8 ? std::optional(ScalarType::Float64)
                         : std::nullopt;
    case 'I':
      return size == 1   ? std::optional(ScalarType::Int8)
             : size == 2 ? std::optional(ScalarType::Int16)
             : size == 4 ? std::optional(ScalarType::Int32)
             : size == 8 ? std::optional(ScalarType::Int64)
                         : std::nullopt;
    case 'U':
      return size == 1   ? std::optional(ScalarType::UInt8)
             : size == 2 ? std::optional(ScalarType::UInt16)
             : size == 4 ? std::optional(ScalarType::UInt32)
             : size == 8 ? std::optional(ScalarType::UInt64)
                         : std::nullopt;
    default:
      return std::nullopt;
  }
}

std::uint64_t parseCount(const std::string& path, std::size_t line, std::string_view word,
                         const char* what) {
  std::uint64_t value = 0;
  const auto result = std::from_chars(word.data(), word.data() + word.size(), value);
  if (result.ec != std::errc() || result.ptr != word.data() + word.size()) {
    throw IoError(path, "line " + std::to_string(line),
                  std::string(what) + " value '" + std::string(word) + "' is not a whole number");
  }
  return value;
}

PcdHeader parseHeader(const MappedFile& file) {
  const std::string& path = file.path();
  const auto* text = reinterpret_cast<const char*>(file.data());
  const std::size_t size = file.size();
  PcdHeader header;
  std::vector<std::string> names;
  std::vector<unsigned> sizes;
  std::vector<char> types;
  std::vector<std::size_t> counts;
  std::size_t pos = 0;
  std::size_t lineNumber = 0;
  constexpr std::size_t kMaxHeaderBytes = 1 << 20;
  while (true) {
    if (pos >= size || pos > kMaxHeaderBytes) {
      throw IoError(path, "line " + std::to_string(lineNumber + 1),
                    "PCD header ends without a DATA line");
    }
    std::size_t end = pos;
    while (end < size && text[end] != '\n') {
      ++end;
    }
    ++lineNumber;
    const std::string_view line(text + pos, end - pos);
    pos = end < size ? end + 1 : end;
    for (char c : line) {
      const auto u = static_cast<unsigned char>(c);
      if (u < 9 || (u > 13 && u < 32) || u >= 127) {  // PCD headers are ASCII
        throw IoError(path, "line " + std::to_string(lineNumber),
                      "binary data where a PCD header line was expected (not a PCD file?)");
      }
    }
    const auto words = splitWords(line);
    if (words.empty() || words[0][0] == '#') {
      continue;
    }
    const std::string keyword(words[0]);
    const auto at = "line " + std::to_string(lineNumber);
    if (keyword == "VERSION") {
      continue;
    }
    if (keyword == "FIELDS" || keyword == "COLUMNS") {
      requireFieldLimit(path, at, words.size() - 1, "FIELDS");
      for (std::size_t i = 1; i < words.size(); ++i) {
        names.emplace_back(words[i]);
      }
    } else if (keyword == "SIZE") {
      for (std::size_t i = 1; i < words.size(); ++i) {
        const auto value = parseCount(path, lineNumber, words[i], "SIZE");
        if (value != 1 && value != 2 && value != 4 && value != 8) {
          throw IoError(path, at, "SIZE " + std::to_string(value) + " is not 1, 2, 4 or 8");
        }
        sizes.push_back(static_cast<unsigned>(value));
      }
    } else if (keyword == "TYPE") {
      for (std::size_t i = 1; i < words.size(); ++i) {
        if (words[i].size() != 1 ||
            std::string_view("FIU").find(words[i][0]) == std::string::npos) {
          throw IoError(path, at, "TYPE '" + std::string(words[i]) + "' is not F, I or U");
        }
        types.push_back(words[i][0]);
      }
    } else if (keyword == "COUNT") {
      for (std::size_t i = 1; i < words.size(); ++i) {
        const auto value = parseCount(path, lineNumber, words[i], "COUNT");
        if (value == 0 || value > 4096) {
          throw IoError(path, at, "COUNT " + std::to_string(value) + " is out of range 1..4096");
        }
        counts.push_back(static_cast<std::size_t>(value));
      }
    } else if (keyword == "WIDTH") {
      header.width = parseCount(path, lineNumber, words.size() > 1 ? words[1] : "", "WIDTH");
      header.hasWidth = true;
    } else if (keyword == "HEIGHT") {
      header.height = parseCount(path, lineNumber, words.size() > 1 ? words[1] : "", "HEIGHT");
    } else if (keyword == "POINTS") {
      header.points = parseCount(path, lineNumber, words.size() > 1 ? words[1] : "", "POINTS");
    } else if (keyword == "VIEWPOINT") {
      if (words.size() >= 4) {
        Eigen::Vector3d viewpoint;
        for (int i = 0; i < 3; ++i) {
          viewpoint[i] =
              std::strtod(std::string(words[static_cast<std::size_t>(i) + 1]).c_str(), nullptr);
        }
        header.viewpoint = viewpoint;
      }
    } else if (keyword == "DATA") {
      if (words.size() < 2) {
        throw IoError(path, at, "DATA line names no encoding");
      }
      header.data = std::string(words[1]);
      header.dataOffset = pos;
      header.dataLine = lineNumber;
      break;
    } else {
      throw IoError(path, at, "unknown PCD header keyword '" + keyword + "' (not a PCD file?)");
    }
  }
  const auto at = "line " + std::to_string(header.dataLine);
  if (header.data != "ascii" && header.data != "binary" && header.data != "binary_compressed") {
    throw IoError(path, at, "DATA '" + header.data + "' is not ascii, binary or binary_compressed");
  }
  if (names.empty()) {
    throw IoError(path, at, "header has no FIELDS line");
  }
  if (counts.empty()) {
    counts.assign(names.size(), 1);
  }
  if (sizes.size() != names.size() || types.size() != names.size() ||
      counts.size() != names.size()) {
    throw IoError(path, at,
                  "header lists " + std::to_string(names.size()) + " FIELDS but " +
                      std::to_string(sizes.size()) + " SIZE, " + std::to_string(types.size()) +
                      " TYPE and " + std::to_string(counts.size()) + " COUNT entries");
  }
  std::uint64_t declared = 0;
  if (__builtin_mul_overflow(header.width, header.height, &declared)) {
    throw IoError(path, at,
                  "WIDTH x HEIGHT = " + std::to_string(header.width) + " x " +
                      std::to_string(header.height) + " does not fit 64 bits");
  }
  if (!header.points) {
    header.points = declared;
  } else if (header.hasWidth && *header.points != declared) {
    throw IoError(path, at,
                  "header POINTS " + std::to_string(*header.points) +
                      " disagrees with WIDTH x HEIGHT = " + std::to_string(declared));
  }
  std::size_t rowOffset = 0;
  std::size_t columnOffset = 0;
  for (std::size_t column = 0; column < names.size(); ++column) {
    for (std::size_t e = 0; e < counts[column]; ++e) {
      PcdElement element;
      element.name = counts[column] == 1 ? names[column] : names[column] + "_" + std::to_string(e);
      element.type = types[column];
      element.size = sizes[column];
      element.rowOffset = rowOffset;
      element.columnOffset = columnOffset;
      element.columnCount = counts[column];
      element.indexInColumn = e;
      rowOffset += element.size;
      header.elements.push_back(std::move(element));
    }
    columnOffset += sizes[column] * counts[column];
  }
  header.rowBytes = rowOffset;
  return header;
}

/// Decides where each element goes and creates the cloud's fields.
void bindElements(const std::string& path, PcdHeader& header, PointCloud& cloud) {
  bool seen[3] = {false, false, false};
  for (auto& element : header.elements) {
    const auto at = "line " + std::to_string(header.dataLine);
    if (element.name == "x" || element.name == "y" || element.name == "z") {
      const int axis = element.name[0] - 'x';
      if (element.type != 'F' || seen[axis]) {
        throw IoError(path, at,
                      "field '" + element.name + "' must appear once, as TYPE F (4 or 8 bytes)");
      }
      seen[axis] = true;
      element.destination = static_cast<Destination>(axis);
      continue;
    }
    if (element.name == "_") {
      element.destination = Destination::Skip;
      continue;
    }
    auto type = pcdScalarType(element.type, element.size);
    if (!type) {
      throw IoError(path, at,
                    "field '" + element.name + "' has TYPE " + element.type + " with SIZE " +
                        std::to_string(element.size) + ", which PCD does not define");
    }
    std::string name = element.name;
    if ((name == "rgb" || name == "rgba") && element.size == 4) {
      // PCL packs colour as 0xAARRGGBB in a 4-byte float or unsigned: keep the bits.
      name = "rgb";
      type = ScalarType::UInt32;
    }
    if (cloud.findField(name) != nullptr) {
      throw IoError(path, at, "field '" + name + "' appears twice");
    }
    cloud.addField(name, *type);
    element.destination = Destination::Field;
    element.fieldIndex = cloud.fields().size() - 1;
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (!seen[axis]) {
      throw IoError(path, "line " + std::to_string(header.dataLine),
                    std::string("missing field '") + char('x' + axis) + "'");
    }
  }
}

/// Copies element values from binary records; offsetOf(i) gives element's byte for point i.
template <typename OffsetOf>
void copyBinary(const unsigned char* base, const PcdHeader& header, PointCloud& cloud,
                std::size_t count, OffsetOf offsetOf, const ReadOptions& options,
                TaskContext& task) {
  std::vector<double> world;
  resizeHuge(world, 3 * count);
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const auto& element = header.elements[e];
    if (element.destination == Destination::Skip) {
      continue;
    }
    if (element.destination == Destination::Field) {
      PointField& field = cloud.fields()[element.fieldIndex];
      std::byte* out = field.bytes();
      for (std::size_t i = 0; i < count; ++i) {
        std::memcpy(out + i * element.size, base + offsetOf(element, i), element.size);
      }
      continue;
    }
    const auto axis = static_cast<std::size_t>(element.destination);
    for (std::size_t i = 0; i < count; ++i) {
      const unsigned char* at = base + offsetOf(element, i);
      world[3 * i + axis] =
          element.size == 4 ? static_cast<double>(loadLittle<float>(at)) : loadLittle<double>(at);
    }
    task.checkCancelled();
  }
  if (count > 0) {
    cloud.setOrigin(originFor(options, {world[0], world[1], world[2]}));
  }
  for (std::size_t i = 0; i < count; ++i) {
    cloud.setWorldPoint(i, {world[3 * i], world[3 * i + 1], world[3 * i + 2]});
  }
}

void readAscii(const MappedFile& file, const PcdHeader& header, PointCloud& cloud,
               std::size_t count, const ReadOptions& options, TaskContext& task) {
  const std::string& path = file.path();
  const auto* text = reinterpret_cast<const char*>(file.data());
  std::size_t pos = header.dataOffset;
  std::size_t lineNumber = header.dataLine;
  std::size_t point = 0;
  Eigen::Vector3d world;
  std::vector<double> values(header.elements.size());
  while (pos < file.size()) {
    std::size_t end = pos;
    while (end < file.size() && text[end] != '\n') {
      ++end;
    }
    ++lineNumber;
    const std::string_view line(text + pos, end - pos);
    pos = end + 1;
    const auto words = splitWords(line);
    if (words.empty()) {
      continue;
    }
    const auto at = "line " + std::to_string(lineNumber);
    if (point == count) {
      throw IoError(path, at, "more data lines than the header's POINTS " + std::to_string(count));
    }
    if (point == cloud.size()) {
      cloud.resize(point + 1);  // cannot happen for well-formed lines; kept as a guard
    }
    if (words.size() != header.elements.size()) {
      throw IoError(path, at,
                    std::to_string(words.size()) + " values, expected " +
                        std::to_string(header.elements.size()));
    }
    for (std::size_t e = 0; e < words.size(); ++e) {
      const auto word = words[e];
      double value = 0;
      auto result = std::from_chars(word.data(), word.data() + word.size(), value);
      if (result.ec != std::errc() || result.ptr != word.data() + word.size()) {
        throw IoError(path, at + ", column " + std::to_string(e + 1),
                      "'" + std::string(word) + "' is not a number");
      }
      values[e] = value;
    }
    for (std::size_t e = 0; e < words.size(); ++e) {
      const auto& element = header.elements[e];
      if (element.destination == Destination::Field) {
        cloud.fields()[element.fieldIndex].setFromDouble(point, values[e]);
      } else if (element.destination != Destination::Skip) {
        world[static_cast<int>(element.destination)] = values[e];
      }
    }
    if (point == 0) {
      cloud.setOrigin(originFor(options, world));
    }
    cloud.setWorldPoint(point, world);
    ++point;
    recordProgress(task, point, count, "read");
  }
  if (point < count) {
    throw IoError(path, "line " + std::to_string(lineNumber),
                  "truncated: header declares " + std::to_string(count) + " points, found " +
                      std::to_string(point));
  }
}

}  // namespace

PointCloud readPcd(const MappedFile& file, const ReadOptions& options, ReadReport& /*report*/,
                   TaskContext& task) {
  const std::string& path = file.path();
  if (file.size() == 0) {
    throw IoError(path, "", "empty file");
  }
  PcdHeader header = parseHeader(file);
  PointCloud cloud;
  bindElements(path, header, cloud);
  const std::uint64_t points = *header.points;
  const std::uint64_t available = file.size() - header.dataOffset;
  if (header.data == "ascii") {
    // An ascii point needs at least two bytes per element: a larger claim cannot be met, so
    // allocate only what the file could hold and let parsing report the shortfall.
    const std::uint64_t possible = available / (2 * header.elements.size()) + 1;
    requireMemoryForPoints(path, cloud, std::min(points, possible));
    cloud.resize(std::min(points, possible));
    readAscii(file, header, cloud, points, options, task);
  } else if (header.data == "binary") {
    requireRecordsFit(path, points, header.rowBytes, available, header.dataOffset, "the header");
    requireMemoryForPoints(path, cloud, points);
    cloud.resize(points);
    const auto rowBytes = header.rowBytes;
    copyBinary(
        file.data() + header.dataOffset, header, cloud, points,
        [rowBytes](const PcdElement& element, std::size_t i) {
          return i * rowBytes + element.rowOffset;
        },
        options, task);
  } else {
    const auto at = "byte " + std::to_string(header.dataOffset);
    if (available < 8) {
      throw IoError(path, at, "truncated: binary_compressed data has no size words");
    }
    const auto compressedSize = loadLittle<std::uint32_t>(file.data() + header.dataOffset);
    const auto uncompressedSize = loadLittle<std::uint32_t>(file.data() + header.dataOffset + 4);
    if (uncompressedSize != points * header.rowBytes) {
      throw IoError(path, at,
                    "binary_compressed data unpacks to " + std::to_string(uncompressedSize) +
                        " bytes, but POINTS x record size is " +
                        std::to_string(points * header.rowBytes));
    }
    if (compressedSize > available - 8) {
      throw IoError(path, at,
                    "truncated: compressed block of " + std::to_string(compressedSize) +
                        " bytes, only " + std::to_string(available - 8) + " present");
    }
    // Checked before allocating: LZF cannot unpack more than 88 bytes per byte.
    if (uncompressedSize > kLzfMaxExpansion * std::uint64_t{compressedSize}) {
      throw IoError(path, at,
                    "binary_compressed block of " + std::to_string(compressedSize) +
                        " bytes claims to unpack to " + std::to_string(uncompressedSize) +
                        ", more than LZF's 88-fold expansion allows");
    }
    requireMemoryForPoints(path, cloud, points);
    std::vector<unsigned char> unpacked(uncompressedSize);
    if (!lzfDecompress(file.data() + header.dataOffset + 8, compressedSize, unpacked.data(),
                       unpacked.size())) {
      throw IoError(path, at, "corrupt binary_compressed (LZF) data");
    }
    cloud.resize(points);
    copyBinary(
        unpacked.data(), header, cloud, points,
        [points](const PcdElement& element, std::size_t i) {
          return points * element.columnOffset +
                 (i * element.columnCount + element.indexInColumn) * element.size;
        },
        options, task);
  }
  if (header.viewpoint) {
    cloud.sensorOrigin = header.viewpoint;
  }
  return cloud;
}

}  // namespace lidarscope::core::io::detail
