#include "core/io/laz/LazPointData.h"

#include <algorithm>
#include <cstring>
#include <mutex>
#include <utility>

#include "core/common/Parallel.h"
#include "core/io/laz/ArithmeticDecoder.h"
#include "core/io/laz/ArithmeticEncoder.h"
#include "core/io/laz/IntegerCoder.h"

namespace lidarscope::core::io::laz {

namespace {

std::string at(std::size_t chunk, std::uint64_t byte) {
  return "chunk " + std::to_string(chunk + 1) + " at byte " + std::to_string(byte);
}

/// Fixed-size chunks: all chunkSize points but the last.
std::uint64_t fixedChunkPoints(const LaszipVlr& vlr, std::uint64_t total, std::size_t chunk) {
  const std::uint64_t first = std::uint64_t{vlr.chunkSize} * chunk;
  return std::min<std::uint64_t>(vlr.chunkSize, total - first);
}

/// The table as LASzip writes it: version 0, the count, then each chunk's point count (variable
/// chunks only) and byte size, arithmetic-coded against the previous chunk's.
bool readTable(const std::uint8_t* file, std::size_t fileSize, std::uint64_t tableOffset,
               std::uint64_t pointOffset, std::uint64_t pointCount, const LaszipVlr& vlr,
               PointDataLayout& layout) {
  if (tableOffset < pointOffset + 8 || tableOffset > fileSize || fileSize - tableOffset < 8) {
    return false;
  }
  std::uint32_t version;
  std::uint32_t count;
  std::memcpy(&version, file + tableOffset, 4);
  std::memcpy(&count, file + tableOffset + 4, 4);
  if (version != 0) {
    return false;
  }
  const bool variable = vlr.chunkSize == LaszipVlr::kVariableChunkSize;
  if (!variable && vlr.chunkSize == 0) {
    throw CorruptChunk("LASzip VLR gives a chunk size of 0");
  }
  if (!variable) {
    const std::uint64_t expected = (pointCount + vlr.chunkSize - 1) / vlr.chunkSize;
    if (count != expected) {
      throw CorruptChunk("chunk table lists " + std::to_string(count) + " chunks, " +
                             std::to_string(pointCount) + " points in chunks of " +
                             std::to_string(vlr.chunkSize) + " need " + std::to_string(expected),
                         "byte " + std::to_string(tableOffset));
    }
  }
  // Every chunk takes at least a few bytes: a count beyond the file is corruption.
  if (count > fileSize) {
    throw CorruptChunk("chunk table lists " + std::to_string(count) + " chunks",
                       "byte " + std::to_string(tableOffset));
  }
  ArithmeticDecoder decoder;
  decoder.start(file + tableOffset + 8, file + fileSize);
  IntegerCoder coder(32, 2, true);
  coder.reset();
  std::uint32_t lastCount = 0;
  std::uint32_t lastBytes = 0;
  std::uint64_t offset = pointOffset + 8;
  std::uint64_t first = 0;
  layout.chunks.reserve(count);
  for (std::size_t c = 0; c < count; ++c) {
    ChunkSpan span;
    if (variable) {
      lastCount = static_cast<std::uint32_t>(
          coder.code(decoder, static_cast<std::int32_t>(lastCount), 0, 0));
      span.points = lastCount;
    } else {
      span.points = fixedChunkPoints(vlr, pointCount, c);
    }
    lastBytes =
        static_cast<std::uint32_t>(coder.code(decoder, static_cast<std::int32_t>(lastBytes), 0, 1));
    span.bytes = lastBytes;
    span.offset = offset;
    span.firstPoint = first;
    if (decoder.overran() || span.bytes > tableOffset || offset > tableOffset - span.bytes) {
      throw CorruptChunk("chunk table puts " + std::to_string(span.bytes) + " bytes at byte " +
                             std::to_string(offset) + ", past the point data's end at " +
                             std::to_string(tableOffset),
                         at(c, offset));
    }
    offset += span.bytes;
    first += span.points;
    layout.chunks.push_back(span);
  }
  if (first != pointCount) {
    throw CorruptChunk("chunks hold " + std::to_string(first) + " points, the header says " +
                           std::to_string(pointCount),
                       "byte " + std::to_string(tableOffset));
  }
  return true;
}

/// A codec and its record buffer, reused by the next worker task (building a codec's models costs
/// more than a small chunk's decoding).
template <class Codec>
std::pair<Codec, std::vector<std::uint8_t>> takeFromPool(
    std::vector<std::pair<Codec, std::vector<std::uint8_t>>>& pool, std::mutex& mutex,
    const LaszipVlr& vlr) {
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!pool.empty()) {
      auto worker = std::move(pool.back());
      pool.pop_back();
      return worker;
    }
  }
  return std::make_pair(Codec(vlr), std::vector<std::uint8_t>{});
}

}  // namespace

