#include "core/io/laz/Pointwise10V1Codecs.h"

#include <algorithm>
#include <cstring>

#include "core/io/LittleEndian.h"
#include "core/io/laz/ArithmeticDecoder.h"
#include "core/io/laz/ArithmeticEncoder.h"

namespace lidarscope::core::io::laz {

namespace {

// Offsets of the POINT10 record's fields.
constexpr std::size_t kIntensity = 12;
constexpr std::size_t kReturns = 14;
constexpr std::size_t kClass = 15;
constexpr std::size_t kScanAngle = 16;
constexpr std::size_t kUserData = 17;
constexpr std::size_t kPointSourceId = 18;

std::int32_t median3(const std::int32_t (&v)[3]) noexcept {
  return std::max(std::min(v[0], v[1]), std::min(std::max(v[0], v[1]), v[2]));
}
std::int32_t wrapSub(std::int32_t a, std::int32_t b) noexcept {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) - static_cast<std::uint32_t>(b));
}
std::int32_t wrapAdd(std::int32_t a, std::int32_t b) noexcept {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) + static_cast<std::uint32_t>(b));
}
std::int32_t wrapMul(int a, std::int32_t b) noexcept {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) * static_cast<std::uint32_t>(b));
}

/// The coordinates' contexts: the bit length of the last correction, at most 19.
unsigned kContext(unsigned k) noexcept { return k < 19 ? k : 19; }

}  // namespace

Point10V1Codec::Point10V1Codec(bool withDecoderTables)
    : m_changedValues(64, withDecoderTables),
      m_returnsByLast(256, 256, withDecoderTables),
      m_classByLast(256, 256, withDecoderTables),
      m_userDataByLast(256, 256, withDecoderTables),
      m_dx(32, 1, withDecoderTables),
      m_dy(32, 20, withDecoderTables),
      m_z(32, 20, withDecoderTables),
      m_intensity(16, 1, withDecoderTables),
      m_scanAngle(8, 2, withDecoderTables),
      m_pointSourceId(16, 1, withDecoderTables) {}

void Point10V1Codec::start(const std::uint8_t* record) {
  std::memcpy(m_last, record, kSize);
  for (int i = 0; i < 3; ++i) {
    m_lastXDiff[i] = m_lastYDiff[i] = 0;
  }
  m_nextDiff = 0;
  m_changedValues.reset();
  m_returnsByLast.reset();
  m_classByLast.reset();
  m_userDataByLast.reset();
  m_dx.reset();
  m_dy.reset();
  m_z.reset();
  m_intensity.reset();
  m_scanAngle.reset();
  m_pointSourceId.reset();
}

template <class Coder>
void Point10V1Codec::code(Coder& coder, const std::uint8_t* in, std::uint8_t* out) {
  const auto field32 = [](const std::uint8_t* record, std::size_t at) {
    return record == nullptr ? 0 : loadLittle<std::int32_t>(record + at);
  };
  const std::int32_t lastX = loadLittle<std::int32_t>(m_last);
  const std::int32_t lastY = loadLittle<std::int32_t>(m_last + 4);
  const std::int32_t lastZ = loadLittle<std::int32_t>(m_last + 8);

  const std::int32_t xDiff =
      m_dx.code(coder, median3(m_lastXDiff), wrapSub(field32(in, 0), lastX), 0);
  storeLittle(m_last, wrapAdd(lastX, xDiff));
  unsigned k = m_dx.k();
  const std::int32_t yDiff =
      m_dy.code(coder, median3(m_lastYDiff), wrapSub(field32(in, 4), lastY), kContext(k));
  storeLittle(m_last + 4, wrapAdd(lastY, yDiff));
  k = (k + m_dy.k()) / 2;
  storeLittle(m_last + 8, m_z.code(coder, lastZ, field32(in, 8), kContext(k)));

  unsigned changed = 0;
  if constexpr (Coder::kEncoding) {
    const auto differs = [&](std::size_t at, std::size_t size) {
      return std::memcmp(in + at, m_last + at, size) != 0 ? 1U : 0U;
    };
    changed = (differs(kIntensity, 2) << 5) | (differs(kReturns, 1) << 4) |
              (differs(kClass, 1) << 3) | (differs(kScanAngle, 1) << 2) |
              (differs(kUserData, 1) << 1) | differs(kPointSourceId, 2);
  }
  changed = coder.symbol(m_changedValues, changed);
  if (changed != 0) {
    const auto byteIn = [&](std::size_t at) -> unsigned { return in == nullptr ? 0U : in[at]; };
    const auto short16 = [](const std::uint8_t* record, std::size_t at) -> std::int32_t {
      return record == nullptr ? 0 : loadLittle<std::uint16_t>(record + at);
    };
    if (changed & 32U) {
      storeLittle(m_last + kIntensity,
                  static_cast<std::uint16_t>(m_intensity.code(coder, short16(m_last, kIntensity),
                                                              short16(in, kIntensity), 0)));
    }
    if (changed & 16U) {
      m_last[kReturns] = static_cast<std::uint8_t>(
          coder.symbol(m_returnsByLast[m_last[kReturns]], byteIn(kReturns)));
    }
    if (changed & 8U) {
      m_last[kClass] =
          static_cast<std::uint8_t>(coder.symbol(m_classByLast[m_last[kClass]], byteIn(kClass)));
    }
    if (changed & 4U) {
      m_last[kScanAngle] = static_cast<std::uint8_t>(m_scanAngle.code(
          coder, m_last[kScanAngle], static_cast<std::int32_t>(byteIn(kScanAngle)), k < 3 ? 1 : 0));
    }
    if (changed & 2U) {
      m_last[kUserData] = static_cast<std::uint8_t>(
          coder.symbol(m_userDataByLast[m_last[kUserData]], byteIn(kUserData)));
    }
    if (changed & 1U) {
      storeLittle(m_last + kPointSourceId,
                  static_cast<std::uint16_t>(m_pointSourceId.code(
                      coder, short16(m_last, kPointSourceId), short16(in, kPointSourceId), 0)));
    }
  }
  m_lastXDiff[m_nextDiff] = xDiff;
  m_lastYDiff[m_nextDiff] = yDiff;
  m_nextDiff = m_nextDiff == 2 ? 0 : m_nextDiff + 1;
  if constexpr (!Coder::kEncoding) {
    std::memcpy(out, m_last, kSize);
  }
}

