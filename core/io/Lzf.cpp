#include "core/io/Lzf.h"

namespace lidarscope::core::io {

// Format (liblzf): a control byte c < 32 starts a literal run of c + 1 bytes; otherwise the top
// three bits give a length (7 means "add the next byte"), the low five bits and the next byte a
// back-reference distance, and length + 2 bytes are copied from that far behind.
bool lzfDecompress(const unsigned char* input, std::size_t inputSize, unsigned char* output,
                   std::size_t outputSize) {
  std::size_t in = 0;
  std::size_t out = 0;
  while (in < inputSize) {
    const unsigned control = input[in++];
    if (control < 32) {
      const std::size_t length = control + 1;
      if (in + length > inputSize || out + length > outputSize) {
        return false;
      }
      for (std::size_t i = 0; i < length; ++i) {
        output[out++] = input[in++];
      }
      continue;
    }
    std::size_t length = control >> 5;
    if (length == 7) {
      if (in >= inputSize) {
        return false;
      }
      length += input[in++];
    }
    length += 2;
    if (in >= inputSize) {
      return false;
    }
    const std::size_t distance = ((control & 0x1FU) << 8) + input[in++] + 1;
    if (distance > out || out + length > outputSize) {
      return false;
    }
    // Byte by byte: the source may overlap the destination (runs).
    for (std::size_t i = 0; i < length; ++i, ++out) {
      output[out] = output[out - distance];
    }
  }
  return out == outputSize;
}

}  // namespace lidarscope::core::io
