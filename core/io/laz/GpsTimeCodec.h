#pragma once
// LASzip's GPS time coder (GPSTIME11 version 2; the same scheme inside POINT14 version 3). Times
// are coded as 64-bit integers (the double's bits): the difference from the last time of one of
// four sequences, as a multiple of that sequence's last difference plus a correction; a jump too
// large for 32 bits starts a new sequence with the full value.
//
// The two versions differ only in their symbols: version 2 has an "unchanged" symbol in both
// models, version 3 (which flags a change elsewhere) has not, so its later symbols are one lower.

#include <cstdint>

#include "core/io/laz/ArithmeticModel.h"
#include "core/io/laz/IntegerCoder.h"

namespace lidarscope::core::io::laz {

class GpsTimeCodec {
 public:
  /// hasUnchangedSymbol: true for GPSTIME11 v2, false inside POINT14 v3.
  GpsTimeCodec(bool hasUnchangedSymbol, bool withDecoderTables);

  /// Starts a chunk (or a scanner channel's context) from this time's bits.
  void start(std::uint64_t timeBits);
  /// Encoder: codes the time's bits. Decoder: decodes them (argument ignored). Returns the bits.
  template <class Coder>
  std::uint64_t code(Coder& coder, std::uint64_t timeBits);

  std::uint64_t last() const noexcept { return static_cast<std::uint64_t>(m_time[m_last]); }

 private:
  template <class Coder>
  void encode(Coder& coder, std::int64_t time);
  template <class Coder>
  void decode(Coder& coder);
  /// A symbol in version 3 numbering as this version numbers it (version 2's unchanged symbol
  /// comes before it).
  unsigned shifted(unsigned symbolV3) const noexcept { return symbolV3 + m_unchanged; }
  void countExtreme(std::int32_t diff) noexcept;

  unsigned m_unchanged;  // 1 with the unchanged symbol, else 0
  ArithmeticModel m_multi;
  ArithmeticModel m_zeroDiff;
  IntegerCoder m_diff;
  unsigned m_last = 0;
  unsigned m_next = 0;
  std::int64_t m_time[4] = {};
  std::int32_t m_lastDiff[4] = {};
  std::int32_t m_extremeCount[4] = {};
};

}  // namespace lidarscope::core::io::laz
