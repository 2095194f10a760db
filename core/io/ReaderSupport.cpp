#include "core/io/ReaderSupport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "core/common/MemoryAvailable.h"

namespace lidarscope::core::io::detail {

std::string describeBytes(std::uint64_t bytes) {
  char text[32];
  const double value = static_cast<double>(bytes);
  if (bytes >= (1ULL << 50)) {
    std::snprintf(text, sizeof(text), "%.1f PB", value / double(1ULL << 50));
  } else if (bytes >= (1ULL << 40)) {
    std::snprintf(text, sizeof(text), "%.1f TB", value / double(1ULL << 40));
  } else if (bytes >= (1ULL << 30)) {
    std::snprintf(text, sizeof(text), "%.1f GB", value / double(1ULL << 30));
  } else if (bytes >= (1ULL << 20)) {
    std::snprintf(text, sizeof(text), "%.1f MB", value / double(1ULL << 20));
  } else {
    std::snprintf(text, sizeof(text), "%llu bytes", static_cast<unsigned long long>(bytes));
  }
  return text;
}

void requireMemoryForPoints(const std::string& path, const PointCloud& cloud,
                            std::uint64_t points) {
  const std::optional<std::uint64_t> available = memoryAvailableBytes();
  const std::uint64_t perPoint = cloud.bytesPerPoint();
  // The readers' own temporaries (decoded chunks, dropped-point masks) and the worker threads'
  // stacks come on top of the cloud.
  constexpr std::uint64_t kReaderBytesPerPoint = 16;
  constexpr std::uint64_t kReaderSlack = std::uint64_t{64} << 20;
  if (!available || points == 0) {
    return;
  }
  const std::uint64_t usable = *available > kReaderSlack ? *available - kReaderSlack : 0;
  if (points <= usable / (perPoint + kReaderBytesPerPoint)) {
    return;
  }
  char count[32];
  std::snprintf(count, sizeof(count), "%llu", static_cast<unsigned long long>(points));
  const std::uint64_t needed = points * (perPoint + kReaderBytesPerPoint) + kReaderSlack;
  throw IoError(path, "",
                "reading it needs about " + describeBytes(needed) + " (" + count + " points of " +
                    std::to_string(perPoint) +
                    " bytes, and the reader's working memory) and this process can take " +
                    describeBytes(*available) +
                    ": read it on a machine with more memory, or split it into tiles");
}

void requireRecordsFit(const std::string& path, std::uint64_t records, std::uint64_t recordBytes,
                       std::uint64_t available, std::uint64_t offset, std::string_view what) {
  if (recordBytes == 0) {
    throw IoError(path, "byte " + std::to_string(offset), "records of zero bytes");
  }
  const std::uint64_t fullRecords = available / recordBytes;
  if (records > fullRecords) {
    const std::uint64_t need =
        records > UINT64_MAX / recordBytes ? UINT64_MAX : records * recordBytes;
    throw IoError(path,
                  "record " + std::to_string(fullRecords) + " (byte " +
                      std::to_string(offset + fullRecords * recordBytes) + ")",
                  "truncated: " + std::string(what) + " declares " + std::to_string(records) +
                      " points of " + std::to_string(recordBytes) + " bytes (" +
                      describeBytes(need) + ") but only " + describeBytes(available) +
                      " follow byte " + std::to_string(offset));
  }
}

void requireFieldLimit(const std::string& path, const std::string& position, std::size_t fields,
                       std::string_view what) {
  if (fields > kMaxFields) {
    throw IoError(path, position,
                  std::to_string(fields) + " " + std::string(what) + " exceed the limit of " +
                      std::to_string(kMaxFields) + " fields per point");
  }
}

std::vector<std::string_view> splitWords(std::string_view line, bool commaToo) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  const auto isSeparator = [commaToo](char c) {
    return c == ' ' || c == '\t' || c == '\r' || (commaToo && (c == ',' || c == ';'));
  };
  while (i < line.size()) {
    while (i < line.size() && isSeparator(line[i])) {
      ++i;
    }
    const std::size_t start = i;
    while (i < line.size() && !isSeparator(line[i])) {
      ++i;
    }
    if (i > start) {
      words.push_back(line.substr(start, i - start));
    }
  }
  return words;
}

std::string sanitizeFieldName(std::string_view name) {
  std::string clean;
  for (char c : name) {
    const bool keep =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    clean.push_back(keep ? c : '_');
  }
  return clean.empty() ? std::string("field") : clean;
}

Eigen::Vector3d originFor(const ReadOptions& options, const Eigen::Vector3d& firstWorldPoint) {
  return options.origin ? *options.origin : PointCloud::chooseOrigin(firstWorldPoint);
}

void finishCloud(const std::string& path, PointCloud& cloud, const ReadOptions& options,
                 ReadReport& report) {
  report.recordsInFile = cloud.size();
  if (cloud.empty()) {
    throw IoError(path, "", "the file holds no points");
  }
  if (options.nonFinite == NonFinitePolicy::Reject) {
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (!std::isfinite(cloud.x()[i]) || !std::isfinite(cloud.y()[i]) ||
          !std::isfinite(cloud.z()[i])) {
        throw IoError(path, "point " + std::to_string(i),
                      "non-finite coordinate (NaN or Inf) and the policy is to reject them");
      }
    }
    return;
  }
  report.droppedNonFinite = cloud.removeNonFinitePoints();
  if (report.droppedNonFinite > 0) {
    if (cloud.empty()) {
      throw IoError(path, "",
                    "all " + std::to_string(report.recordsInFile) +
                        " points have NaN or infinite coordinates");
    }
    report.warnings.push_back("dropped " + std::to_string(report.droppedNonFinite) +
                              " points with NaN or infinite coordinates");
  }
  warnOfCoarsePositions(cloud, report);
}

void warnOfCoarsePositions(const PointCloud& cloud, ReadReport& report) {
  // Positions are floats relative to the origin: their rounding grows with the distance.
  float reach = 0.0F;
  for (const std::vector<float>* axis : {&cloud.x(), &cloud.y(), &cloud.z()}) {
    for (const float v : *axis) {
      reach = std::max(reach, std::fabs(v));
    }
  }
  const double halfStep =
      0.5 *
      (static_cast<double>(std::nextafter(reach, std::numeric_limits<float>::infinity())) - reach);
  if (halfStep > kCoarsePositionMetres) {
    char text[200];
    std::snprintf(text, sizeof(text),
                  "points reach %.0f m from the cloud's origin, where positions are held to "
                  "+-%.1f mm (32-bit floats); crop or tile the cloud for finer positions",
                  static_cast<double>(reach), halfStep * 1000.0);
    report.warnings.push_back(text);
  }
}

}  // namespace lidarscope::core::io::detail
