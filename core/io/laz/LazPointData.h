#pragma once
// A LAZ file's point data: where its chunks lie (the chunk table, or a walk through the chunks
// where the table is missing), decoding them in parallel and encoding a cloud's records into
// chunks with their table.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/common/TaskContext.h"
#include "core/io/laz/ChunkCodec.h"
#include "core/io/laz/LaszipVlr.h"

namespace lidarscope::core::io::laz {

struct ChunkSpan {
  std::uint64_t firstPoint = 0;
  std::uint64_t points = 0;
  std::uint64_t offset = 0;  ///< file byte of the chunk's start
  std::uint64_t bytes = 0;   ///< its size; 0 while unknown (no chunk table)
};

struct PointDataLayout {
  std::vector<ChunkSpan> chunks;
  bool sequential = false;  ///< no usable chunk table: chunks are found by decoding in order
};

/// Finds the chunks of `pointCount` points whose data starts at `pointOffset`. Throws
/// CorruptChunk (with the position) when the table contradicts the file; adds a warning when the
/// table is missing and the chunks will be found by decoding.
PointDataLayout locateChunks(const std::uint8_t* file, std::size_t fileSize,
                             std::uint64_t pointOffset, std::uint64_t pointCount,
                             const LaszipVlr& vlr, std::vector<std::string>& warnings);

/// Called on a worker with each decoded chunk's records (valid during the call only).
using ChunkSink =
    std::function<void(std::uint64_t firstPoint, const std::uint8_t* records, std::size_t points)>;

/// Decodes every chunk (in parallel where the table gives their ends) and passes each to sink.
/// Throws CorruptChunk with the chunk and its byte; CancelledError when the task is cancelled.
void decodeChunks(const std::uint8_t* file, std::size_t fileSize, const PointDataLayout& layout,
                  const LaszipVlr& vlr, int threads, TaskContext& task, const ChunkSink& sink);

/// Point data as written: the 8-byte table offset (a placeholder), the chunks (encoded in
/// parallel, written in order), then the chunk table. `records` fills records [first, first +
/// count) into the buffer it is given. Returns the table's file offset, for the caller to patch
/// in at pointOffset.
using RecordSource = std::function<void(std::uint64_t first, std::size_t count, std::uint8_t* out)>;
std::uint64_t encodeChunks(const LaszipVlr& vlr, std::uint64_t pointCount,
                           std::uint64_t pointOffset, const RecordSource& records, int threads,
                           TaskContext& task,
                           const std::function<void(const std::uint8_t*, std::size_t)>& write);

}  // namespace lidarscope::core::io::laz
