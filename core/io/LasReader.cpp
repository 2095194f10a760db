// LAS 1.0-1.4 and LAZ reader, point formats 0-3 and 6-8, with scale/offset, classification and
// extra-bytes fields (ASPRS LAS specification 1.4 R15; LAZ chunks decoded by core/io/laz). Written
// here: Debian 12 packages no LAS or LAZ library.
//
// Fields produced: intensity (u16), return_number, number_of_returns, classification,
// classification_flags (synthetic/key-point/withheld/overlap bits), user_data (u8), scan_angle
// (f32, degrees), point_source_id (u16), time (f64, GPS time) when the format has it, rgb (u32
// 0x00RRGGBB, 8 bits per channel; 16-bit colours are scaled down) and nir (u16) when present,
// then one field per extra-bytes descriptor (scaled values become f64). What else the records
// hold is kept only where it is not all zero, so that writing LAS again reproduces the records:
// red, green, blue (u16, the exact colour, when rgb * 257 is not it), scan_direction,
// edge_of_flight_line and scanner_channel (u8). Every VLR and EVLR but those the writer makes
// itself is kept in PointCloud::las.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>

#include "core/common/Parallel.h"
#include "core/io/LasLayout.h"
#include "core/io/ReaderSupport.h"
#include "core/io/laz/LazPointData.h"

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
    case 1:
      return ScalarType::UInt8;
    case 2:
      return ScalarType::Int8;
    case 3:
      return ScalarType::UInt16;
    case 4:
      return ScalarType::Int16;
    case 5:
      return ScalarType::UInt32;
    case 6:
      return ScalarType::Int32;
    case 7:
      return ScalarType::UInt64;
    case 8:
      return ScalarType::Int64;
    case 9:
      return ScalarType::Float32;
    case 10:
      return ScalarType::Float64;
    default:
      return std::nullopt;
  }
}

std::string fixedString(const unsigned char* at, std::size_t size) {
  std::size_t length = 0;
  while (length < size && at[length] != 0) {
    ++length;
  }
  return std::string(reinterpret_cast<const char*>(at), length);
}

Eigen::Vector3d worldOf(const unsigned char* record, const Eigen::Vector3d& scale,
                        const Eigen::Vector3d& offset) {
  return {loadLittle<std::int32_t>(record) * scale.x() + offset.x(),
          loadLittle<std::int32_t>(record + 4) * scale.y() + offset.y(),
          loadLittle<std::int32_t>(record + 8) * scale.z() + offset.z()};
}

LasRecord keptRecord(const unsigned char* header, const std::string& userId, std::uint16_t recordId,
                     const unsigned char* body, std::size_t length, bool extended) {
  LasRecord record;
  record.userId = userId;
  record.recordId = recordId;
  record.description = fixedString(header + (extended ? 28 : 22), 32);
  record.data.assign(body, body + length);
  record.extended = extended;
  return record;
}

/// Records whose bytes describe this file's own layout, which a rewrite would make wrong.
bool describesLayout(const std::string& userId) {
  return userId == "copc" || userId == laz::LaszipVlr::kUserId;
}

/// LAS 1.4's extended records after the points (coordinate systems too large for a VLR, COPC's
/// hierarchy, waveform data): kept like VLRs, but for those that describe the file's layout.
void readExtendedRecords(const std::string& path, const unsigned char* data, std::size_t size,
                         unsigned minor, std::size_t headerSize, std::size_t pointOffset,
                         std::vector<LasRecord>& kept) {
  if (minor < 4 || headerSize < las::kHeaderSize14) {
    return;
  }
  const auto start = loadLittle<std::uint64_t>(data + las::kEvlrStart);
  const auto count = loadLittle<std::uint32_t>(data + las::kEvlrCount);
  if (count == 0 || start == 0) {
    return;
  }
  constexpr std::size_t kEvlrHeaderSize = 60;
  std::uint64_t at = start;
  for (std::uint32_t e = 0; e < count; ++e) {
    if (at < pointOffset || at > size || size - at < kEvlrHeaderSize) {
      throw IoError(path, "byte " + std::to_string(at),
                    "EVLR " + std::to_string(e) + " of " + std::to_string(count) +
                        " lies outside the file of " + std::to_string(size) + " bytes");
    }
    const std::string userId = fixedString(data + at + 2, 16);
    const auto recordId = loadLittle<std::uint16_t>(data + at + 18);
    const auto length = loadLittle<std::uint64_t>(data + at + 20);
    if (length > size - at - kEvlrHeaderSize) {
      throw IoError(path, "byte " + std::to_string(at),
                    "EVLR " + std::to_string(e) + " of " + std::to_string(length) +
                        " bytes runs past the end of the file");
    }
    if (!describesLayout(userId)) {
      kept.push_back(keptRecord(data + at, userId, recordId, data + at + kEvlrHeaderSize,
                                static_cast<std::size_t>(length), true));
    }
    at += kEvlrHeaderSize + length;
  }
}

}  // namespace

