#pragma once
// LASzip's first item versions (v1) for LAS point formats 0-3: POINT10, GPSTIME11, RGB12 and BYTE
// as LASzip 1.x wrote them (and still does on request). Simpler than version 2: x and y are
// predicted from the median of the last three differences whatever the return, z from the last z,
// the attribute bytes from their last values, and a colour or extra byte is an integer difference
// from its last value. Only reading them is needed (LidarScope writes version 2); the encoder half
// exists because it is the same code and lets tests compare bytes with LASzip's own v1 output.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/io/laz/ArithmeticModel.h"
#include "core/io/laz/IntegerCoder.h"
#include "core/io/laz/LaszipVlr.h"

namespace lidarscope::core::io::laz {

class Point10V1Codec {
 public:
  static constexpr std::size_t kSize = 20;
  explicit Point10V1Codec(bool withDecoderTables);

  void start(const std::uint8_t* record);
  /// Encoding reads `in`; decoding writes the point to `out`.
  template <class Coder>
  void code(Coder& coder, const std::uint8_t* in, std::uint8_t* out);

 private:
  std::uint8_t m_last[kSize] = {};
  std::int32_t m_lastXDiff[3] = {};
  std::int32_t m_lastYDiff[3] = {};
  unsigned m_nextDiff = 0;

  ArithmeticModel m_changedValues;
  LazyModels m_returnsByLast;
  LazyModels m_classByLast;
  LazyModels m_userDataByLast;
  IntegerCoder m_dx;
  IntegerCoder m_dy;
  IntegerCoder m_z;
  IntegerCoder m_intensity;
  IntegerCoder m_scanAngle;
  IntegerCoder m_pointSourceId;
};

class GpsTime11V1Codec {
 public:
  explicit GpsTime11V1Codec(bool withDecoderTables);

  void start(std::uint64_t timeBits);
  /// Encoder: codes the time's bits. Decoder: decodes them (argument ignored). Returns the bits.
  template <class Coder>
  std::uint64_t code(Coder& coder, std::uint64_t timeBits);

 private:
  ArithmeticModel m_multi;
  ArithmeticModel m_zeroDiff;
  IntegerCoder m_diff;
  std::int64_t m_time = 0;
  std::int32_t m_lastDiff = 0;
  std::int32_t m_extremeCount = 0;
};

/// The three 16-bit channels as six bytes, each coded against its last value when it changed.
class Rgb12V1Codec {
 public:
  explicit Rgb12V1Codec(bool withDecoderTables);
  void start(const std::uint8_t* colour);
  template <class Coder>
  void code(Coder& coder, const std::uint8_t* in, std::uint8_t* out);

 private:
  ArithmeticModel m_byteUsed;
  IntegerCoder m_byte;
  std::uint8_t m_last[6] = {};
};

/// Extra bytes: each byte an integer difference from its last value, in a context of its own.
class ByteV1Codec {
 public:
  ByteV1Codec(std::size_t count, bool withDecoderTables);
  void start(const std::uint8_t* bytes);
  template <class Coder>
  void code(Coder& coder, const std::uint8_t* in, std::uint8_t* out);

 private:
  IntegerCoder m_byte;
  std::vector<std::uint8_t> m_last;
};

/// Formats 0-3 in version 1: POINT10, then GPSTIME11, RGB12 and BYTE as present, on one coder.
template <class Coder>
class PointwiseV1Items {
 public:
  explicit PointwiseV1Items(const LaszipVlr& vlr);
  void start(const std::uint8_t* record);
  /// Encoding reads `in`; decoding writes `out`.
  void code(Coder& coder, const std::uint8_t* in, std::uint8_t* out);

 private:
  Point10V1Codec m_point;
  std::optional<GpsTime11V1Codec> m_gpsTime;
  std::size_t m_gpsOffset = 0;
  std::optional<Rgb12V1Codec> m_rgb;
  std::size_t m_rgbOffset = 0;
  std::optional<ByteV1Codec> m_bytes;
  std::size_t m_byteOffset = 0;
};

}  // namespace lidarscope::core::io::laz
