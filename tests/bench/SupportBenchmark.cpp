// Support sums on the Oakland blocks (614,627 points, 0.1 m voxels) per method and radius.
// Run: build/release/tests/bench/bench_support --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include "core/grid/VoxelGrid.h"
#include "core/io/CloudIo.h"
#include "core/support/SupportSums.h"
#include "tests/support/TestData.h"

namespace {

using namespace lidarscope::core;

const VoxelGrid* oaklandGrid() {
  static const VoxelGrid* grid = []() -> const VoxelGrid* {
    PointCloud all;
    for (const auto& block : lidarscope::test::oaklandBlocks()) {
      all.append(io::readCloud(block).cloud);
    }
    if (all.empty()) {
      return nullptr;
    }
    auto* built = new VoxelGrid(0.1);
    built->build(all);
    built->find({0, 0, 0});
    return built;
  }();
  return grid;
}

void support(benchmark::State& state, SupportMethod method, int threads) {
  const VoxelGrid* grid = oaklandGrid();
  if (grid == nullptr) {
    state.SkipWithError("shared data missing: ../shared/data/oakland");
    return;
  }
  SupportParameters parameters;
  parameters.method = method;
  parameters.radius = static_cast<double>(state.range(0)) / 10.0;
  parameters.threads = threads;
  SupportResult result;
  for (auto _ : state) {
    computeSupportSums(*grid, parameters, result);
    benchmark::DoNotOptimize(result.sums.data());
  }
  state.counters["voxels"] = static_cast<double>(result.stats.voxels);
  state.counters["ns_per_voxel"] = 1e9 * result.stats.secondsPerVoxel();
  state.counters["reads_per_voxel"] = result.stats.readsPerVoxel();
  state.counters["reuse"] = result.stats.reuseFraction();
}

BENCHMARK_CAPTURE(support, fast_1thread, SupportMethod::Fast, 1)
    ->DenseRange(1, 10)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(support, fast_2threads, SupportMethod::Fast, 2)
    ->DenseRange(1, 10)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(support, direct_1thread, SupportMethod::Direct, 1)
    ->Arg(2)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(support, default_x, SupportMethod::DefaultScan, 1)
    ->Arg(2)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(support, optimized, SupportMethod::OptimizedScan, 1)
    ->Arg(2)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
