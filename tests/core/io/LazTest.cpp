// LAZ: the decoder against LAS files of the same points written by two other projects (laspy,
// laz-perf), byte for byte; our encoder against our decoder on every point format and item,
// chunk by chunk and through readCloud / writeCloud.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <utility>

#include "core/common/Error.h"
#include "core/io/CloudIo.h"
#include "core/io/LittleEndian.h"
#include "core/io/laz/ChunkCodec.h"
#include "core/io/laz/LaszipVlr.h"
#include "core/io/laz/LazPointData.h"
#include "tests/support/TestData.h"

namespace lidarscope::core::io {
namespace {

/// The header fields this test needs, read here independently of the reader under test.
struct Header {
  std::uint32_t pointOffset = 0;
  unsigned format = 0;
  std::uint16_t recordLength = 0;
  std::uint64_t count = 0;
  std::optional<laz::LaszipVlr> laszip;
};

Header header(const std::vector<std::uint8_t>& file) {
  Header h;
  const auto headerSize = loadLittle<std::uint16_t>(file.data() + 94);
  h.pointOffset = loadLittle<std::uint32_t>(file.data() + 96);
  const auto vlrs = loadLittle<std::uint32_t>(file.data() + 100);
  h.format = file[104] & 0x3FU;
  h.recordLength = loadLittle<std::uint16_t>(file.data() + 105);
  h.count = loadLittle<std::uint32_t>(file.data() + 107);
  if (file[25] >= 4 && h.count == 0) {
    h.count = loadLittle<std::uint64_t>(file.data() + 247);
  }
  std::size_t pos = headerSize;
  for (std::uint32_t v = 0; v < vlrs; ++v) {
    const std::string user(reinterpret_cast<const char*>(file.data() + pos + 2));
    const auto length = loadLittle<std::uint16_t>(file.data() + pos + 20);
    if (user.rfind("laszip encoded", 0) == 0) {
      h.laszip = laz::LaszipVlr::parse(file.data() + pos + 54, length);
    }
    pos += 54 + length;
  }
  return h;
}

/// Decoded point records of a LAZ file, in file order.
std::vector<std::uint8_t> decodeRecords(const std::vector<std::uint8_t>& file, const Header& h,
                                        int threads = 0) {
  std::vector<std::string> warnings;
  const auto layout =
      laz::locateChunks(file.data(), file.size(), h.pointOffset, h.count, *h.laszip, warnings);
  std::vector<std::uint8_t> records(h.count * h.recordLength);
  laz::decodeChunks(file.data(), file.size(), layout, *h.laszip, threads, TaskContext::none(),
                    [&](std::uint64_t first, const std::uint8_t* chunk, std::size_t points) {
                      std::memcpy(records.data() + first * h.recordLength, chunk,
                                  points * h.recordLength);
                    });
  return records;
}

struct Pair {
  std::string laz;
  std::string las;
};

std::vector<Pair> lazPairs() {
  std::vector<Pair> pairs;
  const std::string dir = test::sharedDataDir().empty() ? "" : test::sharedDataDir() + "/laz";
  if (dir.empty() || !std::filesystem::is_directory(dir)) {
    return pairs;
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::string name = entry.path().string();
    if (entry.path().extension() != ".laz") {
      continue;
    }
    std::string las = name.substr(0, name.size() - 4);
    if (las.size() < 4 || las.compare(las.size() - 4, 4, ".las") != 0) {
      las += ".las";
    }
    if (std::filesystem::exists(las)) {
      pairs.push_back({name, las});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.laz < b.laz; });
  return pairs;
}

TEST(Laz, EveryPairDecodesToItsLasRecordsByteForByte) {
  const auto pairs = lazPairs();
  LIDARSCOPE_REQUIRE_SHARED(pairs.empty() ? std::string() : pairs.front().laz);
  EXPECT_GE(pairs.size(), 8U) << "shared/data/laz holds eight LAZ/LAS pairs";
  for (const auto& pair : pairs) {
    SCOPED_TRACE(pair.laz);
    const auto lazFile = test::readFileBytes(pair.laz);
    const auto lasFile = test::readFileBytes(pair.las);
    const Header lazHeader = header(lazFile);
    const Header lasHeader = header(lasFile);
    ASSERT_TRUE(lazHeader.laszip.has_value());
    ASSERT_EQ(lazHeader.count, lasHeader.count);
    ASSERT_EQ(lazHeader.recordLength, lasHeader.recordLength);
    lazHeader.laszip->requireSupported(lazHeader.format, lazHeader.recordLength);
    for (int threads : {1, 2}) {
      const auto decoded = decodeRecords(lazFile, lazHeader, threads);
      const std::vector<std::uint8_t> expected(
          lasFile.begin() + lasHeader.pointOffset,
          lasFile.begin() + lasHeader.pointOffset + lasHeader.count * lasHeader.recordLength);
      ASSERT_EQ(decoded.size(), expected.size());
      EXPECT_TRUE(decoded == expected) << "records differ from the LAS twin";
    }
  }
}

TEST(Laz, EveryPairReadsAsTheSameCloudAsItsLasTwin) {
  const auto pairs = lazPairs();
  LIDARSCOPE_REQUIRE_SHARED(pairs.empty() ? std::string() : pairs.front().laz);
  for (const auto& pair : pairs) {
    SCOPED_TRACE(pair.laz);
    if (header(test::readFileBytes(pair.las)).count == 0) {
      // A cloud with no points is refused, with the same words for both.
      EXPECT_THROW(readCloud(pair.las), IoError);
      EXPECT_THROW(readCloud(pair.laz), IoError);
      continue;
    }
    const ReadResult laz = readCloud(pair.laz);
    const ReadResult las = readCloud(pair.las);
    EXPECT_EQ(laz.report.recordsInFile, las.report.recordsInFile);
    EXPECT_TRUE(laz.cloud.sameContent(las.cloud));
  }
}

/// LASzip's item version 1 (LASzip 1.x), written by LASzip itself from the LAS files of
/// ../shared/data/laz (tests/data/README.md says how): decoded, they are the LAS twin's records;
/// encoded again by our version 1 coder, they are LASzip's compressed bytes.
TEST(Laz, Version1FilesOfLaszipDecodeToTheirTwinsAndReencodeToTheirBytes) {
  const std::string twins = test::sharedDataDir().empty() ? "" : test::sharedDataDir() + "/laz";
  LIDARSCOPE_REQUIRE_SHARED(twins.empty() ? std::string() : twins + "/laspy_simple.las");
  const std::string dir = std::string(LIDARSCOPE_SOURCE_DIR) + "/tests/data/laz_v1";
  const std::pair<const char*, const char*> files[] = {
      {"lazperf_point-color-time.v1.laz", "lazperf_point-color-time.las"},
      {"lazperf_extrabytes.v1.laz", "lazperf_extrabytes.las"},
      {"laspy_simple.v1-pointwise.laz", "laspy_simple.las"}};
  for (const auto& [lazName, lasName] : files) {
    SCOPED_TRACE(lazName);
    const auto lazFile = test::readFileBytes(dir + "/" + lazName);
    const auto lasFile = test::readFileBytes(twins + "/" + lasName);
    const Header h = header(lazFile);
    const Header twin = header(lasFile);
    ASSERT_TRUE(h.laszip.has_value());
    for (const auto& item : h.laszip->items) {
      EXPECT_EQ(item.version, 1U);
    }
    const std::vector<std::uint8_t> expected(
        lasFile.begin() + twin.pointOffset,
        lasFile.begin() + twin.pointOffset + twin.count * twin.recordLength);
    for (int threads : {1, 2}) {
      EXPECT_TRUE(decodeRecords(lazFile, h, threads) == expected) << "records differ from the twin";
    }
    // One chunk of 1065 points: after the table offset for chunked files, straight after the
    // header for the pointwise compressor, whose stream runs to the file's end.
    const bool chunked = h.laszip->compressor == laz::Compressor::PointwiseChunked;
    std::uint64_t end = lazFile.size();
    if (chunked) {
      std::memcpy(&end, lazFile.data() + h.pointOffset, 8);
    }
    const std::vector<std::uint8_t> stream(lazFile.begin() + h.pointOffset + (chunked ? 8 : 0),
                                           lazFile.begin() + static_cast<std::ptrdiff_t>(end));
    std::vector<std::uint8_t> encoded;
    laz::ChunkEncoder(*h.laszip).encode(expected.data(), h.count, encoded);
    EXPECT_TRUE(encoded == stream) << "our version 1 bytes differ from LASzip's";
    EXPECT_TRUE(
        readCloud(dir + "/" + lazName).cloud.sameContent(readCloud(twins + "/" + lasName).cloud));
  }
  // Versions 1 and 2 in one file are not a layout LASzip writes: refused, naming the item.
  laz::LaszipVlr mixed = laz::LaszipVlr::forPointFormat(1, 0);
  mixed.items[1].version = 1;
  try {
    mixed.requireSupported(1, mixed.recordLength());
    ADD_FAILURE() << "mixed item versions accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("GPSTIME11 v1"), std::string::npos) << error.what();
  }
}

/// Records with the structure lidar has (slowly moving coordinates, repeated attributes, runs of
/// equal times and jumps between time sequences, channel switches) and random bytes elsewhere, so
/// that every branch of the items' coders runs.
std::vector<std::uint8_t> syntheticRecords(unsigned format, std::size_t extraBytes,
                                           std::size_t count, unsigned seed) {
  const laz::LaszipVlr vlr = laz::LaszipVlr::forPointFormat(format, extraBytes);
  const std::size_t length = vlr.recordLength();
  std::vector<std::uint8_t> records(count * length);
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> percent(0, 99);
  std::int32_t xyz[3] = {1000, -2000, 300};
  double times[3] = {1.0e5, 2.5e8, -3.0};
  int sequence = 0;
  std::vector<std::uint8_t> last(length);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint8_t* r = records.data() + i * length;
    for (std::size_t b = 0; b < length; ++b) {
      r[b] = percent(random) < 70 ? last[b] : static_cast<std::uint8_t>(byte(random));
    }
    for (auto& c : xyz) {
      c += percent(random) < 5 ? (byte(random) - 128) * 100000 : byte(random) - 128;
    }
    std::memcpy(r, xyz, 12);
    const bool modern = format >= 6;
    const std::size_t timeAt = modern ? 22 : 20;
    if (modern || format == 1 || format == 3) {
      const int roll = percent(random);
      if (roll < 5) {
        sequence = (sequence + 1) % 3;
      }
      if (roll < 60) {
        times[sequence] += roll < 30 ? 1.0e-5 : roll * 1.0e-3;
      } else if (roll < 62) {
        times[sequence] = std::ldexp(static_cast<double>(byte(random)), byte(random) - 128);
      }
      std::memcpy(r + timeAt, &times[sequence], 8);
    }
    std::memcpy(last.data(), r, length);
  }
  return records;
}

TEST(Laz, ChunksRoundTripEveryFormatAndItem) {
  // Formats 0-3 also in item version 1 (format + 100 below).
  for (unsigned format : {0U, 1U, 2U, 3U, 6U, 7U, 8U, 100U, 101U, 102U, 103U}) {
    const bool version1 = format >= 100;
    format %= 100;
    for (std::size_t extra : {std::size_t{0}, std::size_t{5}}) {
      SCOPED_TRACE("format " + std::to_string(format) + (version1 ? " v1, " : ", ") +
                   std::to_string(extra) + " extra bytes");
      laz::LaszipVlr vlr = laz::LaszipVlr::forPointFormat(format, extra);
      for (auto& item : vlr.items) {
        item.version = version1 ? 1 : item.version;
      }
      vlr.requireSupported(format, vlr.recordLength());
      laz::ChunkEncoder encoder(vlr);
      laz::ChunkDecoder decoder(vlr);
      for (std::size_t points : {std::size_t{1}, std::size_t{2}, std::size_t{5000}}) {
        const auto records =
            syntheticRecords(format, extra, points, static_cast<unsigned>(format * 31 + points));
        std::vector<std::uint8_t> chunk;
        encoder.encode(records.data(), points, chunk);
        std::vector<std::uint8_t> decoded(records.size());
        decoder.decode(chunk.data(), chunk.size(), points, decoded.data());
        EXPECT_TRUE(decoded == records) << points << " points";
        if (points == 5000) {
          EXPECT_LT(chunk.size(), records.size()) << "compression should compress";
        }
      }
    }
  }
}

TEST(Laz, ChunkSizeAndChunkTableRoundTrip) {
  for (unsigned format : {3U, 7U, 8U}) {
    laz::LaszipVlr vlr = laz::LaszipVlr::forPointFormat(format, 2);
    vlr.chunkSize = 777;  // many chunks, the last one short
    const std::size_t count = 10000;
    const auto records = syntheticRecords(format, 2, count, format);
    const std::size_t length = vlr.recordLength();
    std::vector<std::uint8_t> file(100, 0);  // stands for header and VLRs
    const std::uint64_t table = laz::encodeChunks(
        vlr, count, file.size(),
        [&](std::uint64_t first, std::size_t n, std::uint8_t* out) {
          std::memcpy(out, records.data() + first * length, n * length);
        },
        2, TaskContext::none(),
        [&](const std::uint8_t* bytes, std::size_t size) {
          file.insert(file.end(), bytes, bytes + size);
        });
    std::memcpy(file.data() + 100, &table, 8);
    std::vector<std::string> warnings;
    const auto layout = laz::locateChunks(file.data(), file.size(), 100, count, vlr, warnings);
    EXPECT_FALSE(layout.sequential);
    EXPECT_EQ(layout.chunks.size(), (count + 776) / 777);
    std::vector<std::uint8_t> decoded(records.size());
    const auto sink = [&](std::uint64_t first, const std::uint8_t* chunk, std::size_t n) {
      std::memcpy(decoded.data() + first * length, chunk, n * length);
    };
    laz::decodeChunks(file.data(), file.size(), layout, vlr, 2, TaskContext::none(), sink);
    EXPECT_TRUE(decoded == records);
    // Without its table (offset zeroed) the file still decodes, chunk after chunk.
    std::memset(file.data() + 100, 0, 8);
    std::fill(decoded.begin(), decoded.end(), 0);
    const auto walk = laz::locateChunks(file.data(), file.size(), 100, count, vlr, warnings);
    EXPECT_TRUE(walk.sequential);
    ASSERT_FALSE(warnings.empty());
    laz::decodeChunks(file.data(), file.size(), walk, vlr, 2, TaskContext::none(), sink);
    EXPECT_TRUE(decoded == records);
  }
}

TEST(Laz, VariableChunkTablesAsCopcWritesThemRoundTrip) {
  laz::LaszipVlr vlr = laz::LaszipVlr::forPointFormat(6, 0);
  vlr.chunkSize = laz::LaszipVlr::kVariableChunkSize;
  const std::size_t count = 120001;  // three chunks, counts 50,000, 50,000 and 20,001 in the table
  const auto records = syntheticRecords(6, 0, count, 5);
  const std::size_t length = vlr.recordLength();
  std::vector<std::uint8_t> file(8, 0);
  const std::uint64_t table = laz::encodeChunks(
      vlr, count, 0,
      [&](std::uint64_t first, std::size_t n, std::uint8_t* out) {
        std::memcpy(out, records.data() + first * length, n * length);
      },
      2, TaskContext::none(),
      [&](const std::uint8_t* bytes, std::size_t size) {
        file.insert(file.end(), bytes, bytes + size);
      });
  file.erase(file.begin(), file.begin() + 8);
  std::memcpy(file.data(), &table, 8);
  std::vector<std::string> warnings;
  const auto layout = laz::locateChunks(file.data(), file.size(), 0, count, vlr, warnings);
  ASSERT_EQ(layout.chunks.size(), 3U);
  EXPECT_EQ(layout.chunks[2].points, 20001U);
  std::vector<std::uint8_t> decoded(records.size());
  laz::decodeChunks(file.data(), file.size(), layout, vlr, 2, TaskContext::none(),
                    [&](std::uint64_t first, const std::uint8_t* chunk, std::size_t n) {
                      std::memcpy(decoded.data() + first * length, chunk, n * length);
                    });
  EXPECT_TRUE(decoded == records);
  // Variable chunks cannot be walked: without the table the file is an error, not a guess.
  std::memset(file.data(), 0, 8);
  EXPECT_THROW(laz::locateChunks(file.data(), file.size(), 0, count, vlr, warnings),
               laz::CorruptChunk);
}

std::vector<std::uint8_t> pointRecords(const std::string& path) {
  const auto file = test::readFileBytes(path);
  const Header h = header(file);
  return {file.begin() + h.pointOffset, file.begin() + h.pointOffset + h.count * h.recordLength};
}

TEST(Laz, LasSamplesRoundTripThroughLazAndLasRecordForRecord) {
  const std::string dir = test::sharedDataDir();
  LIDARSCOPE_REQUIRE_SHARED(test::sharedFile("las/simple.las"));
  const std::string out = test::makeTempDir();
  for (const char* name :
       {"simple.las", "simple1_4.las", "extrabytes.las", "laspy_autzen_geo_proj.las",
        "laspy_file_with_both_wkt_and_geotiff_vlrs.las"}) {
    SCOPED_TRACE(name);
    const std::string source = dir + "/las/" + name;
    const ReadResult original = readCloud(source);
    writeCloud(out + "/a.laz", original.cloud);
    const ReadResult viaLaz = readCloud(out + "/a.laz");
    EXPECT_TRUE(viaLaz.cloud.sameContent(original.cloud));
    ASSERT_TRUE(viaLaz.cloud.las.has_value());
    EXPECT_TRUE(viaLaz.cloud.las->records == original.cloud.las->records) << "VLRs kept";
    writeCloud(out + "/b.las", viaLaz.cloud);
    EXPECT_TRUE(pointRecords(out + "/b.las") == pointRecords(source)) << "records as in the source";
  }
}

TEST(Laz, RealCloudsRoundTripEveryField) {
  const auto blocks = test::oaklandBlocks();
  const std::string kitti = test::sharedFile("kitti_seq/0000000000.pcd");
  LIDARSCOPE_REQUIRE_SHARED(kitti);
  const std::string out = test::makeTempDir();
  for (const std::string& path : {blocks.empty() ? kitti : blocks[3], kitti}) {
    SCOPED_TRACE(path);
    ReadResult original = readCloud(path);
    // Via LAS first: the LAZ round trip is then exact for positions too (the LAS grid).
    writeCloud(out + "/grid.las", original.cloud);
    const ReadResult gridded = readCloud(out + "/grid.las");
    writeCloud(out + "/c.laz", gridded.cloud);
    const ReadResult back = readCloud(out + "/c.laz");
    EXPECT_TRUE(back.cloud.sameContent(gridded.cloud));
    EXPECT_EQ(back.cloud.size(), original.cloud.size());
  }
}

/// The reader's one-line error for a LAZ file, or "" when it reads.
std::string lazError(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  }
  try {
    readCloud(path);
  } catch (const IoError& error) {
    return error.what();
  }
  return "";
}

