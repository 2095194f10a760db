#pragma once
// LASzip's arithmetic encoder into a growing byte buffer. The calls mirror ArithmeticDecoder's:
// each takes the value to encode and returns it, so that one item codec serves both directions.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/io/laz/ArithmeticModel.h"

namespace lidarscope::core::io::laz {

class ArithmeticEncoder {
 public:
  static constexpr bool kEncoding = true;

  /// Starts a new stream; the buffer's memory is kept from the last one.
  void start() noexcept {
    m_out.clear();
    m_base = 0;
    m_length = kMaxLength;
  }

  unsigned symbol(ArithmeticModel& m, unsigned sym) {
    const std::uint32_t initBase = m_base;
    if (sym == m.lastSymbol) {
      const std::uint32_t x = m.distribution[sym] * (m_length >> kSymbolLengthShift);
      m_base += x;
      m_length -= x;
    } else {
      const std::uint32_t x = m.distribution[sym] * (m_length >>= kSymbolLengthShift);
      m_base += x;
      m_length = m.distribution[sym + 1] * m_length - x;
    }
    if (initBase > m_base) {
      propagateCarry();
    }
    if (m_length < kMinLength) {
      renormalise();
    }
    ++m.symbolCount[sym];
    if (--m.symbolsUntilUpdate == 0) {
      m.update();
    }
    return sym;
  }

  unsigned bit(ArithmeticBitModel& m, unsigned sym) {
    const std::uint32_t x = m.bit0Probability * (m_length >> kBitLengthShift);
    if (sym == 0) {
      m_length = x;
      ++m.bit0Count;
    } else {
      const std::uint32_t initBase = m_base;
      m_base += x;
      m_length -= x;
      if (initBase > m_base) {
        propagateCarry();
      }
    }
    if (m_length < kMinLength) {
      renormalise();
    }
    if (--m.bitsUntilUpdate == 0) {
      m.update();
    }
    return sym;
  }

  std::uint32_t bits(unsigned count, std::uint32_t value) {
    std::uint32_t sym = value;
    if (count > 19) {
      raw(16, sym & 0xFFFFU);
      sym >>= 16;
      count -= 16;
    }
    raw(count, sym);
    return value;
  }

  std::uint32_t int32(std::uint32_t value) {
    raw(16, value & 0xFFFFU);
    raw(16, value >> 16);
    return value;
  }

  /// Ends the stream: the last bytes, then the zeros that bring the decoder's read-ahead to the
  /// stream's end exactly.
  void finish() {
    const std::uint32_t initBase = m_base;
    bool anotherByte = true;
    if (m_length > 2 * kMinLength) {
      m_base += kMinLength;
      m_length = kMinLength >> 1;
    } else {
      m_base += kMinLength >> 1;
      m_length = kMinLength >> 9;
      anotherByte = false;
    }
    if (initBase > m_base) {
      propagateCarry();
    }
    renormalise();
    m_out.push_back(0);
    m_out.push_back(0);
    if (anotherByte) {
      m_out.push_back(0);
    }
  }

  const std::vector<std::uint8_t>& bytes() const noexcept { return m_out; }

 private:
  void raw(unsigned count, std::uint32_t sym) {
    const std::uint32_t initBase = m_base;
    m_base += sym * (m_length >>= count);
    if (initBase > m_base) {
      propagateCarry();
    }
    if (m_length < kMinLength) {
      renormalise();
    }
  }
  void propagateCarry() noexcept {
    for (std::size_t i = m_out.size(); i-- > 0;) {
      if (m_out[i] != 0xFFU) {
        ++m_out[i];
        return;
      }
      m_out[i] = 0;
    }
  }
  void renormalise() {
    do {
      m_out.push_back(static_cast<std::uint8_t>(m_base >> 24));
      m_base <<= 8;
    } while ((m_length <<= 8) < kMinLength);
  }

  std::vector<std::uint8_t> m_out;
  std::uint32_t m_base = 0;
  std::uint32_t m_length = kMaxLength;
};

}  // namespace lidarscope::core::io::laz
