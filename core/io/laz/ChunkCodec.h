#pragma once
// One LAZ chunk to or from point records. A chunk starts with its first point stored raw; the
// rest are arithmetic-coded, either as one stream (pointwise, LAS formats 0-3) or as one stream per
// attribute layer after a list of the layers' sizes (layered, formats 6-8). Chunks are independent,
// which is what lets a file be coded in parallel. Each codec is reusable: one per worker thread.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/io/laz/LaszipVlr.h"

namespace lidarscope::core::io::laz {

/// Compressed point data that cannot be what it claims: what() says what, position() where
/// ("chunk 3 at byte 18203"; empty until the file layer knows it).
class CorruptChunk : public std::runtime_error {
 public:
  explicit CorruptChunk(const std::string& reason, std::string position = {})
      : std::runtime_error(reason), m_position(std::move(position)) {}
  const std::string& position() const noexcept { return m_position; }

 private:
  std::string m_position;
};

class ChunkDecoder {
 public:
  /// vlr must have passed LaszipVlr::requireSupported.
  explicit ChunkDecoder(const LaszipVlr& vlr);
  ~ChunkDecoder();
  ChunkDecoder(ChunkDecoder&&) noexcept;
  ChunkDecoder& operator=(ChunkDecoder&&) noexcept;

  /// Decodes `points` records (recordLength() bytes each) from the chunk's bytes into `out`.
  /// Throws CorruptChunk when the bytes run out or do not hold that many points.
  void decode(const std::uint8_t* begin, std::size_t size, std::size_t points, std::uint8_t* out);
  /// For a chunk whose end is unknown (no chunk table): decodes and returns the bytes used.
  std::size_t decodeCounting(const std::uint8_t* begin, std::size_t available, std::size_t points,
                             std::uint8_t* out);

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

class ChunkEncoder {
 public:
  explicit ChunkEncoder(const LaszipVlr& vlr);
  ~ChunkEncoder();
  ChunkEncoder(ChunkEncoder&&) noexcept;
  ChunkEncoder& operator=(ChunkEncoder&&) noexcept;

  /// Encodes `points` (at least one) records; `out` receives the chunk's bytes.
  void encode(const std::uint8_t* records, std::size_t points, std::vector<std::uint8_t>& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace lidarscope::core::io::laz
