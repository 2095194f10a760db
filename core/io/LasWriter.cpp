// LAS 1.4 writer: point format 6, 7 (with rgb) or 8 (rgb and nir). Standard LAS attributes map to
// the fields LasReader produces; every other field is stored as an extra-bytes column with its own
// type. A LidarScope VLR lists the standard fields carried, so reading back yields the same set.
// Positions: the cloud's LAS quantisation when it came from LAS (exact round trip), otherwise
// 0.1 mm steps from the floor of the bounds (|error| <= 0.05 mm).

#include <algorithm>
#include <cmath>
#include <ctime>

#include "core/io/AtomicFile.h"
#include "core/io/LasLayout.h"
#include "core/io/ReaderSupport.h"

namespace lidarscope::core::io::detail {

namespace {

struct StandardField {
  const char* name;
  ScalarType type;
};
constexpr StandardField kStandardFields[] = {
    {"intensity", ScalarType::UInt16},        {"return_number", ScalarType::UInt8},
    {"number_of_returns", ScalarType::UInt8}, {"classification", ScalarType::UInt8},
    {"classification_flags", ScalarType::UInt8}, {"scan_angle", ScalarType::Float32},
    {"user_data", ScalarType::UInt8},         {"point_source_id", ScalarType::UInt16},
    {"time", ScalarType::Float64},            {"rgb", ScalarType::UInt32},
    {"nir", ScalarType::UInt16},
};

unsigned extraBytesCode(ScalarType type) {
  switch (type) {
    case ScalarType::UInt8: return 1;
    case ScalarType::Int8: return 2;
    case ScalarType::UInt16: return 3;
    case ScalarType::Int16: return 4;
    case ScalarType::UInt32: return 5;
    case ScalarType::Int32: return 6;
    case ScalarType::UInt64: return 7;
    case ScalarType::Int64: return 8;
    case ScalarType::Float32: return 9;
    case ScalarType::Float64: break;
  }
  return 10;
}

void putFixedString(std::vector<unsigned char>& out, const std::string& text, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    out.push_back(i < text.size() ? static_cast<unsigned char>(text[i]) : 0);
  }
}

void putVlrHeader(std::vector<unsigned char>& out, const char* userId, std::uint16_t recordId,
                  std::size_t length, const char* description) {
  storeLittle<std::uint16_t>(out, 0);
  putFixedString(out, userId, 16);
  storeLittle<std::uint16_t>(out, recordId);
  storeLittle<std::uint16_t>(out, static_cast<std::uint16_t>(length));
  putFixedString(out, description, 32);
}

/// True when every standard value fits the legacy (formats 0-3) bit widths.
template <typename Get>
bool fitsLegacyFormat(Get get) {
  const auto allAtMost = [](const PointField* field, unsigned limit) {
    if (field == nullptr) {
      return true;
    }
    const auto* values = field->data<std::uint8_t>();
    return std::all_of(values, values + field->size(), [limit](std::uint8_t v) { return v <= limit; });
  };
  if (!allAtMost(get("return_number"), 7) || !allAtMost(get("number_of_returns"), 7) ||
      !allAtMost(get("classification"), 31) || !allAtMost(get("classification_flags"), 7)) {
    return false;
  }
  if (const PointField* angle = get("scan_angle")) {
    const float* values = angle->data<float>();
    return std::all_of(values, values + angle->size(), [](float a) {
      return a >= -128.0F && a <= 127.0F && a == std::floor(a);
    });
  }
  return true;
}

}  // namespace

