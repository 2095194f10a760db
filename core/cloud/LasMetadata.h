#pragma once
// What a LAS or LAZ file says beyond its points, kept with the cloud so that writing LAS or LAZ
// again keeps it: the coordinate reference system and every record LidarScope does not interpret.

#include <cstdint>
#include <string>
#include <vector>

namespace lidarscope::core {

/// A variable-length record (VLR, or EVLR after the points), byte for byte.
struct LasRecord {
  std::string userId;
  std::uint16_t recordId = 0;
  std::string description;
  std::vector<std::uint8_t> data;
  bool extended = false;  ///< an EVLR in the file it came from

  bool operator==(const LasRecord& other) const {
    return userId == other.userId && recordId == other.recordId &&
           description == other.description && data == other.data && extended == other.extended;
  }
};

struct LasMetadata {
  /// Records to write again: every record read but those the writer makes itself (extra-bytes
  /// descriptors, LASzip's, LidarScope's field list).
  std::vector<LasRecord> records;
  unsigned pointFormat = 0;  ///< the source's point data format, preferred when writing
  std::uint16_t globalEncoding = 0;
  std::uint16_t fileSourceId = 0;
};

}  // namespace lidarscope::core
