// LAS 1.2-1.4 reader, uncompressed point formats 0-3 and 6-8, with scale/offset, classification
// and extra-bytes fields (ASPRS LAS specification 1.4 R15). Written here: Debian 12 packages no
// LAS library.
//
// Fields produced: intensity (u16), return_number, number_of_returns, classification,
// classification_flags (synthetic/key-point/withheld/overlap bits), user_data (u8), scan_angle
// (f32, degrees), point_source_id (u16), time (f64, GPS time) when the format has it, rgb (u32
// 0x00RRGGBB, 8 bits per channel; 16-bit colours are scaled down) and nir (u16) when present,
// then one field per extra-bytes descriptor (scaled values become f64). Scanner channel, scan
// direction and edge-of-flight-line bits are not kept.

#include <cmath>

#include "core/io/LasLayout.h"
#include "core/io/ReaderSupport.h"

namespace lidarscope::core::io::detail {

namespace {

struct ExtraBytesField {
  std::string name;
  ScalarType type = ScalarType::UInt8;
  std::size_t offset = 0;  // inside the record
  bool scaled = false;
  double scale = 1.0;
  double offsetValue = 0.0;
  std::size_t fieldIndex = 0;
};

std::optional<ScalarType> extraBytesType(unsigned code) {
  switch (code) {
    case 1: return ScalarType::UInt8;
    case 2: return ScalarType::Int8;
    case 3: return ScalarType::UInt16;
    case 4: return ScalarType::Int16;
    case 5: return ScalarType::UInt32;
    case 6: return ScalarType::Int32;
    case 7: return ScalarType::UInt64;
    case 8: return ScalarType::Int64;
    case 9: return ScalarType::Float32;
    case 10: return ScalarType::Float64;
    default: return std::nullopt;
  }
}

std::string fixedString(const unsigned char* at, std::size_t size) {
  std::size_t length = 0;
  while (length < size && at[length] != 0) {
    ++length;
  }
  return std::string(reinterpret_cast<const char*>(at), length);
}

}  // namespace

PointCloud readLas(const MappedFile& file, ReadReport& report, TaskContext& task) {
  const std::string& path = file.path();
  const unsigned char* data = file.data();
  const std::size_t size = file.size();
  if (size == 0) {
    throw IoError(path, "", "empty file");
  }
  if (size < las::kHeaderSize12 || std::memcmp(data, "LASF", 4) != 0) {
    throw IoError(path, "byte 0", size < 4 || std::memcmp(data, "LASF", 4) != 0
                                      ? "no LASF signature (not a LAS file)"
                                      : "truncated: shorter than a LAS header");
  }
  const unsigned major = data[las::kVersionMajor];
  const unsigned minor = data[las::kVersionMinor];
  if (major != 1 || minor > 4) {
    throw IoError(path, "byte 24", "LAS version " + std::to_string(major) + "." +
                                       std::to_string(minor) + " is not 1.0-1.4");
  }
  const auto headerSize = loadLittle<std::uint16_t>(data + las::kHeaderSize);
  const auto pointOffset = loadLittle<std::uint32_t>(data + las::kOffsetToPoints);
  const auto vlrCount = loadLittle<std::uint32_t>(data + las::kVlrCount);
  const unsigned rawFormat = data[las::kPointFormat];
  const auto recordLength = loadLittle<std::uint16_t>(data + las::kRecordLength);
  if (headerSize > size || pointOffset > size || pointOffset < headerSize) {
    throw IoError(path, "byte 94", "header size " + std::to_string(headerSize) +
                                       " or point offset " + std::to_string(pointOffset) +
                                       " lies outside the file of " + std::to_string(size) +
                                       " bytes");
  }
  if ((rawFormat & 0xC0U) != 0) {
    throw IoError(path, "byte 104", "LAZ-compressed points (format bit 6/7 set) are not supported");
  }
  const unsigned format = rawFormat;
  const std::size_t base = las::baseRecordSize(format);
  if (base == 0) {
    throw IoError(path, "byte 104", "point data format " + std::to_string(format) +
                                        " is not supported (formats 0-3 and 6-8 are)");
  }
  if (recordLength < base) {
    throw IoError(path, "byte 105", "point record length " + std::to_string(recordLength) +
                                        " is shorter than format " + std::to_string(format) +
                                        "'s " + std::to_string(base) + " bytes");
  }
  std::uint64_t count = loadLittle<std::uint32_t>(data + las::kLegacyPointCount);
  if (minor >= 4 && headerSize >= las::kHeaderSize14) {
    const auto count64 = loadLittle<std::uint64_t>(data + las::kPointCount14);
    if (count64 != 0) {
      count = count64;
    }
  }
  Eigen::Vector3d scale;
  Eigen::Vector3d offset;
  for (int axis = 0; axis < 3; ++axis) {
    scale[axis] = loadLittle<double>(data + las::kScale + 8 * axis);
    offset[axis] = loadLittle<double>(data + las::kOffset + 8 * axis);
    if (!std::isfinite(scale[axis]) || scale[axis] == 0.0 || !std::isfinite(offset[axis])) {
      throw IoError(path, "byte " + std::to_string(las::kScale + 8 * axis),
                    std::string("invalid ") + char('x' + axis) + " scale or offset");
    }
  }

  // Variable length records: extra-bytes descriptors and our own field list.
  std::vector<ExtraBytesField> extras;
  std::optional<std::vector<std::string>> writtenFields;
  std::size_t vlrPos = headerSize;
  for (std::uint32_t v = 0; v < vlrCount; ++v) {
    if (vlrPos + las::kVlrHeaderSize > pointOffset) {
      throw IoError(path, "byte " + std::to_string(vlrPos),
                    "VLR " + std::to_string(v) + " runs past the start of the point data");
    }
    const std::string userId = fixedString(data + vlrPos + 2, 16);
    const auto recordId = loadLittle<std::uint16_t>(data + vlrPos + 18);
    const auto length = loadLittle<std::uint16_t>(data + vlrPos + 20);
    const std::size_t body = vlrPos + las::kVlrHeaderSize;
    if (body + length > pointOffset) {
      throw IoError(path, "byte " + std::to_string(vlrPos),
                    "VLR " + std::to_string(v) + " of " + std::to_string(length) +
                        " bytes runs past the start of the point data");
    }
    if (userId == "LASF_Spec" && recordId == 4) {
      std::size_t recordOffset = base;
      for (std::size_t d = 0; d + las::kExtraBytesDescriptorSize <= length;
           d += las::kExtraBytesDescriptorSize) {
        const unsigned char* descriptor = data + body + d;
        const unsigned code = descriptor[2];
        const unsigned options = descriptor[3];
        const std::string name = fixedString(descriptor + 4, 32);
        if (code == 0) {
          // Undocumented bytes: kept as u8 columns so nothing is lost.
          for (unsigned b = 0; b < options; ++b) {
            extras.push_back({name + "_" + std::to_string(b), ScalarType::UInt8, recordOffset});
            ++recordOffset;
          }
          continue;
        }
        if (code > 30) {
          throw IoError(path, "byte " + std::to_string(body + d),
                        "extra-bytes type " + std::to_string(code) + " is not defined");
        }
        const unsigned scalarCode = (code - 1) % 10 + 1;
        const unsigned elements = (code - 1) / 10 + 1;
        const ScalarType type = *extraBytesType(scalarCode);
        const bool scaled = (options & 0x18U) != 0;
        for (unsigned e = 0; e < elements; ++e) {
          ExtraBytesField extra;
          extra.name = elements == 1 ? name : name + "_" + std::to_string(e);
          extra.type = type;
          extra.offset = recordOffset;
          extra.scaled = scaled;
          if (scaled) {
            extra.scale = (options & 0x08U) != 0 ? loadLittle<double>(descriptor + 112 + 8 * e) : 1.0;
            extra.offsetValue =
                (options & 0x10U) != 0 ? loadLittle<double>(descriptor + 136 + 8 * e) : 0.0;
          }
          extras.push_back(extra);
          recordOffset += scalarSize(type);
        }
      }
      if (recordOffset > recordLength) {
        throw IoError(path, "byte " + std::to_string(body),
                      "extra-bytes descriptors need " + std::to_string(recordOffset) +
                          " bytes per point, the records have " + std::to_string(recordLength));
      }
    } else if (userId == las::kLidarScopeUserId && recordId == las::kLidarScopeFieldsRecord) {
      writtenFields = std::vector<std::string>();
      for (auto word : splitWords(std::string_view(reinterpret_cast<const char*>(data + body), length))) {
        writtenFields->emplace_back(word);
      }
    }
    vlrPos = body + length;
  }
  requireRecordsFit(path, count, recordLength, size - pointOffset, pointOffset, "the LAS header");

  // Undescribed trailing bytes are kept as u8 columns as well.
  std::size_t described = base;
  for (const auto& extra : extras) {
    described = std::max(described, extra.offset + scalarSize(extra.type));
  }
  constexpr std::size_t kMaxExtraColumns = 1024;
  if (extras.size() + (recordLength - described) > kMaxExtraColumns) {
    throw IoError(path, "byte " + std::to_string(las::kRecordLength),
                  std::to_string(extras.size() + (recordLength - described)) +
                      " extra-bytes columns per point exceed the limit of " +
                      std::to_string(kMaxExtraColumns) + " (corrupt header?)");
  }
  for (std::size_t b = described; b < recordLength; ++b) {
    extras.push_back({"extra_byte_" + std::to_string(b - base), ScalarType::UInt8, b});
  }

  PointCloud cloud;
  const auto wanted = [&](const char* name) {
    if (!writtenFields) {
      return true;
    }
    return std::find(writtenFields->begin(), writtenFields->end(), name) != writtenFields->end();
  };
  const auto overriddenByExtra = [&](const char* name) {
    for (const auto& extra : extras) {
      if (extra.name == name) {
        return true;
      }
    }
    return false;
  };
  std::vector<std::string> standardNames;
  const auto standard = [&](const char* name, ScalarType type) {
    if (wanted(name) && !overriddenByExtra(name)) {
      cloud.addField(name, type);
      standardNames.emplace_back(name);
    }
  };
  standard("intensity", ScalarType::UInt16);
  standard("return_number", ScalarType::UInt8);
  standard("number_of_returns", ScalarType::UInt8);
  standard("classification", ScalarType::UInt8);
  standard("classification_flags", ScalarType::UInt8);
  standard("scan_angle", ScalarType::Float32);
  standard("user_data", ScalarType::UInt8);
  standard("point_source_id", ScalarType::UInt16);
  if (las::hasGpsTime(format)) {
    standard("time", ScalarType::Float64);
  }
  if (las::hasRgb(format)) {
    standard("rgb", ScalarType::UInt32);
  }
  if (las::hasNir(format)) {
    standard("nir", ScalarType::UInt16);
  }
  for (auto& extra : extras) {
    if (cloud.findField(extra.name) != nullptr) {
      throw IoError(path, "", "extra-bytes field '" + extra.name + "' appears twice");
    }
    cloud.addField(extra.name, extra.scaled ? ScalarType::Float64 : extra.type);
    extra.fieldIndex = cloud.fields().size() - 1;
  }
  cloud.resize(count);
  // Pointers after every addField (fields() may reallocate).
  // Only standard columns: an extra-bytes field may carry a standard name with another type.
  const auto column = [&](const char* name) -> PointField* {
    const bool isStandard =
        std::find(standardNames.begin(), standardNames.end(), name) != standardNames.end();
    return isStandard ? cloud.findField(name) : nullptr;
  };
  PointField* intensity = column("intensity");
  PointField* returnNumber = column("return_number");
  PointField* returnCount = column("number_of_returns");
  PointField* classification = column("classification");
  PointField* classFlags = column("classification_flags");
  PointField* scanAngle = column("scan_angle");
  PointField* userData = column("user_data");
  PointField* sourceId = column("point_source_id");
  PointField* gpsTime = las::hasGpsTime(format) ? column("time") : nullptr;
  PointField* rgb = las::hasRgb(format) ? column("rgb") : nullptr;
  PointField* nir = las::hasNir(format) ? column("nir") : nullptr;

  // 16-bit colours are the norm; some writers store 8-bit values: scale down only if needed.
  bool colourIs16Bit = false;
  if (rgb != nullptr) {
    for (std::uint64_t i = 0; i < count && !colourIs16Bit; ++i) {
      const unsigned char* at = data + pointOffset + i * recordLength + las::rgbOffset(format);
      for (int c = 0; c < 3; ++c) {
        colourIs16Bit = colourIs16Bit || loadLittle<std::uint16_t>(at + 2 * c) > 255;
      }
    }
  }
  const bool legacy = las::isLegacy(format);
  for (std::uint64_t i = 0; i < count; ++i) {
    const unsigned char* record = data + pointOffset + i * recordLength;
    const Eigen::Vector3d world(loadLittle<std::int32_t>(record) * scale.x() + offset.x(),
                                loadLittle<std::int32_t>(record + 4) * scale.y() + offset.y(),
                                loadLittle<std::int32_t>(record + 8) * scale.z() + offset.z());
    if (i == 0) {
      cloud.setOrigin(PointCloud::chooseOrigin(world));
    }
    cloud.setWorldPoint(i, world);
    const auto put8 = [i](PointField* field, unsigned value) {
      if (field != nullptr) {
        field->data<std::uint8_t>()[i] = static_cast<std::uint8_t>(value);
      }
    };
    const auto put16 = [i](PointField* field, unsigned value) {
      if (field != nullptr) {
        field->data<std::uint16_t>()[i] = static_cast<std::uint16_t>(value);
      }
    };
    put16(intensity, loadLittle<std::uint16_t>(record + 12));
    float angle = 0;
    if (legacy) {
      const unsigned returns = record[14];
      put8(returnNumber, returns & 0x07U);
      put8(returnCount, (returns >> 3) & 0x07U);
      put8(classification, record[15] & 0x1FU);
      put8(classFlags, record[15] >> 5);
      angle = static_cast<float>(static_cast<std::int8_t>(record[16]));
      put8(userData, record[17]);
      put16(sourceId, loadLittle<std::uint16_t>(record + 18));
      if (gpsTime != nullptr) {
        gpsTime->data<double>()[i] = loadLittle<double>(record + 20);
      }
    } else {
      put8(returnNumber, record[14] & 0x0FU);
      put8(returnCount, record[14] >> 4);
      put8(classFlags, record[15] & 0x0FU);
      put8(classification, record[16]);
      put8(userData, record[17]);
      angle = static_cast<float>(loadLittle<std::int16_t>(record + 18) * 0.006);
      put16(sourceId, loadLittle<std::uint16_t>(record + 20));
      if (gpsTime != nullptr) {
        gpsTime->data<double>()[i] = loadLittle<double>(record + 22);
      }
    }
    if (scanAngle != nullptr) {
      scanAngle->data<float>()[i] = angle;
    }
    if (rgb != nullptr) {
      const unsigned char* at = record + las::rgbOffset(format);
      std::uint32_t packed = 0;
      for (int c = 0; c < 3; ++c) {
        unsigned value = loadLittle<std::uint16_t>(at + 2 * c);
        value = colourIs16Bit ? value >> 8 : value;
        packed |= (value & 0xFFU) << (16 - 8 * c);
      }
      rgb->data<std::uint32_t>()[i] = packed;
    }
    if (nir != nullptr) {
      put16(nir, loadLittle<std::uint16_t>(record + 36));
    }
    for (const auto& extra : extras) {
      PointField& field = cloud.fields()[extra.fieldIndex];
      if (extra.scaled) {
        const double raw = visitScalarType(extra.type, [&](auto tag) {
          return static_cast<double>(loadLittle<decltype(tag)>(record + extra.offset));
        });
        field.data<double>()[i] = raw * extra.scale + extra.offsetValue;
      } else {
        std::memcpy(field.bytes() + i * field.elementSize(), record + extra.offset,
                    field.elementSize());
      }
    }
    recordProgress(task, i, count, "read");
  }
  Quantization quantization;
  quantization.scale = scale;
  quantization.offset = offset;
  cloud.quantization = quantization;
  if (count == 0) {
    report.warnings.push_back("LAS header declares no points");
  }
  return cloud;
}

}  // namespace lidarscope::core::io::detail
