#include "core/io/laz/ChunkCodec.h"

#include <cstring>
#include <optional>

#include "core/io/LittleEndian.h"
#include "core/io/laz/ArithmeticDecoder.h"
#include "core/io/laz/ArithmeticEncoder.h"
#include "core/io/laz/Companion14Codecs.h"
#include "core/io/laz/GpsTimeCodec.h"
#include "core/io/laz/Point10Codec.h"
#include "core/io/laz/Point14Codec.h"
#include "core/io/laz/Pointwise10V1Codecs.h"
#include "core/io/laz/RgbCodec.h"

namespace lidarscope::core::io::laz {

namespace {

Colour loadColour(const std::uint8_t* at) noexcept {
  Colour colour;
  std::memcpy(colour.data(), at, 6);
  return colour;
}

/// Formats 0-3: POINT10, then GPSTIME11, RGB12 and BYTE as present, on one coder.
template <class Coder>
class PointwiseItems {
 public:
  explicit PointwiseItems(const LaszipVlr& vlr) : m_point(!Coder::kEncoding) {
    std::size_t offset = Point10Codec::kSize;
    for (const auto& item : vlr.items) {
      if (item.type == ItemType::GpsTime11) {
        m_gpsTime.emplace(true, !Coder::kEncoding);
        m_gpsOffset = offset;
      } else if (item.type == ItemType::Rgb12) {
        m_rgb.emplace(!Coder::kEncoding);
        m_rgbOffset = offset;
      } else if (item.type == ItemType::Byte) {
        m_byteOffset = offset;
        m_byteModels.assign(item.size, ArithmeticModel(256, !Coder::kEncoding));
        m_lastBytes.assign(item.size, 0);
      }
      if (item.type != ItemType::Point10) {
        offset += item.size;
      }
    }
  }

  void start(const std::uint8_t* record) {
    m_point.start(record);
    if (m_gpsTime) {
      m_gpsTime->start(loadLittle<std::uint64_t>(record + m_gpsOffset));
    }
    if (m_rgb) {
      m_rgb->reset();
      m_lastColour = loadColour(record + m_rgbOffset);
    }
    for (std::size_t b = 0; b < m_byteModels.size(); ++b) {
      m_byteModels[b].reset();
      m_lastBytes[b] = record[m_byteOffset + b];
    }
  }

  /// Encoding reads `in`; decoding writes `out`.
  void code(Coder& coder, const std::uint8_t* in, std::uint8_t* out) {
    m_point.code(coder, in);
    if constexpr (!Coder::kEncoding) {
      m_point.store(out);
    }
    if (m_gpsTime) {
      const std::uint64_t time = m_gpsTime->code(
          coder, Coder::kEncoding ? loadLittle<std::uint64_t>(in + m_gpsOffset) : 0);
      if constexpr (!Coder::kEncoding) {
        storeLittle<std::uint64_t>(out + m_gpsOffset, time);
      }
    }
    if (m_rgb) {
      const Colour item = Coder::kEncoding ? loadColour(in + m_rgbOffset) : Colour{};
      m_lastColour = m_rgb->code(coder, m_lastColour, item);
      if constexpr (!Coder::kEncoding) {
        std::memcpy(out + m_rgbOffset, m_lastColour.data(), 6);
      }
    }
    for (std::size_t b = 0; b < m_byteModels.size(); ++b) {
      unsigned delta = 0;
      if constexpr (Coder::kEncoding) {
        delta = static_cast<std::uint8_t>(in[m_byteOffset + b] - m_lastBytes[b]);
      }
      delta = coder.symbol(m_byteModels[b], delta);
      m_lastBytes[b] = static_cast<std::uint8_t>(m_lastBytes[b] + delta);
      if constexpr (!Coder::kEncoding) {
        out[m_byteOffset + b] = m_lastBytes[b];
      }
    }
  }

 private:
  Point10Codec m_point;
  std::optional<GpsTimeCodec> m_gpsTime;
  std::size_t m_gpsOffset = 0;
  std::optional<RgbCodec> m_rgb;
  std::size_t m_rgbOffset = 0;
  Colour m_lastColour{};
  std::size_t m_byteOffset = 0;
  std::vector<ArithmeticModel> m_byteModels;
  std::vector<std::uint8_t> m_lastBytes;
};

/// Formats 6-8: POINT14, then RGB14 or RGBNIR14 and BYTE14 as present, each in its layers.
template <class Coder>
class LayeredItems {
 public:
  explicit LayeredItems(const LaszipVlr& vlr) {
    std::size_t offset = Point14Codec<Coder>::kSize;
    for (const auto& item : vlr.items) {
      if (item.type == ItemType::Rgb14 || item.type == ItemType::RgbNir14) {
        m_rgb.emplace(item.type == ItemType::RgbNir14);
        m_rgbOffset = offset;
      } else if (item.type == ItemType::Byte14) {
        m_bytes.emplace(item.size);
        m_byteOffset = offset;
      }
      if (item.type != ItemType::Point14) {
        offset += item.size;
      }
    }
    for (auto& layer : m_point.layers()) {
      m_layers.push_back(&layer);
    }
    for (std::size_t i = 0; m_rgb && i < m_rgb->layerCount(); ++i) {
      m_layers.push_back(&m_rgb->layer(i));
    }
    for (std::size_t i = 0; m_bytes && i < m_bytes->layerCount(); ++i) {
      m_layers.push_back(&m_bytes->layer(i));
    }
  }

