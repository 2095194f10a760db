// PLY reader: ascii, binary_little_endian and binary_big_endian (Paul Bourke's PLY format).
// Reads the "vertex" element; other elements are skipped. red/green/blue(/alpha) become one
// packed "rgb" field (0xAARRGGBB), as PCD stores colour.

#include <algorithm>
#include <charconv>
#include <optional>

#include "core/io/ReaderSupport.h"

namespace lidarscope::core::io::detail {

namespace {

enum class PlyEncoding { Ascii, LittleEndian, BigEndian };

struct PlyProperty {
  std::string name;
  ScalarType type = ScalarType::Float32;
  bool isList = false;
  ScalarType listCountType = ScalarType::UInt8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  std::size_t line = 0;
};

std::optional<ScalarType> plyType(std::string_view name) {
  static const std::pair<std::string_view, ScalarType> kTypes[] = {
      {"char", ScalarType::Int8},      {"int8", ScalarType::Int8},
      {"uchar", ScalarType::UInt8},    {"uint8", ScalarType::UInt8},
      {"short", ScalarType::Int16},    {"int16", ScalarType::Int16},
      {"ushort", ScalarType::UInt16},  {"uint16", ScalarType::UInt16},
      {"int", ScalarType::Int32},      {"int32", ScalarType::Int32},
      {"uint", ScalarType::UInt32},    {"uint32", ScalarType::UInt32},
      {"float", ScalarType::Float32},  {"float32", ScalarType::Float32},
      {"double", ScalarType::Float64}, {"float64", ScalarType::Float64},
  };
  for (const auto& [candidate, type] : kTypes) {
    if (candidate == name) {
      return type;
    }
  }
  return std::nullopt;
}

/// Reads one binary scalar as double, swapping bytes for big-endian files.
double loadScalar(const unsigned char* at, ScalarType type, bool bigEndian) {
  unsigned char bytes[8];
  const std::size_t size = scalarSize(type);
  for (std::size_t i = 0; i < size; ++i) {
    bytes[i] = bigEndian ? at[size - 1 - i] : at[i];
  }
  return visitScalarType(type, [&](auto tag) {
    using T = decltype(tag);
    return static_cast<double>(loadLittle<T>(bytes));
  });
}

struct Cursor {
  const MappedFile& file;
  std::size_t pos;
  std::size_t line;
};

/// Reads the next non-empty ascii line's words; throws at end of file.
std::vector<std::string_view> nextWords(Cursor& cursor, const char* what) {
  const auto* text = reinterpret_cast<const char*>(cursor.file.data());
  while (cursor.pos < cursor.file.size()) {
    std::size_t end = cursor.pos;
    while (end < cursor.file.size() && text[end] != '\n') {
      ++end;
    }
    ++cursor.line;
    auto words = splitWords(std::string_view(text + cursor.pos, end - cursor.pos));
    cursor.pos = end + 1;
    if (!words.empty()) {
      return words;
    }
  }
  throw IoError(cursor.file.path(), "line " + std::to_string(cursor.line),
                std::string("truncated: file ends inside ") + what);
}

void skipBinaryElement(Cursor& cursor, const PlyElement& element, bool bigEndian) {
  const std::string& path = cursor.file.path();
  bool fixed = true;
  std::size_t recordBytes = 0;
  for (const auto& property : element.properties) {
    fixed = fixed && !property.isList;
    recordBytes += scalarSize(property.type);
  }
  if (fixed) {
    requireRecordsFit(path, element.count, recordBytes, cursor.file.size() - cursor.pos, cursor.pos,
                      ("element '" + element.name + "'").c_str());
    cursor.pos += element.count * recordBytes;
    return;
  }
  const std::size_t size = cursor.file.size();
  for (std::uint64_t r = 0; r < element.count; ++r) {
    for (const auto& property : element.properties) {
      // Positions reported are where the record or list starts, always inside the file.
      const std::size_t start = cursor.pos;
      std::uint64_t items = 1;
      if (property.isList) {
        if (scalarSize(property.listCountType) > size - cursor.pos) {
          throw IoError(path, "byte " + std::to_string(start),
                        "truncated inside element '" + element.name + "' record " +
                            std::to_string(r) + " (the file ends at byte " + std::to_string(size) +
                            ")");
        }
        items = static_cast<std::uint64_t>(
            loadScalar(cursor.file.data() + cursor.pos, property.listCountType, bigEndian));
        cursor.pos += scalarSize(property.listCountType);
      }
      const std::uint64_t bytes = items * scalarSize(property.type);  // items < 2^32: no overflow
      if (bytes > size - cursor.pos) {
        throw IoError(path, "byte " + std::to_string(start),
                      "element '" + element.name + "' record " + std::to_string(r) +
                          (property.isList ? " lists " + std::to_string(items) + " items, which run"
                                           : " runs") +
                          " past the file's end at byte " + std::to_string(size));
      }
      cursor.pos += static_cast<std::size_t>(bytes);
    }
  }
}

}  // namespace

PointCloud readPly(const MappedFile& file, const ReadOptions& options, ReadReport& report,
                   TaskContext& task) {
  const std::string& path = file.path();
  if (file.size() == 0) {
    throw IoError(path, "", "empty file");
  }
  if (file.size() < 4 || std::memcmp(file.data(), "ply", 3) != 0) {
    throw IoError(path, "byte 0", "does not start with 'ply' (not a PLY file)");
  }
  Cursor cursor{file, 0, 0};
  std::optional<PlyEncoding> encoding;
  std::vector<PlyElement> elements;
  const auto* text = reinterpret_cast<const char*>(file.data());
  while (true) {
    if (cursor.pos >= file.size() || cursor.pos > (1U << 20)) {
      throw IoError(path, "line " + std::to_string(cursor.line), "PLY header has no end_header");
    }
    std::size_t end = cursor.pos;
    while (end < file.size() && text[end] != '\n') {
      ++end;
    }
    ++cursor.line;
    const auto words = splitWords(std::string_view(text + cursor.pos, end - cursor.pos));
    cursor.pos = std::min(end + 1, file.size());  // a header without its last newline ends here
    const auto at = "line " + std::to_string(cursor.line);
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info" || words[0] == "ply") {
      continue;
    }
    if (words[0] == "end_header") {
      break;
    }
    if (words[0] == "format" && words.size() >= 2) {
      if (words[1] == "ascii") {
        encoding = PlyEncoding::Ascii;
      } else if (words[1] == "binary_little_endian") {
        encoding = PlyEncoding::LittleEndian;
      } else if (words[1] == "binary_big_endian") {
        encoding = PlyEncoding::BigEndian;
      } else {
        throw IoError(path, at, "unknown PLY format '" + std::string(words[1]) + "'");
      }
    } else if (words[0] == "element" && words.size() == 3) {
      PlyElement element;
      element.name = std::string(words[1]);
      element.line = cursor.line;
      const auto result =
          std::from_chars(words[2].data(), words[2].data() + words[2].size(), element.count);
      if (result.ec != std::errc() || result.ptr != words[2].data() + words[2].size()) {
        throw IoError(path, at, "element count '" + std::string(words[2]) + "' is not a number");
      }
      elements.push_back(std::move(element));
    } else if (words[0] == "property" && !elements.empty()) {
      PlyProperty property;
      if (words.size() == 5 && words[1] == "list") {
        const auto countType = plyType(words[2]);
        const auto itemType = plyType(words[3]);
        if (!countType || !itemType) {
          throw IoError(path, at, "unknown list property types");
        }
        property.isList = true;
        property.listCountType = *countType;
        property.type = *itemType;
        property.name = std::string(words[4]);
      } else if (words.size() == 3) {
        const auto type = plyType(words[1]);
        if (!type) {
          throw IoError(path, at, "unknown property type '" + std::string(words[1]) + "'");
        }
        property.type = *type;
        property.name = std::string(words[2]);
      } else {
        throw IoError(path, at, "malformed property line");
      }
      elements.back().properties.push_back(std::move(property));
      requireFieldLimit(path, at, elements.back().properties.size(), "properties");
    } else {
      throw IoError(path, at, "unexpected PLY header line '" + std::string(words[0]) + "'");
    }
  }
  if (!encoding) {
    throw IoError(path, "line " + std::to_string(cursor.line), "PLY header has no format line");
  }
  const bool bigEndian = *encoding == PlyEncoding::BigEndian;
  std::size_t vertexIndex = elements.size();
  for (std::size_t e = 0; e < elements.size(); ++e) {
    if (elements[e].name == "vertex") {
      vertexIndex = e;
      break;
    }
  }
  if (vertexIndex == elements.size()) {
    throw IoError(path, "line " + std::to_string(cursor.line), "PLY file has no vertex element");
  }
  // Skip the elements stored before the vertices.
  for (std::size_t e = 0; e < vertexIndex; ++e) {
    if (*encoding == PlyEncoding::Ascii) {
      for (std::uint64_t r = 0; r < elements[e].count; ++r) {
        nextWords(cursor, ("element " + elements[e].name).c_str());
      }
    } else {
      skipBinaryElement(cursor, elements[e], bigEndian);
    }
  }
  const PlyElement& vertex = elements[vertexIndex];
  // Bind properties.
  enum Role { X, Y, Z, Red, Green, Blue, Alpha, Field, Ignore };
  std::vector<Role> roles;
  std::vector<std::size_t> fieldIndex(vertex.properties.size(), 0);
  PointCloud cloud;
  bool hasAxis[3] = {false, false, false};
  bool hasColour = false;
  bool hasAlpha = false;
  for (std::size_t p = 0; p < vertex.properties.size(); ++p) {
    const auto& property = vertex.properties[p];
    const auto at = "line " + std::to_string(vertex.line);
    Role role = Field;
    if (property.isList) {
      role = Ignore;
      report.warnings.push_back("vertex list property '" + property.name + "' ignored");
    } else if (property.name == "x" || property.name == "y" || property.name == "z") {
      role = static_cast<Role>(property.name[0] - 'x');
      hasAxis[role] = true;
    } else if ((property.name == "red" || property.name == "green" || property.name == "blue" ||
                property.name == "alpha") &&
               property.type == ScalarType::UInt8) {
      role = property.name == "red"     ? Red
             : property.name == "green" ? Green
             : property.name == "blue"  ? Blue
                                        : Alpha;
      hasColour = true;
      hasAlpha = hasAlpha || role == Alpha;
    } else {
      if (cloud.findField(property.name) != nullptr) {
        throw IoError(path, at, "vertex property '" + property.name + "' appears twice");
      }
      cloud.addField(property.name, property.type);
      fieldIndex[p] = cloud.fields().size() - 1;
    }
    roles.push_back(role);
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (!hasAxis[axis]) {
      throw IoError(path, "line " + std::to_string(vertex.line),
                    std::string("vertex element has no '") + char('x' + axis) + "' property");
    }
  }
  static_cast<void>(hasAlpha);
  const std::size_t rgbIndex = cloud.fields().size();
  if (hasColour) {
    // red/green/blue become one packed "rgb" field: a property of that name would collide
    // (found by the fuzzer).
    if (cloud.findField("rgb") != nullptr) {
      throw IoError(path, "line " + std::to_string(vertex.line),
                    "vertex has both an 'rgb' property and red/green/blue, which LidarScope packs "
                    "into 'rgb'");
    }
    cloud.addField("rgb", ScalarType::UInt32);
  }
  const std::uint64_t count = vertex.count;
  bool fixedSize = true;
  std::size_t recordBytes = 0;
  for (const auto& property : vertex.properties) {
    fixedSize = fixedSize && !property.isList;
    recordBytes += scalarSize(property.type);
  }
  const std::uint64_t available = file.size() - cursor.pos;
  if (*encoding != PlyEncoding::Ascii && fixedSize) {
    requireRecordsFit(path, count, recordBytes, available, cursor.pos, "the vertex element");
  }
  // Never allocate more points than the remaining bytes could hold (two bytes per ascii value,
  // one per binary record at the very least); parsing reports any shortfall with its position.
  const std::uint64_t possible = *encoding == PlyEncoding::Ascii
                                     ? available / (2 * vertex.properties.size()) + 1
                                     : available + 1;
  requireMemoryForPoints(path, cloud, std::min(count, possible));
  cloud.resize(std::min(count, possible));
  std::vector<double> values(vertex.properties.size());
  for (std::uint64_t i = 0; i < count; ++i) {
    if (i == cloud.size()) {
      cloud.resize(i + 1);  // guard only: `possible` bounds every well-formed file
    }
    if (*encoding == PlyEncoding::Ascii) {
      const auto words = nextWords(cursor, "the vertex element");
      const auto at = "line " + std::to_string(cursor.line);
      std::size_t w = 0;
      for (std::size_t p = 0; p < vertex.properties.size(); ++p) {
        std::size_t items = 1;
        if (vertex.properties[p].isList) {
          if (w >= words.size()) {
            throw IoError(path, at, "too few values for the vertex properties");
          }
          items =
              static_cast<std::size_t>(std::strtoull(std::string(words[w]).c_str(), nullptr, 10));
          ++w;
        }
        for (std::size_t k = 0; k < items; ++k, ++w) {
          if (w >= words.size()) {
            throw IoError(
                path, at,
                std::to_string(words.size()) + " values, too few for the vertex properties");
          }
          double value = 0;
          const auto result =
              std::from_chars(words[w].data(), words[w].data() + words[w].size(), value);
          if (result.ec != std::errc() || result.ptr != words[w].data() + words[w].size()) {
            throw IoError(path, at + ", column " + std::to_string(w + 1),
                          "'" + std::string(words[w]) + "' is not a number");
          }
          const ScalarType type = vertex.properties[p].type;
          if (!isFloatingPoint(type) && !fitsScalar(type, value)) {
            throw IoError(path, at + ", column " + std::to_string(w + 1),
                          std::string(words[w]) + " does not fit the " +
                              std::string(scalarName(type)) + " property '" +
                              vertex.properties[p].name + "'");
          }
          values[p] = value;
        }
      }
      if (w != words.size()) {
        throw IoError(path, at,
                      std::to_string(words.size()) + " values, expected " + std::to_string(w));
      }
    } else {
      for (std::size_t p = 0; p < vertex.properties.size(); ++p) {
        const auto& property = vertex.properties[p];
        std::size_t items = 1;
        if (property.isList) {
          if (cursor.pos + scalarSize(property.listCountType) > file.size()) {
            throw IoError(
                path, "vertex " + std::to_string(i) + " (byte " + std::to_string(cursor.pos) + ")",
                "truncated vertex data");
          }
          items = static_cast<std::size_t>(
              loadScalar(file.data() + cursor.pos, property.listCountType, bigEndian));
          cursor.pos += scalarSize(property.listCountType);
        }
        const std::size_t bytes = items * scalarSize(property.type);
        if (cursor.pos + bytes > file.size()) {
          throw IoError(
              path, "vertex " + std::to_string(i) + " (byte " + std::to_string(cursor.pos) + ")",
              "truncated vertex data");
        }
        if (!property.isList) {
          values[p] = loadScalar(file.data() + cursor.pos, property.type, bigEndian);
        }
        cursor.pos += bytes;
      }
    }
    Eigen::Vector3d world;
    std::uint32_t rgb = 0;
    for (std::size_t p = 0; p < vertex.properties.size(); ++p) {
      const double value = values[p];
      switch (roles[p]) {
        case X:
        case Y:
        case Z:
          world[roles[p]] = value;
          break;
        case Red:
          rgb |= static_cast<std::uint32_t>(value) << 16;
          break;
        case Green:
          rgb |= static_cast<std::uint32_t>(value) << 8;
          break;
        case Blue:
          rgb |= static_cast<std::uint32_t>(value);
          break;
        case Alpha:
          rgb |= static_cast<std::uint32_t>(value) << 24;
          break;
        case Field:
          cloud.fields()[fieldIndex[p]].setFromDouble(i, value);
          break;
        case Ignore:
          break;
      }
    }
    if (i == 0) {
      cloud.setOrigin(originFor(options, world));
    }
    cloud.setWorldPoint(i, world);
    if (hasColour) {
      cloud.fields()[rgbIndex].data<std::uint32_t>()[i] = rgb;
    }
    recordProgress(task, i, count, "read");
  }
  return cloud;
}

}  // namespace lidarscope::core::io::detail