PointCloud readLas(const MappedFile& file, const ReadOptions& options, ReadReport& report,
                   TaskContext& task) {
  const std::string& path = file.path();
  const unsigned char* data = file.data();
  const std::size_t size = file.size();
  if (size == 0) {
    throw IoError(path, "", "empty file");
  }
  if (size < las::kHeaderSize12 || std::memcmp(data, "LASF", 4) != 0) {
    throw IoError(path, "byte 0",
                  size < 4 || std::memcmp(data, "LASF", 4) != 0
                      ? "no LASF signature (not a LAS file)"
                      : "truncated: shorter than a LAS header");
  }
  const unsigned major = data[las::kVersionMajor];
  const unsigned minor = data[las::kVersionMinor];
  if (major != 1 || minor > 4) {
    throw IoError(
        path, "byte 24",
        "LAS version " + std::to_string(major) + "." + std::to_string(minor) + " is not 1.0-1.4");
  }
  const auto headerSize = loadLittle<std::uint16_t>(data + las::kHeaderSize);
  const auto pointOffset = loadLittle<std::uint32_t>(data + las::kOffsetToPoints);
  const auto vlrCount = loadLittle<std::uint32_t>(data + las::kVlrCount);
  const unsigned rawFormat = data[las::kPointFormat];
  const auto recordLength = loadLittle<std::uint16_t>(data + las::kRecordLength);
  if (headerSize > size || pointOffset > size || pointOffset < headerSize) {
    throw IoError(path, "byte 94",
                  "header size " + std::to_string(headerSize) + " or point offset " +
                      std::to_string(pointOffset) + " lies outside the file of " +
                      std::to_string(size) + " bytes");
  }
  // LAZ sets bit 7 of the format (bit 6 alone or both: an old compression nobody writes now).
  const bool compressed = (rawFormat & 0xC0U) == 0x80U;
  if ((rawFormat & 0xC0U) != 0 && !compressed) {
    throw IoError(path, "byte 104",
                  "point format byte " + std::to_string(rawFormat) +
                      " marks an obsolete compression (only LAZ is supported)");
  }
  const unsigned format = rawFormat & 0x3FU;
  const std::size_t base = las::baseRecordSize(format);
  if (base == 0) {
    throw IoError(path, "byte 104",
                  "point data format " + std::to_string(format) +
                      (format == 4 || format == 5 || format == 9 || format == 10
                           ? " carries waveforms, which are not supported (formats 0-3 and 6-8 are)"
                           : " is not supported (formats 0-3 and 6-8 are)"));
  }
  if (recordLength < base) {
    throw IoError(path, "byte 105",
                  "point record length " + std::to_string(recordLength) +
                      " is shorter than format " + std::to_string(format) + "'s " +
                      std::to_string(base) + " bytes");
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
    // Coordinates beyond 1e30 m are no place on Earth, and beyond a float's range (3.4e38) the
    // cloud could not hold them: refused as such, not later dropped as non-finite.
    const double reach = std::abs(scale[axis]) * 2147483648.0 + std::abs(offset[axis]);
    if (!(reach <= 1e30)) {
      char text[128];
      std::snprintf(text, sizeof(text),
                    "%c scale %g and offset %g reach %g m: coordinates out of range", 'x' + axis,
                    scale[axis], offset[axis], reach);
      throw IoError(path, "byte " + std::to_string(las::kScale + 8 * axis), text);
    }
  }

  // Variable length records: extra-bytes descriptors, our own field list, LASzip's; the rest kept.
  LasMetadata metadata;
  metadata.pointFormat = format;
  metadata.globalEncoding = loadLittle<std::uint16_t>(data + 6);
  metadata.fileSourceId = loadLittle<std::uint16_t>(data + 4);
  std::optional<laz::LaszipVlr> laszip;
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
        const unsigned descriptorOptions = descriptor[3];
        const std::string name = fixedString(descriptor + 4, 32);
        if (code == 0) {
          // Undocumented bytes: kept as u8 columns so nothing is lost.
          for (unsigned b = 0; b < descriptorOptions; ++b) {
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
        const bool scaled = (descriptorOptions & 0x18U) != 0;
        for (unsigned e = 0; e < elements; ++e) {
          ExtraBytesField extra;
          extra.name = elements == 1 ? name : name + "_" + std::to_string(e);
          extra.type = type;
          extra.offset = recordOffset;
          extra.scaled = scaled;
          if (scaled) {
            extra.scale = (descriptorOptions & 0x08U) != 0
                              ? loadLittle<double>(descriptor + 112 + 8 * e)
                              : 1.0;
            extra.offsetValue = (descriptorOptions & 0x10U) != 0
                                    ? loadLittle<double>(descriptor + 136 + 8 * e)
                                    : 0.0;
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
      for (auto word :
           splitWords(std::string_view(reinterpret_cast<const char*>(data + body), length))) {
        writtenFields->emplace_back(word);
      }
    } else if (userId == laz::LaszipVlr::kUserId && recordId == laz::LaszipVlr::kRecordId) {
      try {
        laszip = laz::LaszipVlr::parse(data + body, length);
      } catch (const std::runtime_error& error) {
        throw IoError(path, "byte " + std::to_string(body), error.what());
      }
    } else if (!describesLayout(userId)) {
      metadata.records.push_back(
          keptRecord(data + vlrPos, userId, recordId, data + body, length, false));
    }
    vlrPos = body + length;
  }
  readExtendedRecords(path, data, size, minor, headerSize, pointOffset, metadata.records);
  if (compressed && !laszip) {
    throw IoError(path, "byte 104", "point format says LAZ but the file has no LASzip VLR");
  }
  if (!compressed) {
    requireRecordsFit(path, count, recordLength, size - pointOffset, pointOffset, "the LAS header");
  }
  if (laszip) {
    try {
      laszip->requireSupported(format, recordLength);
    } catch (const std::runtime_error& error) {
      throw IoError(path, "LASzip VLR", error.what());
    }
  }
  // LASzip compresses lidar 5-20 times; a header claiming over 1024 times the file's size in
  // records is a lie that must not reach an allocation.
  constexpr std::uint64_t kMaxCompression = 1024;
  if (compressed && count > kMaxCompression * size / recordLength) {
    throw IoError(path, "byte 107",
                  "header declares " + std::to_string(count) + " points of " +
                      std::to_string(recordLength) + " bytes, more than a " + describeBytes(size) +
                      " LAZ file can hold");
  }

  // Undescribed trailing bytes are kept as u8 columns as well.
  std::size_t described = base;
  for (const auto& extra : extras) {
    described = std::max(described, extra.offset + scalarSize(extra.type));
  }
  requireFieldLimit(path, "byte " + std::to_string(las::kRecordLength),
                    extras.size() + (recordLength - described), "extra-bytes columns");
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
  requireMemoryForPoints(path, cloud, count);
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

  // The bits the fields above leave out, and the exact colour: kept below where not all zero.
  std::vector<std::uint8_t> scanDirection(count), edgeOfFlightLine(count), scannerChannel(count);
  std::vector<std::uint16_t> colour16(rgb != nullptr ? 3 * count : 0);
  const bool legacy = las::isLegacy(format);
  // Records [first, first + n) into the cloud; runs on several workers at once (disjoint ranges).
  const auto convert = [&](std::uint64_t first, const unsigned char* records, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = first + k;
      const unsigned char* record = records + k * recordLength;
      cloud.setWorldPoint(i, worldOf(record, scale, offset));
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
        scanDirection[i] = static_cast<std::uint8_t>((returns >> 6) & 1U);
        edgeOfFlightLine[i] = static_cast<std::uint8_t>(returns >> 7);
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
        scannerChannel[i] = static_cast<std::uint8_t>((record[15] >> 4) & 3U);
        scanDirection[i] = static_cast<std::uint8_t>((record[15] >> 6) & 1U);
        edgeOfFlightLine[i] = static_cast<std::uint8_t>(record[15] >> 7);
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
        std::memcpy(&colour16[3 * i], record + las::rgbOffset(format), 6);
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
    }
  };

  if (!compressed) {
    const unsigned char* records = data + pointOffset;
    if (count > 0) {
      cloud.setOrigin(originFor(options, worldOf(records, scale, offset)));
    }
    constexpr std::size_t kGrain = 1 << 16;
    std::atomic<std::size_t> done{0};
    parallelChunks(count, kGrain, 0, [&](std::size_t begin, std::size_t end) {
      task.checkCancelled();
      convert(begin, records + begin * recordLength, end - begin);
      const std::size_t total = done += end - begin;
      task.reportProgress(static_cast<double>(total) / static_cast<double>(count), "read");
    });
  } else {
    try {
      const laz::PointDataLayout layout =
          laz::locateChunks(data, size, pointOffset, count, *laszip, report.warnings);
      if (count > 0) {
        // Every chunk starts with a raw point: the first one fixes the origin before the workers.
        const std::uint64_t first = layout.chunks.front().offset;
        if (first > size || size - first < recordLength) {
          throw laz::CorruptChunk("the first chunk starts past the file's end",
                                  "byte " + std::to_string(first));
        }
        cloud.setOrigin(originFor(options, worldOf(data + first, scale, offset)));
      }
      laz::decodeChunks(data, size, layout, *laszip, 0, task, convert);
    } catch (const laz::CorruptChunk& error) {
      throw IoError(path, error.position(), error.what());
    }
  }

  // Colour: 8 bits per channel in rgb; the exact 16-bit values too where rgb * 257 is not them.
  if (rgb != nullptr) {
    // 16-bit colours are the norm; some writers store 8-bit values: scale down only if needed.
    const bool colourIs16Bit =
        std::any_of(colour16.begin(), colour16.end(), [](std::uint16_t v) { return v > 255; });
    bool exact = true;
    auto* packed = rgb->data<std::uint32_t>();
    for (std::size_t i = 0; i < count; ++i) {
      std::uint32_t value = 0;
      for (int c = 0; c < 3; ++c) {
        const unsigned channel = colour16[3 * i + c];
        const unsigned byte = colourIs16Bit ? channel >> 8 : channel;
        exact = exact && byte * 257U == channel;
        value |= (byte & 0xFFU) << (16 - 8 * c);
      }
      packed[i] = value;
    }
    if (!exact) {
      for (int c = 0; c < 3; ++c) {
        const char* name = c == 0 ? "red" : c == 1 ? "green" : "blue";
        if (cloud.findField(name) == nullptr) {
          auto* values = cloud.addField(name, ScalarType::UInt16).data<std::uint16_t>();
          for (std::size_t i = 0; i < count; ++i) {
            values[i] = colour16[3 * i + c];
          }
        }
      }
    }
  }
  const auto keepIfUsed = [&](const char* name, const std::vector<std::uint8_t>& values) {
    if (cloud.findField(name) == nullptr &&
        std::any_of(values.begin(), values.end(), [](std::uint8_t v) { return v != 0; })) {
      std::memcpy(cloud.addField(name, ScalarType::UInt8).data<std::uint8_t>(), values.data(),
                  values.size());
    }
  };
  keepIfUsed("scan_direction", scanDirection);
  keepIfUsed("edge_of_flight_line", edgeOfFlightLine);
  keepIfUsed("scanner_channel", scannerChannel);
  Quantization quantization;
  quantization.scale = scale;
  quantization.offset = offset;
  cloud.quantization = quantization;
  cloud.las = std::move(metadata);
  if (count == 0) {
    report.warnings.push_back("LAS header declares no points");
  }
  return cloud;
}

}  // namespace lidarscope::core::io::detail