  std::vector<CodedLayer<Coder>*>& layers() noexcept { return m_layers; }

  void start(const std::uint8_t* record) {
    m_point.start(record);
    const unsigned channel = m_point.channel();
    if (m_rgb) {
      m_rgb->start(channel, record + m_rgbOffset);
    }
    if (m_bytes) {
      m_bytes->start(channel, record + m_byteOffset);
    }
  }

  void code(const std::uint8_t* in, std::uint8_t* out) {
    m_point.code(in);
    const unsigned channel = m_point.channel();
    if (m_rgb) {
      m_rgb->code(channel, in != nullptr ? in + m_rgbOffset : nullptr);
    }
    if (m_bytes) {
      m_bytes->code(channel, in != nullptr ? in + m_byteOffset : nullptr);
    }
    if constexpr (!Coder::kEncoding) {
      m_point.store(out);
      if (m_rgb) {
        m_rgb->store(out + m_rgbOffset);
      }
      if (m_bytes) {
        m_bytes->store(out + m_byteOffset);
      }
    }
  }

 private:
  Point14Codec<Coder> m_point;
  std::optional<Rgb14Codec<Coder>> m_rgb;
  std::size_t m_rgbOffset = 0;
  std::optional<Byte14Codec<Coder>> m_bytes;
  std::size_t m_byteOffset = 0;
  std::vector<CodedLayer<Coder>*> m_layers;
};

std::string bytesText(std::size_t n) { return std::to_string(n) + (n == 1 ? " byte" : " bytes"); }

}  // namespace

namespace {
/// Version 1 of the point10 items (LASzip 1.x); LaszipVlr::requireSupported lets no file mix
/// versions.
bool isVersion1(const LaszipVlr& vlr) noexcept { return vlr.items.front().version == 1; }
}  // namespace

struct ChunkDecoder::Impl {
  explicit Impl(const LaszipVlr& vlr) : recordLength(vlr.recordLength()) {
    if (vlr.compressor == Compressor::LayeredChunked) {
      layered.emplace(vlr);
    } else if (isVersion1(vlr)) {
      pointwiseV1.emplace(vlr);
    } else {
      pointwise.emplace(vlr);
    }
  }

  std::size_t decode(const std::uint8_t* begin, std::size_t available, std::size_t points,
                     std::uint8_t* out, bool exactEnd) {
    if (points == 0) {
      return 0;
    }
    if (available < recordLength) {
      throw CorruptChunk("chunk of " + bytesText(available) + " is shorter than its first point (" +
                         bytesText(recordLength) + ")");
    }
    std::memcpy(out, begin, recordLength);
    if (pointwise) {
      return decodePointwise(*pointwise, begin, available, points, out, exactEnd);
    }
    if (pointwiseV1) {
      return decodePointwise(*pointwiseV1, begin, available, points, out, exactEnd);
    }
    return decodeLayered(begin, available, points, out);
  }

  template <class Items>
  std::size_t decodePointwise(Items& items, const std::uint8_t* begin, std::size_t available,
                              std::size_t points, std::uint8_t* out, bool exactEnd) {
    items.start(out);
    decoder.start(begin + recordLength, begin + available, true);
    for (std::size_t i = 1; i < points; ++i) {
      items.code(decoder, nullptr, out + i * recordLength);
    }
    const std::size_t used = recordLength + decoder.consumed();
    if (decoder.overran() || (exactEnd && used != available)) {
      throw CorruptChunk("compressed stream of " + bytesText(available) + " holds " +
                         (decoder.overran() ? "fewer" : "other") + " than " +
                         std::to_string(points) + " points (decoding used " + bytesText(used) +
                         ")");
    }
    return used;
  }

