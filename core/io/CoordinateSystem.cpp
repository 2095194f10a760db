#include "core/io/CoordinateSystem.h"

#include <proj.h>

#include <algorithm>
#include <cstring>
#include <memory>

#include "core/common/Error.h"
#include "core/io/LittleEndian.h"

namespace lidarscope::core::io {

namespace {

constexpr std::uint16_t kWktRecord = 2112;
constexpr std::uint16_t kGeoKeyDirectory = 34735;
constexpr std::uint16_t kGeoDoubleParams = 34736;
constexpr std::uint16_t kGeoAsciiParams = 34737;
constexpr std::uint16_t kProjectedTypeKey = 3072;
constexpr std::uint16_t kGeographicTypeKey = 2048;
constexpr std::uint16_t kUserDefined = 32767;

std::string wktText(const LasRecord& record) {
  std::string text(record.data.begin(), record.data.end());
  text.erase(std::find(text.begin(), text.end(), '\0'), text.end());
  return text;
}

/// The name (first quoted string) and the EPSG code of the outermost element's own AUTHORITY[...]
/// or ID[...] of a WKT 1 or 2 text.
struct WktSummary {
  std::string name;
  std::string epsg;
};
WktSummary summarise(const std::string& wkt) {
  WktSummary summary;
  int depth = 0;
  bool inQuote = false;
  std::size_t nameStart = std::string::npos;
  for (std::size_t i = 0; i < wkt.size(); ++i) {
    const char c = wkt[i];
    if (c == '"') {
      if (!inQuote && depth == 1 && summary.name.empty() && nameStart == std::string::npos) {
        nameStart = i + 1;
      } else if (inQuote && nameStart != std::string::npos && summary.name.empty()) {
        summary.name = wkt.substr(nameStart, i - nameStart);
      }
      inQuote = !inQuote;
      continue;
    }
    if (inQuote) {
      continue;
    }
    if (c == '[' || c == '(') {
      if (depth == 1) {
        // An element directly inside the outermost one: is it its authority?
        std::size_t start = i;
        while (start > 0 && std::isalpha(static_cast<unsigned char>(wkt[start - 1]))) {
          --start;
        }
        const std::string keyword = wkt.substr(start, i - start);
        if (keyword == "AUTHORITY" || keyword == "ID") {
          const std::size_t end = wkt.find_first_of("])", i);
          std::string inside =
              wkt.substr(i + 1, end == std::string::npos ? std::string::npos : end - i - 1);
          inside.erase(std::remove(inside.begin(), inside.end(), '"'), inside.end());
          const std::size_t comma = inside.find(',');
          if (comma != std::string::npos && inside.substr(0, comma) == "EPSG") {
            summary.epsg = inside.substr(comma + 1);
          }
        }
      }
      ++depth;
    } else if (c == ']' || c == ')') {
      --depth;
    }
  }
  return summary;
}

std::optional<std::uint16_t> geoKey(const LasRecord& directory, std::uint16_t wanted) {
  const std::size_t shorts = directory.data.size() / 2;
  const auto at = [&](std::size_t i) {
    return loadLittle<std::uint16_t>(directory.data.data() + 2 * i);
  };
  if (shorts < 4) {
    return std::nullopt;
  }
  const std::size_t keys = at(3);
  for (std::size_t k = 0; k < keys && 4 + 4 * k + 3 < shorts; ++k) {
    const std::size_t entry = 4 + 4 * k;
    if (at(entry) == wanted && at(entry + 1) == 0) {  // stored in the directory itself
      return at(entry + 3);
    }
  }
  return std::nullopt;
}

}  // namespace

bool isCrsRecord(const LasRecord& record) {
  const bool projectionUser = record.userId == "LASF_Projection" || record.userId == "liblas";
  return projectionUser &&
         (record.recordId == kWktRecord || record.recordId == kGeoKeyDirectory ||
          record.recordId == kGeoDoubleParams || record.recordId == kGeoAsciiParams);
}

std::optional<std::string> describeCrs(const std::vector<LasRecord>& records) {
  std::optional<std::string> wktName;
  for (const auto& record : records) {
    if (isCrsRecord(record) && record.recordId == kWktRecord) {
      const WktSummary summary = summarise(wktText(record));
      if (!summary.epsg.empty()) {
        return "EPSG:" + summary.epsg;
      }
      if (!summary.name.empty() && !wktName) {
        wktName = summary.name;
      }
    }
  }
  for (const auto& record : records) {
    if (isCrsRecord(record) && record.recordId == kGeoKeyDirectory) {
      for (std::uint16_t key : {kProjectedTypeKey, kGeographicTypeKey}) {
        const auto code = geoKey(record, key);
        if (code && *code != 0 && *code != kUserDefined) {
          return "EPSG:" + std::to_string(*code);
        }
      }
    }
  }
  return wktName;
}

void setCrs(PointCloud& cloud, const std::string& spec) {
  std::unique_ptr<PJ_CONTEXT, decltype(&proj_context_destroy)> context(proj_context_create(),
                                                                       &proj_context_destroy);
  proj_log_level(context.get(), PJ_LOG_NONE);
  std::unique_ptr<PJ, decltype(&proj_destroy)> crs(proj_create(context.get(), spec.c_str()),
                                                   &proj_destroy);
  if (!crs || !proj_is_crs(crs.get())) {
    throw ParameterError("--crs: '" + spec.substr(0, 80) +
                         "' is not a coordinate reference system PROJ knows (use EPSG:N or WKT)");
  }
  // WKT 1 as GDAL writes it: the form LAS 1.4's WKT record expects.
  const char* wkt = proj_as_wkt(context.get(), crs.get(), PJ_WKT1_GDAL, nullptr);
  if (wkt == nullptr) {
    wkt = proj_as_wkt(context.get(), crs.get(), PJ_WKT2_2019, nullptr);
  }
  if (wkt == nullptr) {
    throw ParameterError("--crs: PROJ cannot write '" + spec.substr(0, 80) + "' as WKT");
  }
  if (!cloud.las) {
    cloud.las = LasMetadata{};
  }
  auto& records = cloud.las->records;
  records.erase(std::remove_if(records.begin(), records.end(), isCrsRecord), records.end());
  LasRecord record;
  record.userId = "LASF_Projection";
  record.recordId = kWktRecord;
  record.description = "OGC coordinate system WKT";
  record.data.assign(wkt, wkt + std::strlen(wkt) + 1);
  records.insert(records.begin(), std::move(record));
}

}  // namespace lidarscope::core::io
