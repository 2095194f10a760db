#pragma once
// The "laszip encoded" VLR (record 22204) that says how a LAZ file's points are compressed: the
// compressor (pointwise or layered chunks), the chunk size, and the items that make up a record.

#include <cstdint>
#include <string>
#include <vector>

namespace lidarscope::core::io::laz {

enum class ItemType : std::uint16_t {
  Byte = 0,
  Point10 = 6,
  GpsTime11 = 7,
  Rgb12 = 8,
  WavePacket13 = 9,
  Point14 = 10,
  Rgb14 = 11,
  RgbNir14 = 12,
  WavePacket14 = 13,
  Byte14 = 14,
};

struct LazItem {
  ItemType type = ItemType::Byte;
  std::uint16_t size = 0;
  std::uint16_t version = 0;
};

enum class Compressor : std::uint16_t {
  None = 0,
  Pointwise = 1,
  PointwiseChunked = 2,
  LayeredChunked = 3
};

struct LaszipVlr {
  static constexpr const char* kUserId = "laszip encoded";
  static constexpr std::uint16_t kRecordId = 22204;
  static constexpr std::uint32_t kVariableChunkSize = 0xFFFFFFFFU;
  static constexpr std::uint32_t kDefaultChunkSize = 50000;

  Compressor compressor = Compressor::PointwiseChunked;
  std::uint16_t coder = 0;  // 0: arithmetic, the only one defined
  std::uint8_t versionMajor = 3;
  std::uint8_t versionMinor = 4;
  std::uint16_t versionRevision = 3;
  std::uint32_t options = 0;
  std::uint32_t chunkSize = kDefaultChunkSize;
  std::int64_t specialEvlrCount = -1;
  std::int64_t specialEvlrOffset = -1;
  std::vector<LazItem> items;

  /// Parses the VLR's payload; throws std::runtime_error with the reason.
  static LaszipVlr parse(const std::uint8_t* data, std::size_t size);
  /// The VLR LidarScope writes for an uncompressed point format with extraBytes bytes after it.
  static LaszipVlr forPointFormat(unsigned format, std::size_t extraBytes);
  std::vector<std::uint8_t> serialize() const;

  /// Sum of the items' sizes: the point record length they describe.
  std::size_t recordLength() const noexcept;
  /// Throws std::runtime_error unless every item is one this decoder knows (type and version) and
  /// they fit the point format.
  void requireSupported(unsigned pointFormat, std::size_t recordLength) const;
  std::string describe() const;
};

}  // namespace lidarscope::core::io::laz
