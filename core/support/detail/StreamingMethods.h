#pragma once
// The support methods over a stream's dirty voxels, which StreamingSupport dispatches to. Each
// lives beside its method's batch version: DirectSupport.cpp, ScanSupport.cpp, FastSupport.cpp
// (the incremental update, a streaming method only, is IncrementalSupport.h). Every one writes
// sums[v] for the dirty voxels only, exactly (the same FixedMoments as summing the cube).

#include <cstdint>
#include <vector>

#include "core/grid/FixedMoments.h"
#include "core/grid/RowIndex.h"
#include "core/grid/VoxelGrid.h"
#include "core/support/SupportMethod.h"
#include "core/support/detail/RowCubes.h"

namespace lidarscope::core::detail {

/// Dirty voxels from which a method runs on all the threads it is given (below, handing work
/// over costs more than it saves).
inline constexpr std::size_t kParallelDirtyVoxels = 4096;

struct DirtySumsCounters {
  std::uint64_t reads = 0;  ///< row lookups plus occupied cells visited
  std::size_t reused = 0;   ///< scans: dirty voxels whose sums came from a computed neighbour
};

/// Direct: each dirty voxel sums its cube again.
void directDirtySums(const VoxelGrid& grid, const RowIndex& rows, int h,
                     const std::vector<std::uint32_t>& dirty, int threads,
                     std::vector<FixedMoments>& sums, DirtySumsCounters& counters);

/// Lalonde et al.'s scans: in rows along scanAxis (default scan) or in (k, j, i) order reusing
/// the nearest computed dirty voxel behind along any axis (optimized), each voxel with a computed
/// neighbour d <= h voxels behind moving that neighbour's sums by its slabs, the others summing
/// their cube. `rows` must keep rows along x and along the axis after each scanned axis.
void scanDirtySums(const VoxelGrid& grid, const RowIndex& rows, int h, bool optimized,
                   ScanAxis scanAxis, const std::vector<std::uint32_t>& dirty,
                   std::vector<FixedMoments>& sums, RowScratch& scratch,
                   DirtySumsCounters& counters);

/// Fast: the dirty voxels in runs along x rows; a run reads each neighbouring row once and sweeps
/// it with prefix sums for all its voxels. `order` and `runStarts` are scratch.
void fastDirtySums(const VoxelGrid& grid, const RowIndex& rows, int h,
                   const std::vector<std::uint32_t>& dirty, int threads,
                   std::vector<FixedMoments>& sums, std::vector<std::uint32_t>& order,
                   std::vector<std::uint32_t>& runStarts, DirtySumsCounters& counters);

}  // namespace lidarscope::core::detail
