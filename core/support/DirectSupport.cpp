// Direct: every cell of the cube (or ball) around every occupied voxel, one hash probe per cell;
// over a stream's dirty voxels, every occupied cell of the cube through the row index.

#include <array>
#include <atomic>
#include <vector>

#include "core/common/Parallel.h"
#include "core/support/SupportSums.h"
#include "core/support/detail/CubeReader.h"
#include "core/support/detail/StreamingMethods.h"
#include "core/support/detail/SupportWorkspace.h"

namespace lidarscope::core::detail {

void directSums(const VoxelGrid& grid, int h, bool spherical, int threads, SupportResult& out,
                TaskContext& task) {
  // The cell offsets to visit: the cube, or those whose centre is within h voxels (the ball).
  std::vector<std::array<std::int32_t, 3>> offsets;
  for (int dk = -h; dk <= h; ++dk) {
    for (int dj = -h; dj <= h; ++dj) {
      for (int di = -h; di <= h; ++di) {
        if (!spherical || di * di + dj * dj + dk * dk <= h * h) {
          offsets.push_back({di, dj, dk});
        }
      }
    }
  }
  grid.find({0, 0, 0});  // build the hash index before the workers share it
  std::atomic<std::uint64_t> reads{0};
  std::atomic<std::size_t> done{0};
  const std::size_t count = grid.voxelCount();
  parallelChunks(count, 4096, threads, [&](std::size_t begin, std::size_t end) {
    task.checkCancelled();
    std::uint64_t localReads = 0;
    for (std::size_t v = begin; v < end; ++v) {
      const VoxelKey& key = grid.key(v);
      FixedMoments sums;
      if (!spherical) {
        localReads += accumulateCube(grid, key, h, sums);
      } else {
        for (const auto& o : offsets) {
          ++localReads;
          if (const auto voxel = grid.find({key.i + o[0], key.j + o[1], key.k + o[2]})) {
            sums += grid.fixedMoments(*voxel);
          }
        }
      }
      out.sums[v] = sums;
    }
    reads += localReads;
    task.reportProgress(static_cast<double>(done += end - begin) / static_cast<double>(count),
                        "support");
  });
  out.stats.reads = reads;
}

void directDirtySums(const VoxelGrid& grid, const RowIndex& rows, int h,
                     const std::vector<std::uint32_t>& dirty, int threads,
                     std::vector<FixedMoments>& sums, DirtySumsCounters& counters) {
  // Each dirty voxel writes only its own sums: big lists on every thread.
  std::atomic<std::uint64_t> reads{0};
  const int workers = dirty.size() < kParallelDirtyVoxels ? 1 : threads;
  parallelChunks(dirty.size(), 256, workers, [&](std::size_t begin, std::size_t end) {
    RowScratch scratch;
    for (std::size_t d = begin; d < end; ++d) {
      sums[dirty[d]] = cubeSumThroughRows(grid, rows, grid.key(dirty[d]), h, scratch);
    }
    reads += scratch.reads;
  });
  counters.reads += reads;
}

}  // namespace lidarscope::core::detail
