// LAS 1.4 and LAZ writer: legacy point formats 0-3 where the values fit them (and the source was
// not a 1.4 format), else 6, 7 (with rgb) or 8 (rgb and nir). Standard LAS attributes map to the
// fields LasReader produces; every other field is stored as an extra-bytes column with its own
// type. A LidarScope VLR lists the standard fields carried, so reading back yields the same set;
// the records a LAS/LAZ source had (coordinate system and the rest) are written again as they
// were. Positions: the cloud's LAS quantisation when it came from LAS (exact round trip),
// otherwise 0.1 mm steps from the floor of the bounds (|error| <= 0.05 mm). LAZ: the same
// records in LASzip chunks of 50,000 points, encoded in parallel (core/io/laz).

#include <algorithm>
#include <cmath>
#include <ctime>
#include <deque>

#include "core/io/AtomicFile.h"
#include "core/io/LasLayout.h"
#include "core/io/ReaderSupport.h"
#include "core/io/laz/LazPointData.h"

namespace lidarscope::core::io::detail {

namespace {

struct StandardField {
  const char* name;
  ScalarType type;
};
constexpr StandardField kStandardFields[] = {
    {"intensity", ScalarType::UInt16},
    {"return_number", ScalarType::UInt8},
    {"number_of_returns", ScalarType::UInt8},
    {"classification", ScalarType::UInt8},
    {"classification_flags", ScalarType::UInt8},
    {"scan_angle", ScalarType::Float32},
    {"user_data", ScalarType::UInt8},
    {"point_source_id", ScalarType::UInt16},
    {"time", ScalarType::Float64},
    {"rgb", ScalarType::UInt32},
    {"nir", ScalarType::UInt16},
    // Kept by the reader where the source used them.
    {"red", ScalarType::UInt16},
    {"green", ScalarType::UInt16},
    {"blue", ScalarType::UInt16},
    {"scan_direction", ScalarType::UInt8},
    {"edge_of_flight_line", ScalarType::UInt8},
    {"scanner_channel", ScalarType::UInt8},
};

unsigned extraBytesCode(ScalarType type) {
  switch (type) {
    case ScalarType::UInt8:
      return 1;
    case ScalarType::Int8:
      return 2;
    case ScalarType::UInt16:
      return 3;
    case ScalarType::Int16:
      return 4;
    case ScalarType::UInt32:
      return 5;
    case ScalarType::Int32:
      return 6;
    case ScalarType::UInt64:
      return 7;
    case ScalarType::Int64:
      return 8;
    case ScalarType::Float32:
      return 9;
    case ScalarType::Float64:
      break;
  }
  return 10;
}

void putFixedString(std::vector<unsigned char>& out, const std::string& text, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    out.push_back(i < text.size() ? static_cast<unsigned char>(text[i]) : 0);
  }
}

void putVlrHeader(std::vector<unsigned char>& out, const std::string& userId,
                  std::uint16_t recordId, std::size_t length, const std::string& description) {
  storeLittle<std::uint16_t>(out, 0);
  putFixedString(out, userId, 16);
  storeLittle<std::uint16_t>(out, recordId);
  storeLittle<std::uint16_t>(out, static_cast<std::uint16_t>(length));
  putFixedString(out, description, 32);
}

void putEvlrHeader(std::vector<unsigned char>& out, const LasRecord& record) {
  storeLittle<std::uint16_t>(out, 0);
  putFixedString(out, record.userId, 16);
  storeLittle<std::uint16_t>(out, record.recordId);
  storeLittle<std::uint64_t>(out, record.data.size());
  putFixedString(out, record.description, 32);
}

/// True when every standard value fits the legacy (formats 0-3) bit widths.
template <typename Get>
bool fitsLegacyFormat(Get get) {
  const auto allAtMost = [](const PointField* field, unsigned limit) {
    if (field == nullptr) {
      return true;
    }
    const auto* values = field->data<std::uint8_t>();
    return std::all_of(values, values + field->size(),
                       [limit](std::uint8_t v) { return v <= limit; });
  };
  if (!allAtMost(get("return_number"), 7) || !allAtMost(get("number_of_returns"), 7) ||
      !allAtMost(get("classification"), 31) || !allAtMost(get("classification_flags"), 7) ||
      !allAtMost(get("scanner_channel"), 0)) {
    return false;
  }
  if (const PointField* angle = get("scan_angle")) {
    const float* values = angle->data<float>();
    return std::all_of(values, values + angle->size(),
                       [](float a) { return a >= -128.0F && a <= 127.0F && a == std::floor(a); });
  }
  return true;
}

}  // namespace

