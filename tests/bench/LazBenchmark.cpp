// LAZ coding speed on the cloud: the seven Oakland blocks tiled side by side to 20M points
// (x shifted by the widest block's extent per copy), with GPS time at 100,000 points/s, colour
// from the label palette and intensity from the confidence, written by LidarScope as LAS point
// format 3 and format 6 (LAS 1.4's layered coding in LAZ) and as LAZ. Decoding and encoding of
// all chunks in memory, on 1 and 2 threads; counters give points per second.
//   LIDARSCOPE_LAZ_DIR=DIR build/release/tests/bench/bench_laz   (keeps DIR/format{3,6}.{las,laz}
//   for scripts/bench/laz_rates.sh; LIDARSCOPE_LAZ_POINTS=N for another size)

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>

#include "core/io/CloudIo.h"
#include "core/io/LittleEndian.h"
#include "core/io/laz/LaszipVlr.h"
#include "core/io/laz/LazPointData.h"
#include "tests/support/TestData.h"
#include "tests/support/TiledOakland.h"

namespace lidarscope {
namespace {

using core::io::loadLittle;
using core::io::laz::LaszipVlr;

struct Corpus {
  LaszipVlr vlr;
  std::uint64_t points = 0;
  std::vector<std::uint8_t> records;  // the LAS file's point records
  std::vector<std::uint8_t> laz;      // the LAZ file
  std::uint32_t lazPointOffset = 0;
};

/// The corpus of one format, written once as LAS and LAZ (kept in LIDARSCOPE_LAZ_DIR if set).
const Corpus& corpus(unsigned format) {
  static std::map<unsigned, Corpus> corpora;
  if (auto found = corpora.find(format); found != corpora.end()) {
    return found->second;
  }
  Corpus& c = corpora[format];
  if (test::oaklandBlocks().empty()) {
    return c;
  }
  const char* wanted = std::getenv("LIDARSCOPE_LAZ_POINTS");
  const std::uint64_t target = wanted != nullptr ? std::strtoull(wanted, nullptr, 10) : 20000000;
  const char* keep = std::getenv("LIDARSCOPE_LAZ_DIR");
  const std::string dir = keep != nullptr ? std::string(keep) : test::makeTempDir();
  std::filesystem::create_directories(dir);
  const std::string stem = dir + "/format" + std::to_string(format);
  {
    const core::PointCloud cloud = test::tiledOakland(target, format, 0);
    core::io::writeCloud(stem + ".las", cloud);
    core::io::writeCloud(stem + ".laz", cloud);
  }
  const auto las = test::readFileBytes(stem + ".las");
  const auto pointOffset = loadLittle<std::uint32_t>(las.data() + 96);
  const auto recordLength = loadLittle<std::uint16_t>(las.data() + 105);
  c.points = target;
  c.records.assign(las.begin() + pointOffset, las.begin() + pointOffset + target * recordLength);
  c.vlr = LaszipVlr::forPointFormat(las[104] & 0x3FU, recordLength - (format == 3 ? 34U : 30U));
  c.laz = test::readFileBytes(stem + ".laz");
  c.lazPointOffset = loadLittle<std::uint32_t>(c.laz.data() + 96);
  return c;
}

void decode(benchmark::State& state, unsigned format) {
  const Corpus& c = corpus(format);
  if (c.points == 0) {
    state.SkipWithError("shared data missing: the Oakland blocks");
    return;
  }
  const int threads = static_cast<int>(state.range(0));
  std::vector<std::string> warnings;
  const auto layout = core::io::laz::locateChunks(c.laz.data(), c.laz.size(), c.lazPointOffset,
                                                  c.points, c.vlr, warnings);
  std::uint64_t checksum = 0;
  for (auto _ : state) {
    core::io::laz::decodeChunks(
        c.laz.data(), c.laz.size(), layout, c.vlr, threads, core::TaskContext::none(),
        [&](std::uint64_t, const std::uint8_t* records, std::size_t) { checksum += records[0]; });
  }
  benchmark::DoNotOptimize(checksum);
  state.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(c.points) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.counters["ratio"] =
      static_cast<double>(c.records.size()) / static_cast<double>(c.laz.size());
}

void encode(benchmark::State& state, unsigned format) {
  const Corpus& c = corpus(format);
  if (c.points == 0) {
    state.SkipWithError("shared data missing: the Oakland blocks");
    return;
  }
  const int threads = static_cast<int>(state.range(0));
  const std::size_t length = c.vlr.recordLength();
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes = 0;
    core::io::laz::encodeChunks(
        c.vlr, c.points, 0,
        [&](std::uint64_t first, std::size_t n, std::uint8_t* out) {
          std::memcpy(out, c.records.data() + first * length, n * length);
        },
        threads, core::TaskContext::none(),
        [&](const std::uint8_t*, std::size_t size) { bytes += size; });
  }
  benchmark::DoNotOptimize(bytes);
  state.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(c.points) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(decode, format3, 3U)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(decode, format6, 6U)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(encode, format3, 3U)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(encode, format6, 6U)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace lidarscope

BENCHMARK_MAIN();
