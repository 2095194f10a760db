#pragma once
// LASzip's colour coder (RGB12 version 2 and RGB14 version 3 code a colour the same way): one
// symbol says which bytes of the three 16-bit channels changed and whether green and blue differ
// from red; changed bytes are coded against the last colour, green and blue predicted from red's
// change.

#include <algorithm>
#include <array>
#include <cstdint>

#include "core/io/laz/ArithmeticModel.h"

namespace lidarscope::core::io::laz {

using Colour = std::array<std::uint16_t, 3>;

class RgbCodec {
 public:
  explicit RgbCodec(bool withDecoderTables)
      : m_byteUsed(128, withDecoderTables), m_diff{ArithmeticModel(256, withDecoderTables),
                                                   ArithmeticModel(256, withDecoderTables),
                                                   ArithmeticModel(256, withDecoderTables),
                                                   ArithmeticModel(256, withDecoderTables),
                                                   ArithmeticModel(256, withDecoderTables),
                                                   ArithmeticModel(256, withDecoderTables)} {}

  void reset() {
    m_byteUsed.reset();
    for (auto& model : m_diff) {
      model.reset();
    }
  }

  /// Codes `item` (encoder) or decodes a colour (decoder, item ignored) against `last`.
  template <class Coder>
  Colour code(Coder& coder, const Colour& last, const Colour& item) {
    unsigned sym = 0;
    if constexpr (Coder::kEncoding) {
      const auto changed = [](unsigned a, unsigned b, unsigned mask) {
        return ((a ^ b) & mask) != 0;
      };
      sym = (unsigned{changed(last[0], item[0], 0x00FF)} << 0) |
            (unsigned{changed(last[0], item[0], 0xFF00)} << 1) |
            (unsigned{changed(last[1], item[1], 0x00FF)} << 2) |
            (unsigned{changed(last[1], item[1], 0xFF00)} << 3) |
            (unsigned{changed(last[2], item[2], 0x00FF)} << 4) |
            (unsigned{changed(last[2], item[2], 0xFF00)} << 5) |
            (unsigned{item[0] != item[1] || item[0] != item[2]} << 6);
    }
    sym = coder.symbol(m_byteUsed, sym);
    Colour colour{};
    // Each byte: its predicted value plus the coded difference mod 256.
    const auto byteOf = [&](unsigned bit, ArithmeticModel& model, int predicted, unsigned actual,
                            unsigned lastByte) -> unsigned {
      if ((sym & (1U << bit)) == 0) {
        return lastByte;
      }
      const unsigned corr =
          coder.symbol(model, static_cast<std::uint8_t>(static_cast<int>(actual) - predicted));
      return static_cast<std::uint8_t>(corr + static_cast<unsigned>(predicted));
    };
    const auto low = [](unsigned v) { return static_cast<int>(v & 0xFFU); };
    const auto high = [](unsigned v) { return static_cast<int>(v >> 8); };
    const auto clampByte = [](int v) { return std::clamp(v, 0, 255); };
    // One statement per byte: the symbols must be coded in the format's order.
    const unsigned red = byteOf(0, m_diff[0], low(last[0]), item[0] & 0xFFU, last[0] & 0xFFU);
    const unsigned redHigh = byteOf(1, m_diff[1], high(last[0]), item[0] >> 8, last[0] >> 8);
    colour[0] = static_cast<std::uint16_t>(red | (redHigh << 8));
    if ((sym & (1U << 6)) == 0) {
      colour[1] = colour[2] = colour[0];
      return colour;
    }
    int diff = low(colour[0]) - low(last[0]);
    const unsigned green =
        byteOf(2, m_diff[2], clampByte(diff + low(last[1])), item[1] & 0xFFU, last[1] & 0xFFU);
    diff = (diff + static_cast<int>(green) - low(last[1])) / 2;
    const unsigned blue =
        byteOf(4, m_diff[4], clampByte(diff + low(last[2])), item[2] & 0xFFU, last[2] & 0xFFU);
    diff = high(colour[0]) - high(last[0]);
    const unsigned greenHigh =
        byteOf(3, m_diff[3], clampByte(diff + high(last[1])), item[1] >> 8, last[1] >> 8);
    diff = (diff + static_cast<int>(greenHigh) - high(last[1])) / 2;
    const unsigned blueHigh =
        byteOf(5, m_diff[5], clampByte(diff + high(last[2])), item[2] >> 8, last[2] >> 8);
    colour[1] = static_cast<std::uint16_t>(green | (greenHigh << 8));
    colour[2] = static_cast<std::uint16_t>(blue | (blueHigh << 8));
    return colour;
  }

 private:
  ArithmeticModel m_byteUsed;
  std::array<ArithmeticModel, 6> m_diff;
};

}  // namespace lidarscope::core::io::laz
