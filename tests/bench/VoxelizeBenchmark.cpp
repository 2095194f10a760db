// Voxelisation speed: the seven Oakland part3 blocks concatenated (614,627 points) and a
// synthetic 5M-point cloud, 0.1 m voxels. Run: build/release/tests/bench/bench_voxelize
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

const PointCloud& synthetic5M() {
  // A street-like mix: ground plane, two facades, noise; 100 x 60 m.
  static const PointCloud cloud = [] {
    PointCloud ground = lidarscope::test::flatGround(5000000, 100.0, 60.0, 0.02, 51);
    lidarscope::test::Rng rng(52);
    for (std::size_t i = 0; i < ground.size(); i += 3) {
      ground.z()[i] = static_cast<float>(rng.uniform(0.0, 10.0));
      ground.y()[i] = (i % 2 == 0) ? 0.0F : 60.0F;
    }
    return ground;
  }();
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
  state.counters["ms_per_Mpoint"] = benchmark::Counter(
      static_cast<double>(cloud.size()) / 1e3 * static_cast<double>(state.iterations()),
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
  state.counters["ms_per_Mpoint"] = benchmark::Counter(
      static_cast<double>(cloud.size()) / 1e3 * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK_CAPTURE(voxelize, oakland_warm, oakland())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(voxelizeCold, oakland_cold, oakland())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(voxelize, synthetic5M_warm, synthetic5M())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(voxelizeCold, synthetic5M_cold, synthetic5M())->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
