#include "core/io/laz/Point14Codec.h"

#include <algorithm>
#include <cstring>

#include "core/io/LittleEndian.h"

namespace lidarscope::core::io::laz {

namespace {

// Context of x and y by number of returns n (row) and return r (column): the format's table.
constexpr std::uint8_t kReturnMap[16][16] = {{0, 1, 2, 3, 4, 5, 3, 4, 4, 5, 5, 5, 5, 5, 5, 5},
                                             {1, 0, 1, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3},
                                             {2, 1, 2, 4, 4, 4, 4, 4, 4, 4, 4, 3, 3, 3, 3, 3},
                                             {3, 3, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4},
                                             {4, 3, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4},
                                             {5, 3, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4},
                                             {3, 3, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4, 4},
                                             {4, 3, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4, 4},
                                             {4, 3, 4, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4, 4},
                                             {5, 3, 4, 4, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4, 4},
                                             {5, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 4, 4, 4, 4, 4},
                                             {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 4, 4, 4},
                                             {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 4, 4},
                                             {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 4},
                                             {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5},
                                             {5, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5}};

// Context of z: |n - r|, at most 7.
constexpr unsigned returnLevel(unsigned n, unsigned r) {
  const unsigned level = n > r ? n - r : r - n;
  return level < 7 ? level : 7;
}

}  // namespace

template <class Coder>
Point14Codec<Coder>::Context::Context()
    : changedValues(8, ArithmeticModel(128, !Coder::kEncoding)),
      scannerChannel(3, !Coder::kEncoding),
      returnNumberGpsSame(13, !Coder::kEncoding),
      numberOfReturns(16, 16, !Coder::kEncoding),
      returnNumber(16, 16, !Coder::kEncoding),
      classification(64, 256, !Coder::kEncoding),
      flags(64, 64, !Coder::kEncoding),
      userData(64, 256, !Coder::kEncoding),
      dx(32, 2, !Coder::kEncoding),
      dy(32, 22, !Coder::kEncoding),
      z(32, 20, !Coder::kEncoding),
      intensity(16, 4, !Coder::kEncoding),
      scanAngle(16, 2, !Coder::kEncoding),
      pointSourceId(16, 1, !Coder::kEncoding),
      gpsTime(false, !Coder::kEncoding) {}

template <class Coder>
void Point14Codec<Coder>::Context::startFrom(const Point& point) {
  used = true;
  last = point;
  for (auto& v : lastIntensity) {
    v = point.intensity;
  }
  for (auto& v : lastZ) {
    v = point.z;
  }
  for (int i = 0; i < 12; ++i) {
    xDiffMedian[i].reset();
    yDiffMedian[i].reset();
  }
  gpsTimeChanged = false;
  for (auto& model : changedValues) {
    model.reset();
  }
  scannerChannel.reset();
  returnNumberGpsSame.reset();
  numberOfReturns.reset();
  returnNumber.reset();
  classification.reset();
  flags.reset();
  userData.reset();
  dx.reset();
  dy.reset();
  z.reset();
  intensity.reset();
  scanAngle.reset();
  pointSourceId.reset();
  gpsTime.start(point.gpsTime);
}

template <class Coder>
Point14Codec<Coder>::Point14Codec() = default;

template <class Coder>
typename Point14Codec<Coder>::Point Point14Codec<Coder>::load(const std::uint8_t* record) noexcept {
  Point p;
  p.x = loadLittle<std::int32_t>(record);
  p.y = loadLittle<std::int32_t>(record + 4);
  p.z = loadLittle<std::int32_t>(record + 8);
  p.intensity = loadLittle<std::uint16_t>(record + 12);
  p.returnNumber = record[14] & 0x0FU;
  p.numberOfReturns = record[14] >> 4;
  p.flags = static_cast<std::uint8_t>((record[15] & 0x0FU) | ((record[15] >> 2) & 0x30U));
  p.channel = (record[15] >> 4) & 0x03U;
  p.classification = record[16];
  p.userData = record[17];
  p.scanAngle = loadLittle<std::int16_t>(record + 18);
  p.pointSourceId = loadLittle<std::uint16_t>(record + 20);
  p.gpsTime = loadLittle<std::uint64_t>(record + 22);
  return p;
}

template <class Coder>
void Point14Codec<Coder>::store(std::uint8_t* record) const noexcept {
  const Point& p = m_out;
  storeLittle(record, p.x);
  storeLittle(record + 4, p.y);
  storeLittle(record + 8, p.z);
  storeLittle(record + 12, p.intensity);
  record[14] = static_cast<std::uint8_t>(p.returnNumber | (p.numberOfReturns << 4));
  record[15] =
      static_cast<std::uint8_t>((p.flags & 0x0FU) | (p.channel << 4) | ((p.flags & 0x30U) << 2));
  record[16] = p.classification;
  record[17] = p.userData;
  storeLittle(record + 18, p.scanAngle);
  storeLittle(record + 20, p.pointSourceId);
  storeLittle(record + 22, p.gpsTime);
}

template <class Coder>
void Point14Codec<Coder>::start(const std::uint8_t* record) {
  for (auto& context : m_contexts) {
    context.used = false;
  }
  m_out = load(record);
  m_lastChannel = m_out.channel;
  m_contexts[m_lastChannel].startFrom(m_out);
  for (std::size_t i = 0; i < kLayers; ++i) {
    // x/y and z are written even when constant.
    m_layers[i].startEncoding(i < 2);
  }
}

template <class Coder>
void Point14Codec<Coder>::code(const std::uint8_t* record) {
  constexpr bool kEncoding = Coder::kEncoding;
  Point item;
  if constexpr (kEncoding) {
    item = load(record);
  }
  auto& xy = m_layers[0].coder;
  Context& prev = m_contexts[m_lastChannel];
  // The changed-values model: by whether the last point was a first and a last return, and
  // whether its time changed.
  const unsigned lpr = unsigned{prev.last.returnNumber == 1} |
                       (unsigned{prev.last.returnNumber >= prev.last.numberOfReturns} << 1) |
                       (unsigned{prev.gpsTimeChanged} << 2);
  unsigned changed = 0;
  if constexpr (kEncoding) {
    // The point is compared with the last point of its own channel (or, for a channel not seen
    // yet in this chunk, with the last point): the decoder starts a new channel from that.
    Context& own = m_contexts[item.channel];
    const Point& old = own.used ? own.last : prev.last;
    const unsigned lastR = old.returnNumber;
    const unsigned r = item.returnNumber;
    const bool increments = r == ((lastR + 1) % 16);
    const bool decrements = r == ((lastR + 15) % 16);
    const bool misc = r != lastR && !increments && !decrements;
    changed = unsigned{increments || misc} | (unsigned{decrements || misc} << 1) |
              (unsigned{item.numberOfReturns != old.numberOfReturns} << 2) |
              (unsigned{item.scanAngle != old.scanAngle} << 3) |
              (unsigned{item.gpsTime != old.gpsTime} << 4) |
              (unsigned{item.pointSourceId != old.pointSourceId} << 5) |
              (unsigned{item.channel != m_lastChannel} << 6);
  }
  changed = xy.symbol(prev.changedValues[lpr], changed);
  unsigned channel = m_lastChannel;
  if (changed & 64U) {
    const unsigned step = xy.symbol(prev.scannerChannel, (item.channel + 3 - m_lastChannel) % 4);
    channel = (m_lastChannel + step + 1) % 4;
  }
  Context& c = m_contexts[channel];
  if (!c.used) {
    c.startFrom(prev.last);
  }
  c.last.channel = static_cast<std::uint8_t>(channel);
  const bool gpsChanged = (changed & 16U) != 0;

  unsigned n = c.last.numberOfReturns;
  if (changed & 4U) {
    n = xy.symbol(c.numberOfReturns[n], item.numberOfReturns);
    c.last.numberOfReturns = static_cast<std::uint8_t>(n);
  }
  unsigned r = c.last.returnNumber;
  const bool plus = (changed & 1U) != 0;
  const bool minus = (changed & 2U) != 0;
  if (plus && !minus) {
    r = (r + 1) % 16;
  } else if (minus && !plus) {
    r = (r + 15) % 16;
  } else if (plus && minus) {
    if (gpsChanged) {
      r = xy.symbol(c.returnNumber[r], item.returnNumber);
    } else {
      r = (r + xy.symbol(c.returnNumberGpsSame, (item.returnNumber + 32 - r - 2) % 16) + 2) % 16;
    }
  }
  c.last.returnNumber = static_cast<std::uint8_t>(r);

  const unsigned single = n == 1 ? 1U : 0U;
  const auto wrapDiff = [](std::int32_t a, std::int32_t b) {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) - static_cast<std::uint32_t>(b));
  };
  const auto wrapAdd = [](std::int32_t a, std::int32_t b) {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) + static_cast<std::uint32_t>(b));
  };
  const unsigned xyContext = (unsigned{kReturnMap[n][r]} << 1) | unsigned{gpsChanged};
  std::int32_t diff =
      c.dx.code(xy, c.xDiffMedian[xyContext].median(), wrapDiff(item.x, c.last.x), single);
  c.last.x = wrapAdd(c.last.x, diff);
  c.xDiffMedian[xyContext].add(diff);
  unsigned kBits = std::min(c.dx.k(), 20U) & ~1U;
  diff =
      c.dy.code(xy, c.yDiffMedian[xyContext].median(), wrapDiff(item.y, c.last.y), kBits | single);
  c.last.y = wrapAdd(c.last.y, diff);
  c.yDiffMedian[xyContext].add(diff);

  if (auto& layer = m_layers[1]; layer.present) {
    kBits = std::min((c.dx.k() + c.dy.k()) / 2, 18U) & ~1U;
    const unsigned level = returnLevel(n, r);
    c.last.z = c.z.code(layer.coder, c.lastZ[level], item.z, kBits | single);
    c.lastZ[level] = c.last.z;
  }
  if (auto& layer = m_layers[2]; layer.present) {
    const unsigned context = unsigned{r == 1 && r >= n} | ((c.last.classification & 0x1FU) << 1);
    layer.note(item.classification != c.last.classification);
    c.last.classification = static_cast<std::uint8_t>(
        layer.coder.symbol(c.classification[context], item.classification));
  }
  if (auto& layer = m_layers[3]; layer.present) {
    layer.note(item.flags != c.last.flags);
    c.last.flags = static_cast<std::uint8_t>(layer.coder.symbol(c.flags[c.last.flags], item.flags));
  }
  if (auto& layer = m_layers[4]; layer.present) {
    const unsigned context =
        unsigned{gpsChanged} | (unsigned{r >= n} << 1) | (unsigned{r == 1} << 2);
    layer.note(item.intensity != c.last.intensity);
    c.last.intensity = static_cast<std::uint16_t>(
        c.intensity.code(layer.coder, c.lastIntensity[context], item.intensity, context >> 1));
    c.lastIntensity[context] = c.last.intensity;
  }
  if (changed & 8U) {
    auto& layer = m_layers[5];
    layer.note(true);
    c.last.scanAngle = static_cast<std::int16_t>(
        c.scanAngle.code(layer.coder, c.last.scanAngle, item.scanAngle, gpsChanged ? 1 : 0));
  }
  if (auto& layer = m_layers[6]; layer.present) {
    layer.note(item.userData != c.last.userData);
    c.last.userData = static_cast<std::uint8_t>(
        layer.coder.symbol(c.userData[c.last.userData / 4U], item.userData));
  }
  if (changed & 32U) {
    auto& layer = m_layers[7];
    layer.note(true);
    c.last.pointSourceId = static_cast<std::uint16_t>(
        c.pointSourceId.code(layer.coder, c.last.pointSourceId, item.pointSourceId, 0));
  }
  if (gpsChanged) {
    auto& layer = m_layers[8];
    layer.note(true);
    c.last.gpsTime = c.gpsTime.code(layer.coder, item.gpsTime);
  }
  c.gpsTimeChanged = gpsChanged;
  m_lastChannel = channel;
  if constexpr (!kEncoding) {
    m_out = c.last;
  }
}

template class Point14Codec<ArithmeticDecoder>;
template class Point14Codec<ArithmeticEncoder>;

}  // namespace lidarscope::core::io::laz
