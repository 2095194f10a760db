#pragma once
// LZF decompression (the codec of PCD's binary_compressed data), bounds-checked.

#include <cstddef>

namespace lidarscope::core::io {

/// Decompresses exactly outputSize bytes; returns false if the input is malformed or does not
/// produce exactly outputSize bytes. Never reads or writes out of bounds.
bool lzfDecompress(const unsigned char* input, std::size_t inputSize, unsigned char* output,
                   std::size_t outputSize);

}  // namespace lidarscope::core::io
