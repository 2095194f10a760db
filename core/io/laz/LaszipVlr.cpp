#include "core/io/laz/LaszipVlr.h"

#include <cstring>
#include <stdexcept>

#include "core/io/LittleEndian.h"

namespace lidarscope::core::io::laz {

namespace {

const char* itemName(ItemType type) {
  switch (type) {
    case ItemType::Byte:
      return "BYTE";
    case ItemType::Point10:
      return "POINT10";
    case ItemType::GpsTime11:
      return "GPSTIME11";
    case ItemType::Rgb12:
      return "RGB12";
    case ItemType::WavePacket13:
      return "WAVEPACKET13";
    case ItemType::Point14:
      return "POINT14";
    case ItemType::Rgb14:
      return "RGB14";
    case ItemType::RgbNir14:
      return "RGBNIR14";
    case ItemType::WavePacket14:
      return "WAVEPACKET14";
    case ItemType::Byte14:
      return "BYTE14";
  }
  return nullptr;
}

std::string itemText(const LazItem& item) {
  const char* name = itemName(item.type);
  return (name != nullptr ? std::string(name)
                          : "item type " + std::to_string(static_cast<unsigned>(item.type))) +
         " v" + std::to_string(item.version);
}

}  // namespace

LaszipVlr LaszipVlr::parse(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kFixed = 34;
  if (size < kFixed) {
    throw std::runtime_error("LASzip VLR of " + std::to_string(size) + " bytes is shorter than 34");
  }
  LaszipVlr vlr;
  vlr.compressor = static_cast<Compressor>(loadLittle<std::uint16_t>(data));
  vlr.coder = loadLittle<std::uint16_t>(data + 2);
  vlr.versionMajor = data[4];
  vlr.versionMinor = data[5];
  vlr.versionRevision = loadLittle<std::uint16_t>(data + 6);
  vlr.options = loadLittle<std::uint32_t>(data + 8);
  vlr.chunkSize = loadLittle<std::uint32_t>(data + 12);
  vlr.specialEvlrCount = loadLittle<std::int64_t>(data + 16);
  vlr.specialEvlrOffset = loadLittle<std::int64_t>(data + 24);
  const auto count = loadLittle<std::uint16_t>(data + 32);
  if (kFixed + 6 * std::size_t{count} > size) {
    throw std::runtime_error("LASzip VLR lists " + std::to_string(count) + " items but holds " +
                             std::to_string((size - kFixed) / 6));
  }
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* at = data + kFixed + 6 * i;
    vlr.items.push_back({static_cast<ItemType>(loadLittle<std::uint16_t>(at)),
                         loadLittle<std::uint16_t>(at + 2), loadLittle<std::uint16_t>(at + 4)});
  }
  return vlr;
}

LaszipVlr LaszipVlr::forPointFormat(unsigned format, std::size_t extraBytes) {
  LaszipVlr vlr;
  const bool layered = format >= 6;
  vlr.compressor = layered ? Compressor::LayeredChunked : Compressor::PointwiseChunked;
  const std::uint16_t version = layered ? 3 : 2;
  if (layered) {
    vlr.items.push_back({ItemType::Point14, 30, version});
    if (format == 7) {
      vlr.items.push_back({ItemType::Rgb14, 6, version});
    } else if (format == 8) {
      vlr.items.push_back({ItemType::RgbNir14, 8, version});
    }
  } else {
    vlr.items.push_back({ItemType::Point10, 20, version});
    if (format == 1 || format == 3) {
      vlr.items.push_back({ItemType::GpsTime11, 8, version});
    }
    if (format == 2 || format == 3) {
      vlr.items.push_back({ItemType::Rgb12, 6, version});
    }
  }
  if (extraBytes > 0) {
    vlr.items.push_back({layered ? ItemType::Byte14 : ItemType::Byte,
                         static_cast<std::uint16_t>(extraBytes), version});
  }
  return vlr;
}