void writeLas(const std::string& path, const PointCloud& cloud, bool compressed,
              TaskContext& task) {
  // Which fields are standard LAS attributes (right name and type) and which become extra bytes.
  const PointField* standard[std::size(kStandardFields)] = {};
  std::vector<const PointField*> extras;
  std::string carried;
  // The record packing reads standard fields by index: a computed one (a cloud sharing another's
  // fields) becomes a column here, for this write only. Extra bytes are read in ranges.
  std::deque<PointField> materialized;
  for (const auto& field : cloud.fields()) {
    bool isStandard = false;
    for (std::size_t s = 0; s < std::size(kStandardFields); ++s) {
      if (field.name() == kStandardFields[s].name && field.type() == kStandardFields[s].type) {
        standard[s] = &field;
        if (field.isComputed()) {
          materialized.push_back(field);
          materialized.back().materialize();
          standard[s] = &materialized.back();
        }
        carried += std::string(carried.empty() ? "" : " ") + field.name();
        isStandard = true;
      }
    }
    if (!isStandard) {
      extras.push_back(&field);
    }
  }
  const auto get = [&](const char* name) -> const PointField* {
    for (std::size_t s = 0; s < std::size(kStandardFields); ++s) {
      if (std::string_view(kStandardFields[s].name) == name) {
        return standard[s];
      }
    }
    return nullptr;
  };
  const PointField* rgb = get("rgb");
  const PointField* exactColour[3] = {get("red"), get("green"), get("blue")};
  const bool hasColour = rgb != nullptr || (exactColour[0] && exactColour[1] && exactColour[2]);
  const PointField* nir = get("nir");
  const PointField* gpsTime = get("time");
  // Legacy formats 0-3 store the scan angle in whole degrees, which LAS 1.4's 0.006 degree steps
  // cannot represent: keep them whenever the values fit (and the source was not LAS 1.4 points),
  // so legacy files round-trip exactly.
  const bool sourceWasModern = cloud.las && cloud.las->pointFormat >= 6;
  const bool legacy = nir == nullptr && !sourceWasModern && fitsLegacyFormat(get);
  const unsigned format = legacy ? (gpsTime != nullptr ? (hasColour ? 3 : 1) : (hasColour ? 2 : 0))
                                 : (hasColour && nir != nullptr ? 8
                                    : hasColour                 ? 7
                                                                : 6);
  const std::size_t base = las::baseRecordSize(format);
  std::size_t recordLength = base;
  for (const auto* extra : extras) {
    recordLength += extra->elementSize();
  }
  if (recordLength > 65535) {
    throw IoError(
        path, "",
        "too many fields for a LAS point record (" + std::to_string(recordLength) + " bytes)");
  }

  // Quantisation.
  const Bounds bounds = cloud.bounds();
  Quantization quantization;
  if (cloud.quantization) {
    quantization = *cloud.quantization;
  } else {
    quantization.scale = Eigen::Vector3d::Constant(1e-4);
    quantization.offset =
        bounds.empty ? Eigen::Vector3d::Zero() : Eigen::Vector3d(bounds.min.array().floor());
  }
  const auto quantize = [&](const Eigen::Vector3d& world, std::int32_t out[3]) {
    for (int axis = 0; axis < 3; ++axis) {
      const double steps =
          std::round((world[axis] - quantization.offset[axis]) / quantization.scale[axis]);
      if (!(steps >= -2147483648.0 && steps <= 2147483647.0)) {
        throw IoError(path, "",
                      std::string("coordinate ") + char('x' + axis) + " = " +
                          std::to_string(world[axis]) +
                          " does not fit LAS's 32-bit integers at scale " +
                          std::to_string(quantization.scale[axis]));
      }
      out[axis] = static_cast<std::int32_t>(steps);
    }
  };

  // VLRs: our field list, the extra-bytes descriptors, the source's records, LASzip's. Records too
  // long for a VLR go after the points as EVLRs.
  std::vector<unsigned char> vlrs;
  putVlrHeader(vlrs, las::kLidarScopeUserId, las::kLidarScopeFieldsRecord, carried.size(),
               "standard fields carried");
  vlrs.insert(vlrs.end(), carried.begin(), carried.end());
  std::uint32_t vlrCount = 1;
  if (!extras.empty()) {
    putVlrHeader(vlrs, "LASF_Spec", 4, extras.size() * las::kExtraBytesDescriptorSize,
                 "Extra Bytes Record");
    for (const auto* extra : extras) {
      std::vector<unsigned char> descriptor(las::kExtraBytesDescriptorSize, 0);
      descriptor[2] = static_cast<unsigned char>(extraBytesCode(extra->type()));
      const std::string name = extra->name().substr(0, 31);
      std::memcpy(descriptor.data() + 4, name.data(), name.size());
      const std::string description = "LidarScope field";
      std::memcpy(descriptor.data() + 160, description.data(), description.size());
      vlrs.insert(vlrs.end(), descriptor.begin(), descriptor.end());
    }
    ++vlrCount;
  }
  std::vector<const LasRecord*> evlrs;
  bool hasWkt = false;
  if (cloud.las) {
    for (const auto& record : cloud.las->records) {
      hasWkt = hasWkt || (record.userId == "LASF_Projection" && record.recordId == 2112);
      if (record.extended || record.data.size() > 65535) {
        evlrs.push_back(&record);
        continue;
      }
      putVlrHeader(vlrs, record.userId, record.recordId, record.data.size(), record.description);
      vlrs.insert(vlrs.end(), record.data.begin(), record.data.end());
      ++vlrCount;
    }
  }
  std::optional<laz::LaszipVlr> laszip;
  if (compressed) {
    laszip = laz::LaszipVlr::forPointFormat(format, recordLength - base);
    const auto payload = laszip->serialize();
    putVlrHeader(vlrs, laz::LaszipVlr::kUserId, laz::LaszipVlr::kRecordId, payload.size(),
                 "LidarScope LAZ");
    vlrs.insert(vlrs.end(), payload.begin(), payload.end());
    ++vlrCount;
  }

  // Count points by return number (LAS 1.4 header) in one pass.
  std::uint64_t byReturn[15] = {};
  if (const PointField* returns = get("return_number")) {
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const unsigned r = returns->data<std::uint8_t>()[i];
      if (r >= 1 && r <= 15) {
        ++byReturn[r - 1];
      }
    }
  }

  std::vector<unsigned char> header;
  header.reserve(las::kHeaderSize14);
  putFixedString(header, "LASF", 4);
  storeLittle<std::uint16_t>(header, cloud.las ? cloud.las->fileSourceId : 0);
  // Global encoding: the WKT bit, which formats 6+ require and a WKT record implies.
  storeLittle<std::uint16_t>(header, !legacy || hasWkt ? 0x10 : 0);
  putFixedString(header, "", 16);  // GUID
  header.push_back(1);
  header.push_back(4);
  putFixedString(header, "LidarScope", 32);
  putFixedString(header, "LidarScope 0.1", 32);
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  storeLittle<std::uint16_t>(header, static_cast<std::uint16_t>(utc.tm_yday + 1));
  storeLittle<std::uint16_t>(header, static_cast<std::uint16_t>(utc.tm_year + 1900));
  storeLittle<std::uint16_t>(header, static_cast<std::uint16_t>(las::kHeaderSize14));
  const std::size_t pointOffset = las::kHeaderSize14 + vlrs.size();
  if (pointOffset > UINT32_MAX) {
    throw IoError(path, "", "the records to keep do not fit before the points");
  }
  storeLittle<std::uint32_t>(header, static_cast<std::uint32_t>(pointOffset));
  storeLittle<std::uint32_t>(header, vlrCount);
  header.push_back(static_cast<unsigned char>(format | (compressed ? 0x80U : 0U)));
  storeLittle<std::uint16_t>(header, static_cast<std::uint16_t>(recordLength));
  // Legacy counts: filled for formats 0-5 when they fit, zero for formats 6+ (as the spec says).
  const bool legacyCounts = legacy && cloud.size() <= UINT32_MAX;
  storeLittle<std::uint32_t>(header, legacyCounts ? static_cast<std::uint32_t>(cloud.size()) : 0U);
  for (int r = 0; r < 5; ++r) {
    storeLittle<std::uint32_t>(header, legacyCounts ? static_cast<std::uint32_t>(byReturn[r]) : 0U);
  }
  for (int axis = 0; axis < 3; ++axis) {
    storeLittle(header, quantization.scale[axis]);
  }
  for (int axis = 0; axis < 3; ++axis) {
    storeLittle(header, quantization.offset[axis]);
  }
  for (int axis = 0; axis < 3; ++axis) {
    storeLittle(header, bounds.max[axis]);
    storeLittle(header, bounds.min[axis]);
  }
  storeLittle<std::uint64_t>(header, 0);  // waveform start
  storeLittle<std::uint64_t>(header, 0);  // first EVLR, patched below
  storeLittle<std::uint32_t>(header, static_cast<std::uint32_t>(evlrs.size()));
  storeLittle<std::uint64_t>(header, cloud.size());
  for (auto count : byReturn) {
    storeLittle<std::uint64_t>(header, count);
  }

  AtomicFile out(path);
  out.write(header.data(), header.size());
  out.write(vlrs.data(), vlrs.size());

  const auto value8 = [](const PointField* field, std::size_t i) -> unsigned {
    return field != nullptr ? field->data<std::uint8_t>()[i] : 0U;
  };
  const auto value16 = [](const PointField* field, std::size_t i) -> unsigned {
    return field != nullptr ? field->data<std::uint16_t>()[i] : 0U;
  };
  const PointField* intensity = get("intensity");
  const PointField* returnNumber = get("return_number");
  const PointField* returnCount = get("number_of_returns");
  const PointField* classification = get("classification");
  const PointField* classFlags = get("classification_flags");
  const PointField* scanAngle = get("scan_angle");
  const PointField* userData = get("user_data");
  const PointField* sourceId = get("point_source_id");
  const PointField* scanDirection = get("scan_direction");
  const PointField* edge = get("edge_of_flight_line");
  const PointField* channel = get("scanner_channel");
  const bool useExactColour = exactColour[0] && exactColour[1] && exactColour[2];
  // Records [first, first + count) into out; called from several workers at once for LAZ.
  const auto fillRecords = [&](std::uint64_t first, std::size_t count, unsigned char* outRecord) {
    // The extra fields' values for these records (computed fields are filled here, per chunk).
    std::vector<std::vector<std::byte>> scratch(extras.size());
    std::vector<const unsigned char*> extraValues(extras.size());
    for (std::size_t e = 0; e < extras.size(); ++e) {
      extraValues[e] =
          reinterpret_cast<const unsigned char*>(extras[e]->range(first, count, scratch[e]));
    }
    for (std::size_t k = 0; k < count; ++k, outRecord += recordLength) {
      const std::size_t i = first + k;
      unsigned char* r = outRecord;
      std::int32_t steps[3];
      quantize(cloud.worldPoint(i), steps);
      std::memcpy(r, steps, 12);
      const auto put16 = [](unsigned char* at, unsigned value) {
        const auto v = static_cast<std::uint16_t>(value);
        std::memcpy(at, &v, 2);
      };
      put16(r + 12, value16(intensity, i));
      const float angle = scanAngle != nullptr ? scanAngle->data<float>()[i] : 0.0F;
      const unsigned directionBits =
          ((value8(scanDirection, i) & 1U) << 6) | ((value8(edge, i) & 1U) << 7);
      if (legacy) {
        r[14] = static_cast<unsigned char>((value8(returnNumber, i) & 0x07U) |
                                           ((value8(returnCount, i) & 0x07U) << 3) | directionBits);
        r[15] = static_cast<unsigned char>((value8(classification, i) & 0x1FU) |
                                           ((value8(classFlags, i) & 0x07U) << 5));
        r[16] = static_cast<unsigned char>(static_cast<std::int8_t>(angle));
        r[17] = static_cast<unsigned char>(value8(userData, i));
        put16(r + 18, value16(sourceId, i));
        if (gpsTime != nullptr) {
          std::memcpy(r + 20, &gpsTime->data<double>()[i], 8);
        }
      } else {
        r[14] = static_cast<unsigned char>((value8(returnNumber, i) & 0x0FU) |
                                           ((value8(returnCount, i) & 0x0FU) << 4));
        r[15] = static_cast<unsigned char>((value8(classFlags, i) & 0x0FU) |
                                           ((value8(channel, i) & 3U) << 4) | directionBits);
        r[16] = static_cast<unsigned char>(value8(classification, i));
        r[17] = static_cast<unsigned char>(value8(userData, i));
        const auto angleSteps =
            static_cast<std::int16_t>(std::clamp(std::round(angle / 0.006), -30000.0, 30000.0));
        std::memcpy(r + 18, &angleSteps, 2);
        put16(r + 20, value16(sourceId, i));
        const double time = gpsTime != nullptr ? gpsTime->data<double>()[i] : 0.0;
        std::memcpy(r + 22, &time, 8);
      }
      if (hasColour) {
        unsigned char* at = r + las::rgbOffset(format);
        const std::uint32_t packed = rgb != nullptr ? rgb->data<std::uint32_t>()[i] : 0U;
        for (int c = 0; c < 3; ++c) {
          // 8-bit channel c to 16 bits: c * 257 maps 0..255 onto 0..65535 exactly.
          const unsigned value = useExactColour ? value16(exactColour[c], i)
                                                : ((packed >> (16 - 8 * c)) & 0xFFU) * 257U;
          put16(at + 2 * c, value);
        }
      }
      if (nir != nullptr) {
        put16(r + 36, value16(nir, i));
      }
      unsigned char* at = r + base;
      for (std::size_t e = 0; e < extras.size(); ++e) {
        const std::size_t size = extras[e]->elementSize();
        std::memcpy(at, extraValues[e] + k * size, size);
        at += size;
      }
    }
  };

  if (compressed) {
    const std::uint64_t tableOffset = laz::encodeChunks(
        *laszip, cloud.size(), pointOffset, fillRecords, 0, task,
        [&](const std::uint8_t* bytes, std::size_t size) { out.write(bytes, size); });
    out.writeAt(pointOffset, &tableOffset, 8);
  } else {
    std::vector<unsigned char> buffer;
    constexpr std::size_t kChunk = 1 << 14;
    for (std::size_t start = 0; start < cloud.size(); start += kChunk) {
      task.checkCancelled();
      task.reportProgress(static_cast<double>(start) / static_cast<double>(cloud.size()), "write");
      const std::size_t count = std::min(cloud.size(), start + kChunk) - start;
      buffer.resize(count * recordLength);
      fillRecords(start, count, buffer.data());
      out.write(buffer.data(), buffer.size());
    }
  }
  if (!evlrs.empty()) {
    const std::uint64_t evlrStart = out.offset();
    std::vector<unsigned char> records;
    for (const auto* record : evlrs) {
      putEvlrHeader(records, *record);
      records.insert(records.end(), record->data.begin(), record->data.end());
    }
    out.write(records.data(), records.size());
    out.writeAt(las::kEvlrStart, &evlrStart, 8);
  }
  out.commit();
}

}  // namespace lidarscope::core::io::detail
