#pragma once
// LASzip's POINT14 item, version 3: the 30 standard bytes of LAS point formats 6-10, coded in nine
// layers (x and y with the return numbers, z, classification, flags, intensity, scan angle, user
// data, point source, GPS time) so that a reader can skip what it does not need. Every attribute
// is predicted within a context per scanner channel (four).

#include <array>
#include <cstdint>
#include <vector>

#include "core/io/laz/ArithmeticModel.h"
#include "core/io/laz/CodedLayer.h"
#include "core/io/laz/GpsTimeCodec.h"
#include "core/io/laz/IntegerCoder.h"
#include "core/io/laz/StreamingMedian5.h"

namespace lidarscope::core::io::laz {

template <class Coder>
class Point14Codec {
 public:
  static constexpr std::size_t kSize = 30;
  static constexpr std::size_t kLayers = 9;

  Point14Codec();

  /// Starts a chunk whose first point (stored raw) is `record`.
  void start(const std::uint8_t* record);
  /// Codes the next point: `record` is read when encoding; decoding leaves the point for store().
  void code(const std::uint8_t* record);
  void store(std::uint8_t* record) const noexcept;
  /// Scanner channel of the last point: the context of the companion items (colour, extra bytes).
  unsigned channel() const noexcept { return m_lastChannel; }

  std::array<CodedLayer<Coder>, kLayers>& layers() noexcept { return m_layers; }

 private:
  struct Point {
    std::int32_t x = 0, y = 0, z = 0;
    std::uint16_t intensity = 0;
    std::uint8_t returnNumber = 0, numberOfReturns = 0;
    std::uint8_t flags = 0;  // class flags (bits 0-3), scan direction (4), edge of flight line (5)
    std::uint8_t channel = 0;
    std::uint8_t classification = 0;
    std::uint8_t userData = 0;
    std::int16_t scanAngle = 0;
    std::uint16_t pointSourceId = 0;
    std::uint64_t gpsTime = 0;  // the double's bits
  };
  static Point load(const std::uint8_t* record) noexcept;

  struct Context {
    Context();
    void startFrom(const Point& point);
    bool used = false;
    Point last;
    std::uint16_t lastIntensity[8] = {};
    std::int32_t lastZ[8] = {};
    StreamingMedian5 xDiffMedian[12];
    StreamingMedian5 yDiffMedian[12];
    bool gpsTimeChanged = false;
    std::vector<ArithmeticModel> changedValues;  // by the last point's return and time change
    ArithmeticModel scannerChannel;
    ArithmeticModel returnNumberGpsSame;
    LazyModels numberOfReturns;
    LazyModels returnNumber;
    LazyModels classification;
    LazyModels flags;
    LazyModels userData;
    IntegerCoder dx, dy, z, intensity, scanAngle, pointSourceId;
    GpsTimeCodec gpsTime;
  };

  std::array<CodedLayer<Coder>, kLayers> m_layers;
  std::array<Context, 4> m_contexts;
  unsigned m_lastChannel = 0;
  Point m_out;
};

}  // namespace lidarscope::core::io::laz