std::vector<std::uint8_t> LaszipVlr::serialize() const {
  std::vector<std::uint8_t> out;
  storeLittle(out, static_cast<std::uint16_t>(compressor));
  storeLittle(out, coder);
  storeLittle(out, versionMajor);
  storeLittle(out, versionMinor);
  storeLittle(out, versionRevision);
  storeLittle(out, options);
  storeLittle(out, chunkSize);
  storeLittle(out, specialEvlrCount);
  storeLittle(out, specialEvlrOffset);
  storeLittle(out, static_cast<std::uint16_t>(items.size()));
  for (const auto& item : items) {
    storeLittle(out, static_cast<std::uint16_t>(item.type));
    storeLittle(out, item.size);
    storeLittle(out, item.version);
  }
  return out;
}

std::size_t LaszipVlr::recordLength() const noexcept {
  std::size_t length = 0;
  for (const auto& item : items) {
    length += item.size;
  }
  return length;
}

void LaszipVlr::requireSupported(unsigned pointFormat, std::size_t length) const {
  if (coder != 0) {
    throw std::runtime_error("LASzip coder " + std::to_string(coder) +
                             " is unknown (0, arithmetic, is the only one)");
  }
  const bool layered = compressor == Compressor::LayeredChunked;
  if (compressor != Compressor::Pointwise && compressor != Compressor::PointwiseChunked &&
      !layered) {
    throw std::runtime_error("LASzip compressor " +
                             std::to_string(static_cast<unsigned>(compressor)) +
                             " is unknown (1-3 are defined)");
  }
  if (layered != (pointFormat >= 6)) {
    throw std::runtime_error("LASzip compressor " +
                             std::to_string(static_cast<unsigned>(compressor)) +
                             " does not match point format " + std::to_string(pointFormat));
  }
  if (items.empty()) {
    throw std::runtime_error("LASzip VLR lists no items");
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    const LazItem& item = items[i];
    const bool point10Version =
        (item.version == 1 || item.version == 2) && item.version == items.front().version;
    bool known = false;
    std::size_t expectedSize = item.size;
    switch (item.type) {
      // Version 1 or 2, the same for every item (LASzip never mixes them).
      case ItemType::Point10:
        known = point10Version && i == 0;
        expectedSize = 20;
        break;
      case ItemType::GpsTime11:
        known = point10Version;
        expectedSize = 8;
        break;
      case ItemType::Rgb12:
        known = point10Version;
        expectedSize = 6;
        break;
      case ItemType::Byte:
        known = point10Version && item.size > 0;
        break;
      case ItemType::Point14:
        known = item.version == 3 && i == 0;
        expectedSize = 30;
        break;
      case ItemType::Rgb14:
        known = item.version == 3;
        expectedSize = 6;
        break;
      case ItemType::RgbNir14:
        known = item.version == 3;
        expectedSize = 8;
        break;
      case ItemType::Byte14:
        known = item.version == 3 && item.size > 0;
        break;
      case ItemType::WavePacket13:
      case ItemType::WavePacket14:
        throw std::runtime_error("waveform items (" + itemText(item) +
                                 ") are not supported: point formats 4, 5, 9 and 10 carry them");
    }
    if (!known || item.size != expectedSize) {
      throw std::runtime_error(
          itemText(item) + " of " + std::to_string(item.size) + " bytes as item " +
          std::to_string(i + 1) +
          " is not supported (POINT10, GPSTIME11, RGB12, BYTE v1 or v2, all of one "
          "version, and POINT14, RGB14, RGBNIR14, BYTE14 v3 are)");
    }
    const bool itemLayered = item.type == ItemType::Point14 || item.type == ItemType::Rgb14 ||
                             item.type == ItemType::RgbNir14 || item.type == ItemType::Byte14;
    if (itemLayered != layered) {
      throw std::runtime_error(itemText(item) + " cannot be in a " +
                               (layered ? "layered" : "pointwise") + " chunk");
    }
  }
  if (recordLength() != length) {
    throw std::runtime_error("LASzip items describe " + std::to_string(recordLength()) +
                             "-byte points, the header " + std::to_string(length));
  }
}

std::string LaszipVlr::describe() const {
  std::string text;
  for (const auto& item : items) {
    text += (text.empty() ? "" : ", ") + itemText(item);
  }
  return text;
}

}  // namespace lidarscope::core::io::laz
