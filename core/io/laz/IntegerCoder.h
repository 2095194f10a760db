#pragma once
// LASzip's integer compressor: codes an integer as its difference from a prediction. The
// difference's bit length k is coded first (with a model per context), then the difference within
// the 2^(k-1) values of that length: its high bits with a model per k, the rest raw. k of the last
// value is exposed, since the point codecs pick the next coordinate's context from it.

#include <cstdint>
#include <vector>

#include "core/io/laz/ArithmeticModel.h"

namespace lidarscope::core::io::laz {

class IntegerCoder {
 public:
  /// bits: width of the values (32, or 16 for values that wrap mod 2^16); contexts: how many
  /// models for k; bitsHigh: the high bits coded with a model, the others raw.
  IntegerCoder(unsigned bits, unsigned contexts, bool withDecoderTables, unsigned bitsHigh = 8);

  /// Back to the initial models (a chunk starts afresh).
  void reset();

  /// Codes `real` (encoder) or decodes it (decoder) against `predicted`; returns the value.
  template <class Coder>
  [[gnu::always_inline]] std::int32_t code(Coder& coder, std::int32_t predicted, std::int32_t real,
                                           unsigned context) {
    if constexpr (Coder::kEncoding) {
      std::int64_t corrector = static_cast<std::int64_t>(real) - predicted;
      if (corrector < m_correctorMin) {
        corrector += m_correctorRange;
      } else if (corrector > m_correctorMax) {
        corrector -= m_correctorRange;
      }
      writeCorrector(coder, static_cast<std::int32_t>(corrector), m_kModels[context]);
      return real;
    } else {
      // predicted + corrector wrapped into [0, 2^bits): the range is a power of two, so a mask
      // does what LASzip's add-or-subtract of the range does, without a branch on the sign.
      const std::uint32_t value =
          static_cast<std::uint32_t>(predicted) +
          static_cast<std::uint32_t>(readCorrector(coder, m_kModels[context]));
      return static_cast<std::int32_t>(value & m_valueMask);
    }
  }

  /// Bit length of the last difference coded.
  unsigned k() const noexcept { return m_k; }

 private:
  template <class Coder>
  void writeCorrector(Coder& coder, std::int32_t c, ArithmeticModel& kModel) {
    // k: the bit length of c's magnitude (c <= 0 counts -c, c > 0 counts c - 1).
    std::uint32_t magnitude =
        c <= 0 ? 0U - static_cast<std::uint32_t>(c) : static_cast<std::uint32_t>(c) - 1U;
    m_k = 0;
    while (magnitude != 0) {
      magnitude >>= 1;
      ++m_k;
    }
    coder.symbol(kModel, m_k);
    if (m_k == 0) {
      coder.bit(m_zeroModel, static_cast<unsigned>(c));
      return;
    }
    if (m_k >= 32) {
      return;  // the one value of 32 bits, the corrector's minimum
    }
    // c into [0, 2^k): negative values below 2^(k-1), positive ones above.
    const std::int64_t span = (std::int64_t{1} << m_k) - 1;
    const auto offset = static_cast<std::uint32_t>(c < 0 ? c + span : std::int64_t{c} - 1);
    if (m_k <= m_bitsHigh) {
      coder.symbol(m_correctorModels[m_k - 1], offset);
    } else {
      const unsigned rawBits = m_k - m_bitsHigh;
      const std::uint32_t low = offset & ((1U << rawBits) - 1);
      coder.symbol(m_correctorModels[m_k - 1], offset >> rawBits);
      coder.bits(rawBits, low);
    }
  }

  template <class Coder>
  [[gnu::always_inline]] std::int32_t readCorrector(Coder& coder, ArithmeticModel& kModel) {
    m_k = coder.symbol(kModel);
    if (m_k == 0) {
      return static_cast<std::int32_t>(coder.bit(m_zeroModel));
    }
    if (m_k >= 32) {
      return m_correctorMin;
    }
    std::uint32_t c;
    if (m_k <= m_bitsHigh) {
      c = coder.symbol(m_correctorModels[m_k - 1]);
    } else {
      const unsigned rawBits = m_k - m_bitsHigh;
      c = coder.symbol(m_correctorModels[m_k - 1]);
      c = (c << rawBits) | coder.bits(rawBits);
    }
    // Back from [0, 2^k) to the signed difference (a select: the sign is data).
    const std::int64_t positive = std::int64_t{c} + 1;
    const std::int64_t negative = std::int64_t{c} - ((std::int64_t{1} << m_k) - 1);
    return static_cast<std::int32_t>(c >= (1U << (m_k - 1)) ? positive : negative);
  }

  unsigned m_bitsHigh;
  std::int64_t m_correctorRange;  // 2^bits, or 0 for 32-bit values
  std::int32_t m_correctorMin;
  std::int32_t m_correctorMax;
  std::uint32_t m_valueMask;                       // 2^bits - 1 (all ones for 32-bit values)
  std::vector<ArithmeticModel> m_kModels;          // one per context, corrBits + 1 symbols
  std::vector<ArithmeticModel> m_correctorModels;  // for k = 1 .. corrBits
  ArithmeticBitModel m_zeroModel;                  // k = 0: the difference is 0 or 1
  unsigned m_k = 0;
};

}  // namespace lidarscope::core::io::laz