  std::size_t decodeLayered(const std::uint8_t* begin, std::size_t available, std::size_t points,
                            std::uint8_t* out) {
    layered->start(out);
    auto& layers = layered->layers();
    std::size_t at = recordLength;
    const std::size_t headerBytes = 4 + 4 * layers.size();
    if (available - at < headerBytes) {
      if (points == 1) {
        return at;  // a lone point needs no layers
      }
      throw CorruptChunk("chunk of " + bytesText(available) + " ends inside its layer sizes");
    }
    const std::uint32_t count = loadLittle<std::uint32_t>(begin + at);
    if (count != points) {
      throw CorruptChunk("chunk says it holds " + std::to_string(count) + " points, the file " +
                         std::to_string(points));
    }
    at += 4;
    std::uint64_t total = 0;
    std::vector<std::uint32_t>& sizes = layerSizes;
    sizes.resize(layers.size());
    for (std::size_t l = 0; l < layers.size(); ++l) {
      sizes[l] = loadLittle<std::uint32_t>(begin + at + 4 * l);
      total += sizes[l];
    }
    at += 4 * layers.size();
    if (total > available - at) {
      throw CorruptChunk("layers of " + bytesText(total) + " do not fit the chunk's remaining " +
                         bytesText(available - at));
    }
    for (std::size_t l = 0; l < layers.size(); ++l) {
      layers[l]->startDecoding(begin + at, sizes[l]);
      at += sizes[l];
    }
    for (std::size_t i = 1; i < points; ++i) {
      layered->code(nullptr, out + i * recordLength);
    }
    for (std::size_t l = 0; l < layers.size(); ++l) {
      if (layers[l]->present && layers[l]->coder.overran()) {
        throw CorruptChunk("layer " + std::to_string(l + 1) + " of " + bytesText(sizes[l]) +
                           " holds fewer than " + std::to_string(points) + " points");
      }
    }
    return at;
  }

  std::size_t recordLength;
  std::optional<PointwiseItems<ArithmeticDecoder>> pointwise;
  std::optional<PointwiseV1Items<ArithmeticDecoder>> pointwiseV1;
  std::optional<LayeredItems<ArithmeticDecoder>> layered;
  ArithmeticDecoder decoder;
  std::vector<std::uint32_t> layerSizes;
};

ChunkDecoder::ChunkDecoder(const LaszipVlr& vlr) : m_impl(std::make_unique<Impl>(vlr)) {}
ChunkDecoder::~ChunkDecoder() = default;
ChunkDecoder::ChunkDecoder(ChunkDecoder&&) noexcept = default;
ChunkDecoder& ChunkDecoder::operator=(ChunkDecoder&&) noexcept = default;

void ChunkDecoder::decode(const std::uint8_t* begin, std::size_t size, std::size_t points,
                          std::uint8_t* out) {
  m_impl->decode(begin, size, points, out, true);
}

std::size_t ChunkDecoder::decodeCounting(const std::uint8_t* begin, std::size_t available,
                                         std::size_t points, std::uint8_t* out) {
  return m_impl->decode(begin, available, points, out, false);
}

struct ChunkEncoder::Impl {
  explicit Impl(const LaszipVlr& vlr) : recordLength(vlr.recordLength()) {
    if (vlr.compressor == Compressor::LayeredChunked) {
      layered.emplace(vlr);
    } else if (isVersion1(vlr)) {
      pointwiseV1.emplace(vlr);
    } else {
      pointwise.emplace(vlr);
    }
  }

  template <class Items>
  void encodePointwise(Items& items, const std::uint8_t* records, std::size_t points,
                       std::vector<std::uint8_t>& out) {
    items.start(records);
    encoder.start();
    for (std::size_t i = 1; i < points; ++i) {
      items.code(encoder, records + i * recordLength, nullptr);
    }
    encoder.finish();
    out.insert(out.end(), encoder.bytes().begin(), encoder.bytes().end());
  }

  void encode(const std::uint8_t* records, std::size_t points, std::vector<std::uint8_t>& out) {
    out.assign(records, records + recordLength);
    if (pointwise) {
      encodePointwise(*pointwise, records, points, out);
      return;
    }
    if (pointwiseV1) {
      encodePointwise(*pointwiseV1, records, points, out);
      return;
    }
    layered->start(records);
    for (std::size_t i = 1; i < points; ++i) {
      layered->code(records + i * recordLength, nullptr);
    }
    storeLittle<std::uint32_t>(out, static_cast<std::uint32_t>(points));
    auto& layers = layered->layers();
    for (auto* layer : layers) {
      if (layer->changed) {
        layer->coder.finish();
      }
      storeLittle<std::uint32_t>(
          out, layer->changed ? static_cast<std::uint32_t>(layer->coder.bytes().size()) : 0U);
    }
    for (auto* layer : layers) {
      if (layer->changed) {
        out.insert(out.end(), layer->coder.bytes().begin(), layer->coder.bytes().end());
      }
    }
  }

  std::size_t recordLength;
  std::optional<PointwiseItems<ArithmeticEncoder>> pointwise;
  std::optional<PointwiseV1Items<ArithmeticEncoder>> pointwiseV1;
  std::optional<LayeredItems<ArithmeticEncoder>> layered;
  ArithmeticEncoder encoder;
};

ChunkEncoder::ChunkEncoder(const LaszipVlr& vlr) : m_impl(std::make_unique<Impl>(vlr)) {}
ChunkEncoder::~ChunkEncoder() = default;
ChunkEncoder::ChunkEncoder(ChunkEncoder&&) noexcept = default;
ChunkEncoder& ChunkEncoder::operator=(ChunkEncoder&&) noexcept = default;

void ChunkEncoder::encode(const std::uint8_t* records, std::size_t points,
                          std::vector<std::uint8_t>& out) {
  m_impl->encode(records, points, out);
}

}  // namespace lidarscope::core::io::laz
