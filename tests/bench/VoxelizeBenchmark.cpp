// Voxelisation speed: the seven Oakland part3 blocks concatenated (614,627 points) and a
// synthetic 5M-point street in scan order (and shuffled, the worst case), 0.1 m voxels. Run:
// build/release/tests/bench/bench_voxelize
// --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include "core/grid/VoxelGrid.h"
#include "core/io/CloudIo.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace {

using lidarscope::core::PointCloud;
using lidarscope::core::VoxelGrid;

const PointCloud& oakland() {
  static const PointCloud cloud = [] {
    PointCloud all;
    for (const auto& block : lidarscope::test::oaklandBlocks()) {
      all.append(lidarscope::core::io::readCloud(block).cloud);
    }
    return all;
  }();
  return cloud;
}

/// A 100 x 60 m street scanned push-broom style (5,000 lines of 1,000 points: ground, then the
/// two facades), in acquisition order as a real sensor delivers it.
PointCloud makeStreet(bool shuffled) {
  constexpr std::size_t kLines = 5000;
  constexpr std::size_t kPerLine = 1000;
  PointCloud cloud;
  cloud.resize(kLines * kPerLine);
  lidarscope::test::Rng rng(51);
  std::size_t p = 0;
  for (std::size_t line = 0; line < kLines; ++line) {
    const double x = 100.0 * static_cast<double>(line) / kLines;
    for (std::size_t s = 0; s < kPerLine; ++s, ++p) {
      const double t = static_cast<double>(s) / kPerLine;  // sweep parameter along the line
      Eigen::Vector3d point;
      if (t < 0.2) {
        point = {x, 0.02 * rng.normal(), 10.0 * t / 0.2};  // facade at y = 0
      } else if (t < 0.8) {
        point = {x, 60.0 * (t - 0.2) / 0.6, 0.02 * rng.normal()};  // ground
      } else {
        point = {x, 60.0 + 0.02 * rng.normal(), 10.0 * (1.0 - t) / 0.2};  // facade at y = 60
      }
      cloud.setWorldPoint(p, point);
    }
  }
  if (shuffled) {
    for (std::size_t i = cloud.size() - 1; i > 0; --i) {
      const std::size_t j = rng.next() % (i + 1);
      std::swap(cloud.x()[i], cloud.x()[j]);
      std::swap(cloud.y()[i], cloud.y()[j]);
      std::swap(cloud.z()[i], cloud.z()[j]);
    }
  }
  return cloud;
}

const PointCloud& street5M() {
  static const PointCloud cloud = makeStreet(false);
  return cloud;
}

const PointCloud& street5MShuffled() {
  static const PointCloud cloud = makeStreet(true);
  return cloud;
}

void voxelize(benchmark::State& state, const PointCloud& cloud) {
  if (cloud.empty()) {
    state.SkipWithError("shared data missing: ../shared/data/oakland");
    return;
  }
  VoxelGrid grid(0.1);
  for (auto _ : state) {
    grid.build(cloud);
    benchmark::DoNotOptimize(grid.voxelCount());
  }
  state.counters["points"] = static_cast<double>(cloud.size());
  state.counters["voxels"] = static_cast<double>(grid.voxelCount());
  state.counters["bytes_per_voxel"] = grid.bytesPerVoxel();
  state.counters["ns_per_point"] = benchmark::Counter(
      static_cast<double>(cloud.size()) * static_cast<double>(state.iterations()) * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Cold: a new grid each time (first-touch page faults included), as a one-shot CLI run pays.
void voxelizeCold(benchmark::State& state, const PointCloud& cloud) {
  if (cloud.empty()) {
    state.SkipWithError("shared data missing: ../shared/data/oakland");
    return;
  }
  for (auto _ : state) {
    VoxelGrid grid(0.1);
    grid.build(cloud);
    benchmark::DoNotOptimize(grid.voxelCount());
  }
  state.counters["ns_per_point"] = benchmark::Counter(
      static_cast<double>(cloud.size()) * static_cast<double>(state.iterations()) * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK_CAPTURE(voxelize, oakland_warm, oakland())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(voxelizeCold, oakland_cold, oakland())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(voxelize, street5M_warm, street5M())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(voxelizeCold, street5M_cold, street5M())->Unit(benchmark::kMillisecond);
// Worst case: the same points in random order (every point a cache miss).
BENCHMARK_CAPTURE(voxelize, street5M_shuffled_warm, street5MShuffled())
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