TEST(Laz, BadFilesGetOneLineErrorsNamingChunkOrByte) {
  const std::string dir = test::makeTempDir();
  // Three chunks of 50,000 points from a synthetic cloud.
  PointCloud cloud;
  cloud.resize(120000);
  auto& intensity = cloud.addField("intensity", ScalarType::UInt16);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double t = static_cast<double>(i);
    cloud.setWorldPoint(i, Eigen::Vector3d(std::sin(t * 1e-3) * 30, t * 1e-3, std::cos(t * 1e-2)));
    intensity.data<std::uint16_t>()[i] = static_cast<std::uint16_t>(i * 7);
  }
  writeCloud(dir + "/good.laz", cloud);
  const auto good = test::readFileBytes(dir + "/good.laz");
  const Header h = header(good);
  ASSERT_EQ(lazError(dir + "/copy.laz", good), "");
  std::uint64_t table;
  std::memcpy(&table, good.data() + h.pointOffset, 8);

  // Truncated inside the last chunk, the table gone with it: its offset is past the end.
  auto truncated = good;
  truncated.resize(table - 1000);
  EXPECT_NE(lazError(dir + "/t.laz", truncated).find("past the file's end"), std::string::npos)
      << lazError(dir + "/t.laz", truncated);
  // A chunk table offset past the file, the points all there: still an error naming the byte.
  auto pastEnd = good;
  const std::uint64_t beyond = good.size() + 100;
  std::memcpy(pastEnd.data() + h.pointOffset, &beyond, 8);
  const std::string pastError = lazError(dir + "/p.laz", pastEnd);
  EXPECT_NE(pastError.find("chunk table offset " + std::to_string(beyond)), std::string::npos)
      << pastError;
  EXPECT_NE(pastError.find("byte " + std::to_string(h.pointOffset)), std::string::npos)
      << pastError;
  // A writer interrupted before its table (the offset points at itself, as LASzip leaves it):
  // the chunks are found by walking them, each one's end checked, and the report says so.
  auto interrupted = good;
  const std::uint64_t itself = h.pointOffset;
  std::memcpy(interrupted.data() + h.pointOffset, &itself, 8);
  interrupted.resize(table);
  ASSERT_EQ(lazError(dir + "/i.laz", interrupted), "");
  const ReadResult walked = readCloud(dir + "/i.laz");
  EXPECT_TRUE(walked.cloud.sameContent(readCloud(dir + "/good.laz").cloud));
  ASSERT_EQ(walked.report.warnings.size(), 1U);
  EXPECT_NE(walked.report.warnings[0].find("chunk table missing"), std::string::npos);
  // Truncated inside the last chunk of such a file: found by walking, then short.
  interrupted.resize(table - 1000);
  EXPECT_NE(lazError(dir + "/s3.laz", interrupted).find("chunk 3 at byte"), std::string::npos)
      << lazError(dir + "/s3.laz", interrupted);
  // A table whose chunk sizes run past the point data is corrupt, not missing.
  auto lying = good;
  lying[table + 8] ^= 0x40;
  EXPECT_NE(lazError(dir + "/l.laz", lying).find("chunk"), std::string::npos)
      << lazError(dir + "/l.laz", lying);
  // Unknown compressor and item version in the LASzip VLR.
  const auto vlrAt = [&] {
    for (std::size_t pos = 375; pos + 54 < good.size(); ++pos) {
      if (std::memcmp(good.data() + pos + 2, "laszip encoded", 14) == 0) {
        return pos + 54;
      }
    }
    return std::size_t{0};
  }();
  ASSERT_NE(vlrAt, 0U);
  auto compressor = good;
  compressor[vlrAt] = 9;
  EXPECT_NE(lazError(dir + "/c.laz", compressor).find("compressor 9 is unknown"),
            std::string::npos);
  auto version = good;
  version[vlrAt + 34 + 4] = 7;  // the first item's version
  EXPECT_NE(lazError(dir + "/v.laz", version).find("v7"), std::string::npos)
      << lazError(dir + "/v.laz", version);
  // A corrupt arithmetic-coded stream: bytes overwritten in the middle of chunk 2.
  auto corrupt = good;
  const std::size_t middle = h.pointOffset + 8 + (table - h.pointOffset) / 2;
  for (std::size_t b = 0; b < 64; ++b) {
    corrupt[middle + b] = static_cast<std::uint8_t>(b * 37);
  }
  const std::string corruptError = lazError(dir + "/s.laz", corrupt);
  EXPECT_NE(corruptError.find("chunk 2 at byte"), std::string::npos) << corruptError;
  // A point count the chunks do not hold.
  auto count = good;
  const std::uint64_t more = 130000;
  std::memcpy(count.data() + 247, &more, 8);
  EXPECT_NE(lazError(dir + "/n.laz", count).find("chunk"), std::string::npos)
      << lazError(dir + "/n.laz", count);
  // A huge count in a small file is refused before anything is allocated.
  const std::uint64_t huge = 1ULL << 40;
  std::memcpy(count.data() + 247, &huge, 8);
  EXPECT_NE(lazError(dir + "/h.laz", count).find("more than"), std::string::npos)
      << lazError(dir + "/h.laz", count);
}

}  // namespace
}  // namespace lidarscope::core::io
