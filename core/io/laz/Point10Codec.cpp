#include "core/io/laz/Point10Codec.h"

#include <cstring>

#include "core/io/LittleEndian.h"
#include "core/io/laz/ArithmeticDecoder.h"
#include "core/io/laz/ArithmeticEncoder.h"

namespace lidarscope::core::io::laz {

namespace {

// Context of x and y by return r of n returns; the table also separates files that number
// returns from 0 or swap r and n (the format's own table).
constexpr std::uint8_t kReturnMap[8][8] = {
    {15, 14, 13, 12, 11, 10, 9, 8},  {14, 0, 1, 3, 6, 10, 10, 9},
    {13, 1, 2, 4, 7, 11, 11, 10},    {12, 3, 4, 5, 8, 12, 12, 11},
    {11, 6, 7, 8, 9, 13, 13, 12},    {10, 10, 11, 12, 13, 14, 14, 13},
    {9, 10, 11, 12, 13, 14, 15, 14}, {8, 9, 10, 11, 12, 13, 14, 15}};
// Context of z: how far the return is from the last one, |n - r|.
constexpr std::uint8_t kReturnLevel[8][8] = {{0, 1, 2, 3, 4, 5, 6, 7}, {1, 0, 1, 2, 3, 4, 5, 6},
                                             {2, 1, 0, 1, 2, 3, 4, 5}, {3, 2, 1, 0, 1, 2, 3, 4},
                                             {4, 3, 2, 1, 0, 1, 2, 3}, {5, 4, 3, 2, 1, 0, 1, 2},
                                             {6, 5, 4, 3, 2, 1, 0, 1}, {7, 6, 5, 4, 3, 2, 1, 0}};

}  // namespace

Point10Codec::Point10Codec(bool withDecoderTables)
    : m_changedValues(64, withDecoderTables),
      m_scanAngle{ArithmeticModel(256, withDecoderTables), ArithmeticModel(256, withDecoderTables)},
      m_returnsByLast(256, 256, withDecoderTables),
      m_classByLast(256, 256, withDecoderTables),
      m_userDataByLast(256, 256, withDecoderTables),
      m_intensity(16, 4, withDecoderTables),
      m_pointSourceId(16, 1, withDecoderTables),
      m_dx(32, 2, withDecoderTables),
      m_dy(32, 22, withDecoderTables),
      m_z(32, 20, withDecoderTables) {}

Point10Codec::Point Point10Codec::load(const std::uint8_t* record) noexcept {
  Point p;
  p.x = loadLittle<std::int32_t>(record);
  p.y = loadLittle<std::int32_t>(record + 4);
  p.z = loadLittle<std::int32_t>(record + 8);
  p.intensity = loadLittle<std::uint16_t>(record + 12);
  p.returns = record[14];
  p.classification = record[15];
  p.scanAngle = record[16];
  p.userData = record[17];
  p.pointSourceId = loadLittle<std::uint16_t>(record + 18);
  return p;
}

void Point10Codec::store(std::uint8_t* record) const noexcept {
  storeLittle(record, m_last.x);
  storeLittle(record + 4, m_last.y);
  storeLittle(record + 8, m_last.z);
  storeLittle(record + 12, m_last.intensity);
  record[14] = m_last.returns;
  record[15] = m_last.classification;
  record[16] = m_last.scanAngle;
  record[17] = m_last.userData;
  storeLittle(record + 18, m_last.pointSourceId);
}

void Point10Codec::start(const std::uint8_t* record) {
  m_last = load(record);
  // The format predicts the first intensity of each return from 0, not from the raw point.
  m_last.intensity = 0;
  for (auto& v : m_lastIntensity) {
    v = 0;
  }
  for (auto& v : m_lastHeight) {
    v = 0;
  }
  for (int i = 0; i < 16; ++i) {
    m_xDiffMedian[i].reset();
    m_yDiffMedian[i].reset();
  }
  m_changedValues.reset();
  m_scanAngle[0].reset();
  m_scanAngle[1].reset();
  m_returnsByLast.reset();
  m_classByLast.reset();
  m_userDataByLast.reset();
  m_intensity.reset();
  m_pointSourceId.reset();
  m_dx.reset();
  m_dy.reset();
  m_z.reset();
}

template <class Coder>
void Point10Codec::code(Coder& coder, const std::uint8_t* record) {
  Point item;
  unsigned changed = 0;
  if constexpr (Coder::kEncoding) {
    item = load(record);
    const unsigned m = kReturnMap[(item.returns >> 3) & 7][item.returns & 7];
    changed = (unsigned{item.returns != m_last.returns} << 5) |
              (unsigned{item.intensity != m_lastIntensity[m]} << 4) |
              (unsigned{item.classification != m_last.classification} << 3) |
              (unsigned{item.scanAngle != m_last.scanAngle} << 2) |
              (unsigned{item.userData != m_last.userData} << 1) |
              unsigned{item.pointSourceId != m_last.pointSourceId};
  }
  changed = coder.symbol(m_changedValues, changed);
  if (changed & 32U) {
    m_last.returns =
        static_cast<std::uint8_t>(coder.symbol(m_returnsByLast[m_last.returns], item.returns));
  }
  const unsigned r = m_last.returns & 7U;
  const unsigned n = (m_last.returns >> 3) & 7U;
  const unsigned m = kReturnMap[n][r];
  const unsigned l = kReturnLevel[n][r];
  if (changed & 16U) {
    m_last.intensity = static_cast<std::uint16_t>(
        m_intensity.code(coder, m_lastIntensity[m], item.intensity, m < 3 ? m : 3));
    m_lastIntensity[m] = m_last.intensity;
  } else {
    m_last.intensity = m_lastIntensity[m];
  }
  if (changed & 8U) {
    m_last.classification = static_cast<std::uint8_t>(
        coder.symbol(m_classByLast[m_last.classification], item.classification));
  }
  if (changed & 4U) {
    const unsigned scanDirection = (m_last.returns >> 6) & 1U;
    const unsigned delta = coder.symbol(
        m_scanAngle[scanDirection], static_cast<std::uint8_t>(item.scanAngle - m_last.scanAngle));
    m_last.scanAngle = static_cast<std::uint8_t>(m_last.scanAngle + delta);
  }
  if (changed & 2U) {
    m_last.userData =
        static_cast<std::uint8_t>(coder.symbol(m_userDataByLast[m_last.userData], item.userData));
  }
  if (changed & 1U) {
    m_last.pointSourceId = static_cast<std::uint16_t>(
        m_pointSourceId.code(coder, m_last.pointSourceId, item.pointSourceId, 0));
  }
  const unsigned single = n == 1 ? 1U : 0U;
  // x, y, z differences wrap mod 2^32 as the format's 32-bit arithmetic does.
  const auto wrapDiff = [](std::int32_t a, std::int32_t b) {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) - static_cast<std::uint32_t>(b));
  };
  const auto wrapAdd = [](std::int32_t a, std::int32_t b) {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) + static_cast<std::uint32_t>(b));
  };
  std::int32_t diff =
      m_dx.code(coder, m_xDiffMedian[m].median(), wrapDiff(item.x, m_last.x), single);
  m_last.x = wrapAdd(m_last.x, diff);
  m_xDiffMedian[m].add(diff);
  unsigned kBits = m_dx.k();
  diff = m_dy.code(coder, m_yDiffMedian[m].median(), wrapDiff(item.y, m_last.y),
                   single + (kBits < 20 ? (kBits & ~1U) : 20U));
  m_last.y = wrapAdd(m_last.y, diff);
  m_yDiffMedian[m].add(diff);
  kBits = (m_dx.k() + m_dy.k()) / 2;
  m_last.z = m_z.code(coder, m_lastHeight[l], item.z, single + (kBits < 18 ? (kBits & ~1U) : 18U));
  m_lastHeight[l] = m_last.z;
}

template void Point10Codec::code(ArithmeticDecoder&, const std::uint8_t*);
template void Point10Codec::code(ArithmeticEncoder&, const std::uint8_t*);

}  // namespace lidarscope::core::io::laz