PointDataLayout locateChunks(const std::uint8_t* file, std::size_t fileSize,
                             std::uint64_t pointOffset, std::uint64_t pointCount,
                             const LaszipVlr& vlr, std::vector<std::string>& warnings) {
  PointDataLayout layout;
  if (pointCount == 0) {
    return layout;
  }
  if (vlr.compressor == Compressor::Pointwise) {
    // The oldest LAZ: one stream of all points, no table.
    layout.sequential = true;
    layout.chunks.push_back({0, pointCount, pointOffset, 0});
    return layout;
  }
  if (pointOffset > fileSize || fileSize - pointOffset < 8) {
    throw CorruptChunk("point data ends before its chunk table offset",
                       "byte " + std::to_string(pointOffset));
  }
  std::int64_t tableOffset;
  std::memcpy(&tableOffset, file + pointOffset, 8);
  if (tableOffset == -1 && fileSize >= 8) {
    // Written to a stream: the offset is in the file's last 8 bytes.
    std::memcpy(&tableOffset, file + fileSize - 8, 8);
  }
  if (tableOffset > 0 && static_cast<std::uint64_t>(tableOffset) > fileSize - 8) {
    throw CorruptChunk("chunk table offset " + std::to_string(tableOffset) +
                           " is past the file's end at " + std::to_string(fileSize) +
                           ": the file is truncated or the offset corrupt",
                       "byte " + std::to_string(pointOffset));
  }
  if (tableOffset > 0 && readTable(file, fileSize, static_cast<std::uint64_t>(tableOffset),
                                   pointOffset, pointCount, vlr, layout)) {
    return layout;
  }
  if (vlr.chunkSize == LaszipVlr::kVariableChunkSize || vlr.chunkSize == 0) {
    throw CorruptChunk(
        "the chunk table is missing and the chunks have variable sizes: their "
        "points cannot be found",
        "byte " + std::to_string(pointOffset));
  }
  warnings.push_back("LAZ chunk table missing: chunks found by decoding them in order");
  layout.sequential = true;
  std::uint64_t first = 0;
  for (std::size_t c = 0; first < pointCount; ++c) {
    const std::uint64_t points = fixedChunkPoints(vlr, pointCount, c);
    layout.chunks.push_back({first, points, 0, 0});
    first += points;
  }
  layout.chunks.front().offset = pointOffset + 8;
  return layout;
}

void decodeChunks(const std::uint8_t* file, std::size_t fileSize, const PointDataLayout& layout,
                  const LaszipVlr& vlr, int threads, TaskContext& task, const ChunkSink& sink) {
  const std::size_t recordLength = vlr.recordLength();
  const std::size_t chunks = layout.chunks.size();
  if (layout.sequential) {
    ChunkDecoder decoder(vlr);
    std::vector<std::uint8_t> records;
    std::uint64_t offset = layout.chunks.empty() ? 0 : layout.chunks.front().offset;
    for (std::size_t c = 0; c < chunks; ++c) {
      task.checkCancelled();
      const ChunkSpan& span = layout.chunks[c];
      records.resize(span.points * recordLength);
      if (offset >= fileSize) {
        throw CorruptChunk("the file ends before this chunk", at(c, offset));
      }
      try {
        offset +=
            decoder.decodeCounting(file + offset, fileSize - offset, span.points, records.data());
      } catch (const CorruptChunk& error) {
        throw CorruptChunk(error.what(), at(c, offset));
      }
      sink(span.firstPoint, records.data(), span.points);
      task.reportProgress(static_cast<double>(c + 1) / static_cast<double>(chunks), "read");
    }
    return;
  }
  // One decoder and record buffer per worker, taken from a pool (workers are tbb threads).
  std::mutex poolMutex;
  std::vector<std::pair<ChunkDecoder, std::vector<std::uint8_t>>> pool;
  std::size_t done = 0;
  parallelChunks(chunks, 1, threads, [&](std::size_t begin, std::size_t end) {
    auto worker = takeFromPool<ChunkDecoder>(pool, poolMutex, vlr);
    for (std::size_t c = begin; c < end; ++c) {
      task.checkCancelled();
      const ChunkSpan& span = layout.chunks[c];
      worker.second.resize(span.points * recordLength);
      try {
        worker.first.decode(file + span.offset, span.bytes, span.points, worker.second.data());
      } catch (const CorruptChunk& error) {
        throw CorruptChunk(error.what(), at(c, span.offset));
      }
      sink(span.firstPoint, worker.second.data(), span.points);
    }
    std::lock_guard<std::mutex> lock(poolMutex);
    done += end - begin;
    task.reportProgress(static_cast<double>(done) / static_cast<double>(chunks), "read");
    pool.push_back(std::move(worker));
  });
}

