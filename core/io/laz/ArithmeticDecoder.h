#pragma once
// LASzip's arithmetic decoder over one compressed byte range. Every call names a model (or a raw
// bit count) and returns the value it decodes; the argument after it is what the encoder's call of
// the same name takes, ignored here, so that item codecs are written once for both directions
// (see Point10Codec and Point14Codec).

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "core/io/laz/ArithmeticModel.h"

namespace lidarscope::core::io::laz {

class ArithmeticDecoder {
 public:
  static constexpr bool kEncoding = false;

  /// Starts on bytes [begin, end). Reading past the end yields zeros and is counted (a valid
  /// stream never does: its encoder flushes exactly the bytes the decoder reads).
  /// guessLast: try each model's last symbol before searching (pays on a single stream).
  void start(const std::uint8_t* begin, const std::uint8_t* end, bool guessLast = false) noexcept {
    m_guessLast = guessLast;
    m_begin = m_at = begin;
    m_end = end;
    m_overrun = 0;
    m_length = kMaxLength;
    m_value = (std::uint32_t{nextByte()} << 24) | (std::uint32_t{nextByte()} << 16) |
              (std::uint32_t{nextByte()} << 8) | std::uint32_t{nextByte()};
    // Every later step keeps value < length, which bounds the symbol search; only a start of
    // four 0xFF bytes could break it, and no encoder writes that (its code lies below 2^32 - 1).
    if (m_value == kMaxLength) {
      m_value = kMaxLength - 1;
      ++m_overrun;  // reported as a corrupt stream
    }
  }

  // Inlined into the item codecs: a call per symbol costs a fifth of the decoding.
  [[gnu::always_inline]] unsigned symbol(ArithmeticModel& m, unsigned /*encoded*/ = 0) noexcept {
    std::uint32_t y = m_length;
    m_length >>= kSymbolLengthShift;
    std::uint32_t sym = m.lastDecoded;
    std::uint32_t x = 0;
    bool found = false;
    if (m_guessLast) {
      // One stream carries every symbol (pointwise chunks): its chain of divisions is the
      // decoder's critical path. Most models are skewed, and the symbol is usually the one the
      // model gave last: testing that interval takes two products instead of a division, a table
      // look-up and a bisection. Both give the same symbol.
      x = m.distribution[sym] * m_length;
      const std::uint32_t high = sym != m.lastSymbol ? m.distribution[sym + 1] * m_length : y;
      found = m_value >= x && m_value < high;
      y = found ? high : y;
    }
    if (!found) {
      // The model's table (every decoder model has one) narrows the search to a symbol or two;
      // bisection by selects finishes it (which half holds it is a coin toss to the predictor).
      const std::uint32_t dv = m_value / m_length;
      const std::uint32_t t = dv >> m.tableShift;
      sym = m.decoderTable[t];
      std::uint32_t n = m.decoderTable[t + 1] + 1;
      while (n > sym + 1) {
        const std::uint32_t k = (sym + n) >> 1;
        const bool above = m.distribution[k] > dv;
        n = above ? k : n;
        sym = above ? sym : k;
      }
      x = m.distribution[sym] * m_length;
      if (sym != m.lastSymbol) {
        y = m.distribution[sym + 1] * m_length;
      }
      m.lastDecoded = sym;
    }
    m_value -= x;
    m_length = y - x;
    renormalise();
    ++m.symbolCount[sym];
    if (--m.symbolsUntilUpdate == 0) {
      m.update();
    }
    return sym;
  }

  [[gnu::always_inline]] unsigned bit(ArithmeticBitModel& m, unsigned /*encoded*/ = 0) noexcept {
    const std::uint32_t x = m.bit0Probability * (m_length >> kBitLengthShift);
    const unsigned sym = m_value >= x ? 1U : 0U;
    if (sym == 0) {
      m_length = x;
      ++m.bit0Count;
    } else {
      m_value -= x;
      m_length -= x;
    }
    renormalise();
    if (--m.bitsUntilUpdate == 0) {
      m.update();
    }
    return sym;
  }

  /// `count` (1..32) raw bits.
  std::uint32_t bits(unsigned count, std::uint32_t /*encoded*/ = 0) noexcept {
    if (count > 19) {
      const std::uint32_t low = shortValue();
      return (bits(count - 16) << 16) | low;
    }
    const std::uint32_t sym = m_value / (m_length >>= count);
    m_value -= m_length * sym;
    renormalise();
    return sym;
  }

  std::uint32_t int32(std::uint32_t /*encoded*/ = 0) noexcept {
    const std::uint32_t low = shortValue();
    return (std::uint32_t{shortValue()} << 16) | low;
  }

  /// Bytes read so far (including the four read ahead at the start).
  std::size_t consumed() const noexcept {
    return static_cast<std::size_t>(m_at - m_begin) + m_overrun;
  }
  std::size_t available() const noexcept { return static_cast<std::size_t>(m_end - m_begin); }
  bool overran() const noexcept { return m_overrun != 0; }

 private:
  std::uint8_t nextByte() noexcept {
    if (m_at < m_end) {
      return *m_at++;
    }
    ++m_overrun;
    return 0;
  }
  std::uint32_t shortValue() noexcept {
    const std::uint32_t sym = m_value / (m_length >>= 16);
    m_value -= m_length * sym;
    renormalise();
    return sym;
  }
  [[gnu::always_inline]] void renormalise() noexcept {
    while (m_length < kMinLength) {
      m_value = (m_value << 8) | nextByte();
      m_length <<= 8;
    }
  }

  const std::uint8_t* m_begin = nullptr;
  const std::uint8_t* m_at = nullptr;
  const std::uint8_t* m_end = nullptr;
  std::size_t m_overrun = 0;
  std::uint32_t m_value = 0;
  std::uint32_t m_length = kMaxLength;
  bool m_guessLast = false;
};

}  // namespace lidarscope::core::io::laz
