#pragma once
// LZF decompression (the codec of PCD's binary_compressed data), bounds-checked.

#include <cstddef>

namespace lidarscope::core::io {

/// The most an LZF stream can expand: a 3-byte back-reference copies at most 264 bytes.
constexpr std::size_t kLzfMaxExpansion = 88;

/// Decompresses exactly outputSize bytes; returns false if the input is malformed or does not
/// produce exactly outputSize bytes. Never reads or writes out of bounds.
bool lzfDecompress(const unsigned char* input, std::size_t inputSize, unsigned char* output,
                   std::size_t outputSize);

}  // namespace lidarscope::core::io
