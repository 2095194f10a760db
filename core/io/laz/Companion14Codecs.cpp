#include "core/io/laz/Companion14Codecs.h"

#include <cstring>

#include "core/io/LittleEndian.h"

namespace lidarscope::core::io::laz {

// RGB14 / RGBNIR14

template <class Coder>
Rgb14Codec<Coder>::Context::Context(bool withTables)
    : rgb(withTables),
      nirUsed(4, withTables),
      nirDiff{ArithmeticModel(256, withTables), ArithmeticModel(256, withTables)} {}

template <class Coder>
void Rgb14Codec<Coder>::Context::startFrom(const Value& value) {
  used = true;
  last = value;
  rgb.reset();
  nirUsed.reset();
  nirDiff[0].reset();
  nirDiff[1].reset();
}

template <class Coder>
Rgb14Codec<Coder>::Rgb14Codec(bool withNir) : m_withNir(withNir), m_contexts(!Coder::kEncoding) {}

template <class Coder>
typename Rgb14Codec<Coder>::Value Rgb14Codec<Coder>::load(
    const std::uint8_t* record) const noexcept {
  Value value;
  for (int c = 0; c < 3; ++c) {
    value.rgb[c] = loadLittle<std::uint16_t>(record + 2 * c);
  }
  value.nir = m_withNir ? loadLittle<std::uint16_t>(record + 6) : 0;
  return value;
}

template <class Coder>
void Rgb14Codec<Coder>::store(std::uint8_t* record) const noexcept {
  for (int c = 0; c < 3; ++c) {
    storeLittle<std::uint16_t>(record + 2 * c, m_out.rgb[c]);
  }
  if (m_withNir) {
    storeLittle<std::uint16_t>(record + 6, m_out.nir);
  }
}

template <class Coder>
void Rgb14Codec<Coder>::start(unsigned channel, const std::uint8_t* record) {
  m_out = load(record);
  m_contexts.start(channel, m_out);
  for (auto& layer : m_layers) {
    layer.startEncoding(false);
  }
}

template <class Coder>
void Rgb14Codec<Coder>::code(unsigned channel, const std::uint8_t* record) {
  Value item;
  if constexpr (Coder::kEncoding) {
    item = load(record);
  }
  Value* last = nullptr;
  Context& context = m_contexts.switchTo(channel, last);
  Value value = *last;
  if (auto& layer = m_layers[0]; layer.present) {
    layer.note(item.rgb != last->rgb);
    value.rgb = context.rgb.code(layer.coder, last->rgb, item.rgb);
  }
  if (auto& layer = m_layers[1]; m_withNir && layer.present) {
    const unsigned lastNir = last->nir;
    unsigned sym = 0;
    if constexpr (Coder::kEncoding) {
      sym = unsigned{(lastNir & 0xFFU) != (item.nir & 0xFFU)} |
            (unsigned{(lastNir & 0xFF00U) != (item.nir & 0xFF00U)} << 1);
      layer.note(sym != 0);
    }
    sym = layer.coder.symbol(context.nirUsed, sym);
    unsigned low = lastNir & 0xFFU;
    unsigned high = lastNir >> 8;
    if (sym & 1U) {
      low = (low + layer.coder.symbol(context.nirDiff[0],
                                      static_cast<std::uint8_t>((item.nir & 0xFFU) - low))) &
            0xFFU;
    }
    if (sym & 2U) {
      high = (high + layer.coder.symbol(context.nirDiff[1],
                                        static_cast<std::uint8_t>((item.nir >> 8) - high))) &
             0xFFU;
    }
    value.nir = static_cast<std::uint16_t>(low | (high << 8));
  }
  *last = value;
  m_out = value;
}

// BYTE14

template <class Coder>
Byte14Codec<Coder>::Context::Context(std::size_t count)
    : last(count, 0), models(count, ArithmeticModel(256, !Coder::kEncoding)) {}

template <class Coder>
void Byte14Codec<Coder>::Context::startFrom(const std::vector<std::uint8_t>& value) {
  used = true;
  last = value;
  for (auto& model : models) {
    model.reset();
  }
}

template <class Coder>
Byte14Codec<Coder>::Byte14Codec(std::size_t count)
    : m_count(count), m_layers(count), m_contexts(count), m_out(count) {}

template <class Coder>
void Byte14Codec<Coder>::start(unsigned channel, const std::uint8_t* record) {
  m_out.assign(record, record + m_count);
  m_contexts.start(channel, m_out);
  for (auto& layer : m_layers) {
    layer.startEncoding(false);
  }
}

template <class Coder>
void Byte14Codec<Coder>::code(unsigned channel, const std::uint8_t* record) {
  std::vector<std::uint8_t>* last = nullptr;
  Context& context = m_contexts.switchTo(channel, last);
  for (std::size_t i = 0; i < m_count; ++i) {
    auto& layer = m_layers[i];
    if (!layer.present) {
      continue;  // the last value stands
    }
    const unsigned previous = (*last)[i];
    unsigned delta = 0;
    if constexpr (Coder::kEncoding) {
      delta = static_cast<std::uint8_t>(record[i] - previous);
      layer.note(delta != 0);
    }
    delta = layer.coder.symbol(context.models[i], delta);
    (*last)[i] = static_cast<std::uint8_t>(previous + delta);
  }
  m_out = *last;
}

template <class Coder>
void Byte14Codec<Coder>::store(std::uint8_t* record) const noexcept {
  std::memcpy(record, m_out.data(), m_count);
}

template class Rgb14Codec<ArithmeticDecoder>;
template class Rgb14Codec<ArithmeticEncoder>;
template class Byte14Codec<ArithmeticDecoder>;
template class Byte14Codec<ArithmeticEncoder>;

}  // namespace lidarscope::core::io::laz