std::uint64_t encodeChunks(const LaszipVlr& vlr, std::uint64_t pointCount,
                           std::uint64_t pointOffset, const RecordSource& records, int threads,
                           TaskContext& task,
                           const std::function<void(const std::uint8_t*, std::size_t)>& write) {
  const std::size_t recordLength = vlr.recordLength();
  // Variable-size chunks (COPC's kind) are written at the default size, their counts in the table.
  const bool variable = vlr.chunkSize == LaszipVlr::kVariableChunkSize;
  const std::uint64_t chunkSize = variable ? LaszipVlr::kDefaultChunkSize : vlr.chunkSize;
  const std::size_t chunks = static_cast<std::size_t>((pointCount + chunkSize - 1) / chunkSize);
  const std::int64_t placeholder = -1;
  write(reinterpret_cast<const std::uint8_t*>(&placeholder), 8);
  std::vector<std::uint32_t> sizes;
  sizes.reserve(chunks);
  // A batch of chunks per round: encoded in parallel, written in order.
  const std::size_t batch = 4 * static_cast<std::size_t>(effectiveThreads(threads));
  std::vector<std::vector<std::uint8_t>> encoded(batch);
  std::mutex poolMutex;
  std::vector<std::pair<ChunkEncoder, std::vector<std::uint8_t>>> pool;
  for (std::size_t first = 0; first < chunks; first += batch) {
    task.checkCancelled();
    task.reportProgress(static_cast<double>(first) / static_cast<double>(chunks), "write");
    const std::size_t count = std::min(batch, chunks - first);
    parallelChunks(count, 1, threads, [&](std::size_t begin, std::size_t end) {
      auto worker = takeFromPool<ChunkEncoder>(pool, poolMutex, vlr);
      for (std::size_t b = begin; b < end; ++b) {
        const std::uint64_t start = (first + b) * chunkSize;
        const auto points = static_cast<std::size_t>(std::min(chunkSize, pointCount - start));
        worker.second.resize(points * recordLength);
        records(start, points, worker.second.data());
        worker.first.encode(worker.second.data(), points, encoded[b]);
      }
      std::lock_guard<std::mutex> lock(poolMutex);
      pool.push_back(std::move(worker));
    });
    for (std::size_t b = 0; b < count; ++b) {
      write(encoded[b].data(), encoded[b].size());
      sizes.push_back(static_cast<std::uint32_t>(encoded[b].size()));
    }
  }
  std::uint64_t tableOffset = pointOffset + 8;
  for (auto size : sizes) {
    tableOffset += size;
  }
  std::vector<std::uint8_t> table(8, 0);
  const auto count32 = static_cast<std::uint32_t>(chunks);
  std::memcpy(table.data() + 4, &count32, 4);
  ArithmeticEncoder encoder;
  encoder.start();
  IntegerCoder coder(32, 2, false);
  coder.reset();
  std::uint32_t lastBytes = 0;
  std::uint32_t lastCount = 0;
  for (std::size_t c = 0; c < sizes.size(); ++c) {
    if (variable) {
      const auto count =
          static_cast<std::uint32_t>(std::min(chunkSize, pointCount - c * chunkSize));
      coder.code(encoder, static_cast<std::int32_t>(lastCount), static_cast<std::int32_t>(count),
                 0);
      lastCount = count;
    }
    coder.code(encoder, static_cast<std::int32_t>(lastBytes), static_cast<std::int32_t>(sizes[c]),
               1);
    lastBytes = sizes[c];
  }
  encoder.finish();
  table.insert(table.end(), encoder.bytes().begin(), encoder.bytes().end());
  write(table.data(), table.size());
  return tableOffset;
}

}  // namespace lidarscope::core::io::laz