void writeLas(const std::string& path, const PointCloud& cloud, TaskContext& task) {
  // Which fields are standard LAS attributes (right name and type) and which become extra bytes.
  const PointField* standard[std::size(kStandardFields)] = {};
  std::vector<const PointField*> extras;
  std::string carried;
  for (const auto& field : cloud.fields()) {
    bool isStandard = false;
    for (std::size_t s = 0; s < std::size(kStandardFields); ++s) {
      if (field.name() == kStandardFields[s].name && field.type() == kStandardFields[s].type) {
        standard[s] = &field;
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
  const PointField* nir = get("nir");
  const PointField* gpsTime = get("time");
  // Legacy formats 0-3 store the scan angle in whole degrees, which LAS 1.4's 0.006 degree steps
  // cannot represent: keep them whenever the values fit, so legacy files round-trip exactly.
  const bool legacy = nir == nullptr && fitsLegacyFormat(get);
  const unsigned format = legacy ? (gpsTime != nullptr ? (rgb != nullptr ? 3 : 1)
                                                       : (rgb != nullptr ? 2 : 0))
                                 : (rgb != nullptr && nir != nullptr ? 8 : rgb != nullptr ? 7 : 6);
  const std::size_t base = las::baseRecordSize(format);
  std::size_t recordLength = base;
  for (const auto* extra : extras) {
    recordLength += extra->elementSize();
  }
  if (recordLength > 65535) {
    throw IoError(path, "", "too many fields for a LAS point record (" +
                                std::to_string(recordLength) + " bytes)");
  }

  // Quantisation.
  const Bounds bounds = cloud.bounds();
  Quantization quantization;
  if (cloud.quantization) {
    quantization = *cloud.quantization;
  } else {
    quantization.scale = Eigen::Vector3d::Constant(1e-4);
    quantization.offset = bounds.empty ? Eigen::Vector3d::Zero()
                                       : Eigen::Vector3d(bounds.min.array().floor());
  }
  const auto quantize = [&](const Eigen::Vector3d& world, std::int32_t out[3]) {
    for (int axis = 0; axis < 3; ++axis) {
      const double steps = std::round((world[axis] - quantization.offset[axis]) /
                                      quantization.scale[axis]);
      if (!(steps >= -2147483648.0 && steps <= 2147483647.0)) {
        throw IoError(path, "", std::string("coordinate ") + char('x' + axis) + " = " +
                                    std::to_string(world[axis]) +
                                    " does not fit LAS's 32-bit integers at scale " +
                                    std::to_string(quantization.scale[axis]));
      }
      out[axis] = static_cast<std::int32_t>(steps);
    }
  };

  // VLRs: our field list, then the extra-bytes descriptors.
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
  storeLittle<std::uint16_t>(header, 0);      // file source id
  // Global encoding: WKT bit, which formats 6+ require.
  storeLittle<std::uint16_t>(header, legacy ? 0 : 0x10);
  putFixedString(header, "", 16);             // GUID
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
  storeLittle<std::uint32_t>(header, static_cast<std::uint32_t>(las::kHeaderSize14 + vlrs.size()));
  storeLittle<std::uint32_t>(header, vlrCount);
  header.push_back(static_cast<unsigned char>(format));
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
  storeLittle<std::uint64_t>(header, 0);  // first EVLR
  storeLittle<std::uint32_t>(header, 0);  // EVLR count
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
  std::vector<unsigned char> buffer;
  constexpr std::size_t kChunk = 1 << 14;
  for (std::size_t start = 0; start < cloud.size(); start += kChunk) {
    task.checkCancelled();
    task.reportProgress(static_cast<double>(start) / static_cast<double>(cloud.size()), "write");
    buffer.clear();
    const std::size_t end = std::min(cloud.size(), start + kChunk);
    for (std::size_t i = start; i < end; ++i) {
      std::int32_t steps[3];
      quantize(cloud.worldPoint(i), steps);
      for (auto step : steps) {
        storeLittle(buffer, step);
      }
      storeLittle<std::uint16_t>(buffer, static_cast<std::uint16_t>(value16(intensity, i)));
      const float angle = scanAngle != nullptr ? scanAngle->data<float>()[i] : 0.0F;
      if (legacy) {
        buffer.push_back(static_cast<unsigned char>((value8(returnNumber, i) & 0x07U) |
                                                    ((value8(returnCount, i) & 0x07U) << 3)));
        buffer.push_back(static_cast<unsigned char>((value8(classification, i) & 0x1FU) |
                                                    ((value8(classFlags, i) & 0x07U) << 5)));
        buffer.push_back(static_cast<unsigned char>(static_cast<std::int8_t>(angle)));
        buffer.push_back(static_cast<unsigned char>(value8(userData, i)));
        storeLittle<std::uint16_t>(buffer, static_cast<std::uint16_t>(value16(sourceId, i)));
        if (gpsTime != nullptr) {
          storeLittle<double>(buffer, gpsTime->data<double>()[i]);
        }
      } else {
        buffer.push_back(static_cast<unsigned char>((value8(returnNumber, i) & 0x0FU) |
                                                    ((value8(returnCount, i) & 0x0FU) << 4)));
        buffer.push_back(static_cast<unsigned char>(value8(classFlags, i) & 0x0FU));
        buffer.push_back(static_cast<unsigned char>(value8(classification, i)));
        buffer.push_back(static_cast<unsigned char>(value8(userData, i)));
        const double angleSteps = std::clamp(std::round(angle / 0.006), -30000.0, 30000.0);
        storeLittle<std::int16_t>(buffer, static_cast<std::int16_t>(angleSteps));
        storeLittle<std::uint16_t>(buffer, static_cast<std::uint16_t>(value16(sourceId, i)));
        storeLittle<double>(buffer, gpsTime != nullptr ? gpsTime->data<double>()[i] : 0.0);
      }
      if (rgb != nullptr) {
        const std::uint32_t packed = rgb->data<std::uint32_t>()[i];
        for (int c = 0; c < 3; ++c) {
          // 8-bit channel c to 16 bits: c * 257 maps 0..255 onto 0..65535 exactly.
          const unsigned channel = (packed >> (16 - 8 * c)) & 0xFFU;
          storeLittle<std::uint16_t>(buffer, static_cast<std::uint16_t>(channel * 257U));
        }
      }
      if (nir != nullptr) {
        storeLittle<std::uint16_t>(buffer, static_cast<std::uint16_t>(value16(nir, i)));
      }
      for (const auto* extra : extras) {
        const auto* bytes = reinterpret_cast<const unsigned char*>(extra->bytes());
        buffer.insert(buffer.end(), bytes + i * extra->elementSize(),
                      bytes + (i + 1) * extra->elementSize());
      }
    }
    out.write(buffer.data(), buffer.size());
  }
  out.commit();
}

}  // namespace lidarscope::core::io::detail
