#pragma once
// Helpers shared by the format readers and writers (internal to core/io).

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/common/Error.h"
#include "core/common/TaskContext.h"
#include "core/io/CloudIo.h"
#include "core/io/LittleEndian.h"
#include "core/io/MappedFile.h"

namespace lidarscope::core::io::detail {

static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE 754 floats expected");

using io::loadLittle;
using io::storeLittle;

/// Throws IoError unless `records` records of `recordBytes` fit in `available` bytes starting at
/// byte `offset`. Runs before any allocation, so a header claiming 10 GB costs nothing.
void requireRecordsFit(const std::string& path, std::uint64_t records, std::uint64_t recordBytes,
                       std::uint64_t available, std::uint64_t offset, std::string_view what);

/// The most fields a reader gives a cloud: more is a corrupt or hostile header, and each field is
/// a column of the whole cloud.
constexpr std::size_t kMaxFields = 1024;
/// Throws IoError at `position` when a file declares more than kMaxFields fields.
void requireFieldLimit(const std::string& path, const std::string& position, std::size_t fields,
                       std::string_view what);

/// Rounding of a position (half a float step) above which a read warns: 0.5 mm, from 16 km
/// from the origin on.
constexpr double kCoarsePositionMetres = 0.0005;
/// Adds a warning to report when the cloud's farthest local coordinate is held coarser than
/// kCoarsePositionMetres.
void warnOfCoarsePositions(const PointCloud& cloud, ReadReport& report);

/// Splits text on spaces and tabs (and commas when commaToo).
std::vector<std::string_view> splitWords(std::string_view line, bool commaToo = false);

/// Field names we write must survive every format's header: letters, digits and '_' only.
std::string sanitizeFieldName(std::string_view name);

/// The local frame's origin for a cloud whose first point is `firstWorldPoint`: the one asked
/// for (ReadOptions::origin), or PointCloud::chooseOrigin's.
Eigen::Vector3d originFor(const ReadOptions& options, const Eigen::Vector3d& firstWorldPoint);

/// Applies the non-finite policy after a reader filled the cloud.
void finishCloud(const std::string& path, PointCloud& cloud, const ReadOptions& options,
                 ReadReport& report);

/// Reports progress every few thousand records and checks for cancellation.
inline void recordProgress(TaskContext& task, std::size_t done, std::size_t total,
                           const char* stage) {
  if ((done & 0xFFFF) == 0) {
    task.checkCancelled();
    task.reportProgress(total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total),
                        stage);
  }
}

/// A human-readable byte size for messages ("16.0 GB").
std::string describeBytes(std::uint64_t bytes);

/// Throws IoError when `points` points of the cloud's fields (PointCloud::bytesPerPoint) need
/// more memory than this process can still take (memoryAvailableBytes): before the reader
/// allocates them, so a cloud too big for the machine fails at once, naming both sizes.
void requireMemoryForPoints(const std::string& path, const PointCloud& cloud, std::uint64_t points);

// Format readers: each parses a whole mapped file or throws IoError.
PointCloud readPcd(const MappedFile& file, const ReadOptions& options, ReadReport& report,
                   TaskContext& task);
PointCloud readPly(const MappedFile& file, const ReadOptions& options, ReadReport& report,
                   TaskContext& task);
PointCloud readText(const MappedFile& file, const ReadOptions& options, ReadReport& report,
                    TaskContext& task);
PointCloud readLas(const MappedFile& file, const ReadOptions& options, ReadReport& report,
                   TaskContext& task);
PointCloud readRawFloats(const MappedFile& file, CloudFormat format, ReadReport& report,
                         TaskContext& task);

// Format writers: write through an AtomicFile.
void writePcd(const std::string& path, const PointCloud& cloud, TaskContext& task);
void writePly(const std::string& path, const PointCloud& cloud, TaskContext& task);
void writeText(const std::string& path, const PointCloud& cloud, TaskContext& task);
/// LAS, or LAZ when compressed (the same records in LASzip chunks).
void writeLas(const std::string& path, const PointCloud& cloud, bool compressed, TaskContext& task);

}  // namespace lidarscope::core::io::detail
