#pragma once
// Byte layouts of the ASPRS LAS 1.2-1.4 specification (R15) that the reader and writer share.

#include <cstddef>
#include <cstdint>

namespace lidarscope::core::io::las {

// Public header block offsets (all versions).
constexpr std::size_t kVersionMajor = 24;
constexpr std::size_t kVersionMinor = 25;
constexpr std::size_t kHeaderSize = 94;
constexpr std::size_t kOffsetToPoints = 96;
constexpr std::size_t kVlrCount = 100;
constexpr std::size_t kPointFormat = 104;
constexpr std::size_t kRecordLength = 105;
constexpr std::size_t kLegacyPointCount = 107;
constexpr std::size_t kLegacyCountByReturn = 111;
constexpr std::size_t kScale = 131;   // 3 x f64
constexpr std::size_t kOffset = 155;  // 3 x f64
constexpr std::size_t kBounds = 179;  // max x, min x, max y, min y, max z, min z (f64)
// LAS 1.4 additions.
constexpr std::size_t kWaveformStart = 227;
constexpr std::size_t kEvlrStart = 235;
constexpr std::size_t kEvlrCount = 243;
constexpr std::size_t kPointCount14 = 247;
constexpr std::size_t kCountByReturn14 = 255;  // 15 x u64
constexpr std::size_t kHeaderSize12 = 227;
constexpr std::size_t kHeaderSize14 = 375;

constexpr std::size_t kVlrHeaderSize =
    54;  // reserved 2, user id 16, record id 2, length 2, text 32
constexpr std::size_t kExtraBytesDescriptorSize = 192;

/// Size of the standard part of a point record for formats 0-3 and 6-8 (0 if unsupported).
constexpr std::size_t baseRecordSize(unsigned format) {
  switch (format) {
    case 0:
      return 20;
    case 1:
      return 28;
    case 2:
      return 26;
    case 3:
      return 34;
    case 6:
      return 30;
    case 7:
      return 36;
    case 8:
      return 38;
    default:
      return 0;
  }
}
constexpr bool hasGpsTime(unsigned format) { return format == 1 || format == 3 || format >= 6; }
constexpr bool hasRgb(unsigned format) {
  return format == 2 || format == 3 || format == 7 || format == 8;
}
constexpr bool hasNir(unsigned format) { return format == 8; }
constexpr bool isLegacy(unsigned format) { return format <= 5; }
/// Byte of the first colour word inside the record.
constexpr std::size_t rgbOffset(unsigned format) {
  return format == 2 ? 20 : format == 3 ? 28 : 30;
}

/// Our own VLR: the list of standard field names the writer carried, so reading back does not
/// invent zero-filled columns the cloud never had.
constexpr const char* kLidarScopeUserId = "LidarScope";
constexpr std::uint16_t kLidarScopeFieldsRecord = 1;

}  // namespace lidarscope::core::io::las