namespace {

constexpr unsigned kMultiMax = 512;
constexpr unsigned kCodeFull = kMultiMax - 2;   // a full 64-bit time follows
constexpr unsigned kUnchanged = kMultiMax - 1;  // the same time again
constexpr int kMultiLargest = kMultiMax - 3;

bool fits32(std::int64_t v) noexcept { return v == static_cast<std::int32_t>(v); }

}  // namespace

GpsTime11V1Codec::GpsTime11V1Codec(bool withDecoderTables)
    : m_multi(kMultiMax, withDecoderTables),
      m_zeroDiff(3, withDecoderTables),
      m_diff(32, 6, withDecoderTables) {}

void GpsTime11V1Codec::start(std::uint64_t timeBits) {
  m_multi.reset();
  m_zeroDiff.reset();
  m_diff.reset();
  m_time = static_cast<std::int64_t>(timeBits);
  m_lastDiff = 0;
  m_extremeCount = 0;
}

template <class Coder>
std::uint64_t GpsTime11V1Codec::code(Coder& coder, std::uint64_t timeBits) {
  const auto time = static_cast<std::int64_t>(timeBits);
  const std::int64_t diff64 = static_cast<std::int64_t>(static_cast<std::uint64_t>(time) -
                                                        static_cast<std::uint64_t>(m_time));
  const auto full = [&] {
    // The 64 bits raw, low half first.
    const std::uint32_t low = coder.int32(static_cast<std::uint32_t>(timeBits));
    const std::uint32_t high = coder.int32(static_cast<std::uint32_t>(timeBits >> 32));
    m_time = static_cast<std::int64_t>((std::uint64_t{high} << 32) | low);
  };
  const auto addDiff = [&](std::int32_t diff) {
    m_time = static_cast<std::int64_t>(static_cast<std::uint64_t>(m_time) +
                                       static_cast<std::uint64_t>(std::int64_t{diff}));
  };
  // After four differences far from the expected multiple, expect this one instead.
  const auto countExtreme = [&](std::int32_t diff) {
    if (++m_extremeCount > 3) {
      m_lastDiff = diff;
      m_extremeCount = 0;
    }
  };

  if (m_lastDiff == 0) {
    unsigned s = 0;
    if constexpr (Coder::kEncoding) {
      s = diff64 == 0 ? 0U : fits32(diff64) ? 1U : 2U;
    }
    s = coder.symbol(m_zeroDiff, s);
    if (s == 1) {
      m_lastDiff = m_diff.code(coder, 0, static_cast<std::int32_t>(diff64), 0);
      addDiff(m_lastDiff);
    } else if (s == 2) {
      full();
    }
    return static_cast<std::uint64_t>(m_time);
  }

  unsigned s = 0;
  if constexpr (Coder::kEncoding) {
    if (diff64 == 0) {
      s = kUnchanged;
    } else if (!fits32(diff64)) {
      s = kCodeFull;
    } else {
      // The multiplier rounded as the format does, in single precision, clamped to 0..509.
      const float ratio =
          static_cast<float>(static_cast<std::int32_t>(diff64)) / static_cast<float>(m_lastDiff);
      s = ratio >= static_cast<float>(kMultiLargest) ? static_cast<unsigned>(kMultiLargest)
          : ratio <= 0.0F                            ? 0U
                                                     : static_cast<unsigned>(ratio + 0.5F);
    }
  }
  s = coder.symbol(m_multi, s);
  if (s == kUnchanged) {
    return static_cast<std::uint64_t>(m_time);
  }
  if (s == kCodeFull) {
    full();
    return static_cast<std::uint64_t>(m_time);
  }
  const auto real = static_cast<std::int32_t>(diff64);
  std::int32_t diff;
  if (s == 1) {
    diff = m_diff.code(coder, m_lastDiff, real, 1);
    m_lastDiff = diff;
    m_extremeCount = 0;
  } else if (s == 0) {
    diff = m_diff.code(coder, m_lastDiff / 4, real, 2);
    countExtreme(diff);
  } else {
    const unsigned context = s < 10 ? 3 : s < 50 ? 4 : 5;
    diff = m_diff.code(coder, wrapMul(static_cast<int>(s), m_lastDiff), real, context);
    if (s == static_cast<unsigned>(kMultiLargest)) {
      countExtreme(diff);
    }
  }
  addDiff(diff);
  return static_cast<std::uint64_t>(m_time);
}

