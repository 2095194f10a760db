#pragma once
// The items that follow POINT14 in a layered chunk, version 3: RGB14 (one layer), RGBNIR14 (colour
// and near-infrared layers) and BYTE14 (one layer per extra byte). Each keeps a context per
// scanner channel, switched by the channel POINT14 decoded.
//
// The format's one quirk: on a switch to a channel already seen in the chunk, the prediction is
// still the last value of the channel switched from (LASzip re-points its "last" only when it
// starts a new context), and that value is what the point then overwrites. Both directions follow
// it, so files stay readable by every LASzip decoder.

#include <array>
#include <cstdint>
#include <vector>

#include "core/io/laz/ArithmeticModel.h"
#include "core/io/laz/CodedLayer.h"
#include "core/io/laz/RgbCodec.h"

namespace lidarscope::core::io::laz {

/// Per-channel state of a companion item: its last value and models, and the quirky switch.
template <class Context>
class ChannelContexts {
 public:
  template <typename... Args>
  explicit ChannelContexts(const Args&... args)
      : m_contexts{Context(args...), Context(args...), Context(args...), Context(args...)} {}
  template <class Value>
  void start(unsigned channel, const Value& first) {
    for (auto& context : m_contexts) {
      context.used = false;
    }
    m_contexts[channel].startFrom(first);
    m_lastChannel = channel;
  }
  /// The context whose models code this point, and (through `last`) the value it predicts from.
  template <class Value>
  Context& switchTo(unsigned channel, Value*& last) {
    Context& context = m_contexts[channel];
    last = &m_contexts[m_lastChannel].last;
    if (!context.used) {
      context.startFrom(*last);
      last = &context.last;
    }
    m_lastChannel = channel;
    return context;
  }
  Context& lastContext() noexcept { return m_contexts[m_lastChannel]; }

 private:
  std::array<Context, 4> m_contexts;
  unsigned m_lastChannel = 0;
};

/// RGB14 (withNir false) or RGBNIR14 (true).
template <class Coder>
class Rgb14Codec {
 public:
  struct Value {
    Colour rgb{};
    std::uint16_t nir = 0;
  };

  explicit Rgb14Codec(bool withNir);
  std::size_t size() const noexcept { return m_withNir ? 8 : 6; }
  std::size_t layerCount() const noexcept { return m_withNir ? 2 : 1; }
  CodedLayer<Coder>& layer(std::size_t i) noexcept { return m_layers[i]; }

  void start(unsigned channel, const std::uint8_t* record);
  void code(unsigned channel, const std::uint8_t* record);
  void store(std::uint8_t* record) const noexcept;

 private:
  struct Context {
    explicit Context(bool withTables);
    void startFrom(const Value& value);
    bool used = false;
    Value last;
    RgbCodec rgb;
    ArithmeticModel nirUsed;
    ArithmeticModel nirDiff[2];
  };
  Value load(const std::uint8_t* record) const noexcept;

  bool m_withNir;
  std::array<CodedLayer<Coder>, 2> m_layers;
  ChannelContexts<Context> m_contexts;
  Value m_out;
};

/// BYTE14: `count` extra bytes per point, each its own layer.
template <class Coder>
class Byte14Codec {
 public:
  explicit Byte14Codec(std::size_t count);
  std::size_t size() const noexcept { return m_count; }
  std::size_t layerCount() const noexcept { return m_count; }
  CodedLayer<Coder>& layer(std::size_t i) noexcept { return m_layers[i]; }

  void start(unsigned channel, const std::uint8_t* record);
  void code(unsigned channel, const std::uint8_t* record);
  void store(std::uint8_t* record) const noexcept;

 private:
  struct Context {
    explicit Context(std::size_t count);
    void startFrom(const std::vector<std::uint8_t>& value);
    bool used = false;
    std::vector<std::uint8_t> last;
    std::vector<ArithmeticModel> models;
  };

  std::size_t m_count;
  std::vector<CodedLayer<Coder>> m_layers;
  ChannelContexts<Context> m_contexts;
  std::vector<std::uint8_t> m_out;
};

}  // namespace lidarscope::core::io::laz
