#pragma once
// One layer of a LAS 1.4 "layered" chunk: an arithmetic-coded stream of one attribute, which a
// reader may skip. A layer that never changes within a chunk is stored as zero bytes.

#include <cstddef>
#include <cstdint>

#include "core/io/laz/ArithmeticDecoder.h"
#include "core/io/laz/ArithmeticEncoder.h"

namespace lidarscope::core::io::laz {

template <class Coder>
struct CodedLayer {
  Coder coder;
  /// Decoding: the layer has bytes (an empty layer repeats the last value). Encoding: always.
  bool present = true;
  /// Encoding: some value differed from its prediction's source, so the layer is written.
  bool changed = false;

  /// Encoding: starts an empty layer; `always` marks layers written even when nothing changed.
  void startEncoding(bool always) {
    if constexpr (Coder::kEncoding) {
      coder.start();
      present = true;
      changed = always;
    }
  }
  /// Decoding: starts on the layer's bytes.
  void startDecoding(const std::uint8_t* begin, std::size_t size) noexcept {
    if constexpr (!Coder::kEncoding) {
      present = size != 0;
      changed = false;
      if (present) {
        coder.start(begin, begin + size);
      }
    }
  }
  /// Encoding: marks the layer as needed when a value differs.
  void note(bool differs) noexcept {
    if constexpr (Coder::kEncoding) {
      changed = changed || differs;
    }
  }
};

}  // namespace lidarscope::core::io::laz
