#pragma once
// LASzip's POINT10 item, version 2: the 20 standard bytes of LAS point formats 0-5. Which of the
// attribute bytes changed is one symbol; x and y are coded as differences from the median of the
// last five differences of points with the same return (r of n), z against the last z of the same
// return level, each in contexts chosen by the previous coordinate's bit length.

#include <cstdint>

#include "core/io/laz/ArithmeticModel.h"
#include "core/io/laz/IntegerCoder.h"
#include "core/io/laz/StreamingMedian5.h"

namespace lidarscope::core::io::laz {

class Point10Codec {
 public:
  static constexpr std::size_t kSize = 20;

  explicit Point10Codec(bool withDecoderTables);

  /// Starts a chunk whose first point (stored raw) is `record`.
  void start(const std::uint8_t* record);
  /// Codes the next point: `record` is read when encoding; decoding leaves the point in last().
  template <class Coder>
  void code(Coder& coder, const std::uint8_t* record);
  /// Writes the last point coded in LAS layout.
  void store(std::uint8_t* record) const noexcept;

 private:
  struct Point {
    std::int32_t x = 0, y = 0, z = 0;
    std::uint16_t intensity = 0;
    std::uint8_t returns = 0;         // return number, number of returns, scan direction, edge
    std::uint8_t classification = 0;  // class and its flags, as one byte
    std::uint8_t scanAngle = 0;
    std::uint8_t userData = 0;
    std::uint16_t pointSourceId = 0;
  };
  static Point load(const std::uint8_t* record) noexcept;

  Point m_last;
  std::uint16_t m_lastIntensity[16] = {};
  std::int32_t m_lastHeight[8] = {};
  StreamingMedian5 m_xDiffMedian[16];
  StreamingMedian5 m_yDiffMedian[16];

  ArithmeticModel m_changedValues;
  ArithmeticModel m_scanAngle[2];
  LazyModels m_returnsByLast;
  LazyModels m_classByLast;
  LazyModels m_userDataByLast;
  IntegerCoder m_intensity;
  IntegerCoder m_pointSourceId;
  IntegerCoder m_dx;
  IntegerCoder m_dy;
  IntegerCoder m_z;
};

}  // namespace lidarscope::core::io::laz
