#pragma once
// Lalonde et al.'s scans over the dirty voxels of a stream (the streaming engine's default and
// optimized scan methods; the batch grid's are computeSupportSums). Implemented with the batch
// scans in ScanSupport.cpp, on the rule of ScanRule.h.

#include <cstdint>
#include <functional>
#include <vector>

#include "core/grid/FixedMoments.h"
#include "core/grid/RowIndex.h"
#include "core/grid/VoxelGrid.h"
#include "core/support/SupportMethod.h"

namespace lidarscope::core {

struct ScanCounters {
  std::uint64_t reads = 0;  ///< row lookups plus occupied cells visited for the slabs
  std::size_t reused = 0;   ///< dirty voxels whose sums came from a computed neighbour
};

/// Brings sums[v] up to date for every v in `dirty`: in rows along scanAxis (default scan) or in
/// (k, j, i) order reusing the nearest computed dirty voxel behind along any axis (optimized),
/// each voxel with a computed neighbour d <= h voxels behind moving that neighbour's sums by its
/// slabs (cells through `rows`, which must index rows along the axis after each scanned axis),
/// the others taking cubeSum(v). Exact: the same FixedMoments as any other method.
void scanDirtySums(const VoxelGrid& grid, const RowIndex& rows, int h, bool optimized,
                   ScanAxis scanAxis, const std::vector<std::uint32_t>& dirty,
                   std::vector<FixedMoments>& sums,
                   const std::function<FixedMoments(std::uint32_t)>& cubeSum,
                   ScanCounters& counters);

}  // namespace lidarscope::core