Rgb12V1Codec::Rgb12V1Codec(bool withDecoderTables)
    : m_byteUsed(64, withDecoderTables), m_byte(8, 6, withDecoderTables) {}

void Rgb12V1Codec::start(const std::uint8_t* colour) {
  m_byteUsed.reset();
  m_byte.reset();
  std::memcpy(m_last, colour, 6);
}

template <class Coder>
void Rgb12V1Codec::code(Coder& coder, const std::uint8_t* in, std::uint8_t* out) {
  unsigned used = 0;
  if constexpr (Coder::kEncoding) {
    for (unsigned b = 0; b < 6; ++b) {
      used |= (in[b] != m_last[b] ? 1U : 0U) << b;
    }
  }
  used = coder.symbol(m_byteUsed, used);
  // Bytes in record order (red low, red high, green low, ...), context = byte index.
  for (unsigned b = 0; b < 6; ++b) {
    if (used & (1U << b)) {
      m_last[b] =
          static_cast<std::uint8_t>(m_byte.code(coder, m_last[b], in == nullptr ? 0 : in[b], b));
    }
  }
  if constexpr (!Coder::kEncoding) {
    std::memcpy(out, m_last, 6);
  }
}

ByteV1Codec::ByteV1Codec(std::size_t count, bool withDecoderTables)
    : m_byte(8, static_cast<unsigned>(count), withDecoderTables), m_last(count, 0) {}

void ByteV1Codec::start(const std::uint8_t* bytes) {
  m_byte.reset();
  std::memcpy(m_last.data(), bytes, m_last.size());
}

template <class Coder>
void ByteV1Codec::code(Coder& coder, const std::uint8_t* in, std::uint8_t* out) {
  for (std::size_t b = 0; b < m_last.size(); ++b) {
    m_last[b] = static_cast<std::uint8_t>(
        m_byte.code(coder, m_last[b], in == nullptr ? 0 : in[b], static_cast<unsigned>(b)));
  }
  if constexpr (!Coder::kEncoding) {
    std::memcpy(out, m_last.data(), m_last.size());
  }
}

template <class Coder>
PointwiseV1Items<Coder>::PointwiseV1Items(const LaszipVlr& vlr) : m_point(!Coder::kEncoding) {
  std::size_t offset = Point10V1Codec::kSize;
  for (const auto& item : vlr.items) {
    if (item.type == ItemType::GpsTime11) {
      m_gpsTime.emplace(!Coder::kEncoding);
      m_gpsOffset = offset;
    } else if (item.type == ItemType::Rgb12) {
      m_rgb.emplace(!Coder::kEncoding);
      m_rgbOffset = offset;
    } else if (item.type == ItemType::Byte) {
      m_bytes.emplace(item.size, !Coder::kEncoding);
      m_byteOffset = offset;
    }
    if (item.type != ItemType::Point10) {
      offset += item.size;
    }
  }
}

template <class Coder>
void PointwiseV1Items<Coder>::start(const std::uint8_t* record) {
  m_point.start(record);
  if (m_gpsTime) {
    m_gpsTime->start(loadLittle<std::uint64_t>(record + m_gpsOffset));
  }
  if (m_rgb) {
    m_rgb->start(record + m_rgbOffset);
  }
  if (m_bytes) {
    m_bytes->start(record + m_byteOffset);
  }
}

template <class Coder>
void PointwiseV1Items<Coder>::code(Coder& coder, const std::uint8_t* in, std::uint8_t* out) {
  // Encoding has no output record, decoding no input.
  const auto at = [](auto* record, std::size_t offset) {
    return record == nullptr ? nullptr : record + offset;
  };
  m_point.code(coder, in, out);
  if (m_gpsTime) {
    const std::uint64_t time =
        m_gpsTime->code(coder, in == nullptr ? 0 : loadLittle<std::uint64_t>(in + m_gpsOffset));
    if constexpr (!Coder::kEncoding) {
      storeLittle<std::uint64_t>(out + m_gpsOffset, time);
    }
  }
  if (m_rgb) {
    m_rgb->code(coder, at(in, m_rgbOffset), at(out, m_rgbOffset));
  }
  if (m_bytes) {
    m_bytes->code(coder, at(in, m_byteOffset), at(out, m_byteOffset));
  }
}

template class PointwiseV1Items<ArithmeticDecoder>;
template class PointwiseV1Items<ArithmeticEncoder>;

}  // namespace lidarscope::core::io::laz
