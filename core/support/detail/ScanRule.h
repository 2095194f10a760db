#pragma once
// Lalonde et al.'s scan rule, the one home of what the default and optimized scans share, for
// the batch grid (ScanSupport.cpp, cells through the voxel hash) and the streaming engine
// (StreamingSupport, cells through its row index): a voxel whose computed neighbour lies
// d <= h voxels behind along an axis (2 d < k) takes that neighbour's cube sums and moves them,
// subtracting the d slabs that left the cube and adding the d that entered (2 d k^2 reads
// instead of k^3); the optimized scan takes the nearest such neighbour along any axis.

#include <array>
#include <cstdint>

#include "core/grid/FixedMoments.h"

namespace lidarscope::core {

/// Whether a computed voxel `gap` voxels behind is reused (gap > 0 and 2 gap < k = 2h + 1).
constexpr bool scanReuses(int gap, int h) noexcept { return gap > 0 && gap <= h; }

/// The slab rule: `sums`, the cube sums around a voxel at coordinate `fromAlong` on `axis`, become
/// those of the voxel `gap` further along it. addSlab(axis, at, subtract, sums) adds (or
/// subtracts) the cube's cells in the slab at coordinate `at` along `axis` and returns its reads:
/// the caller's way to the cells.
template <class AddSlab>
std::uint64_t slideCubeSums(int axis, std::int32_t fromAlong, int gap, int h, FixedMoments& sums,
                            AddSlab&& addSlab) {
  std::uint64_t reads = 0;
  for (int t = 0; t < gap; ++t) {
    reads += addSlab(axis, fromAlong - h + t, true, sums);
    reads += addSlab(axis, fromAlong + h + 1 + t, false, sums);
  }
  return reads;
}

/// The neighbour the optimized scan reuses: of the gaps behind along x, y and z (0: none), the
/// smallest the rule allows, the lowest axis on a tie; axis -1 when none is allowed.
struct ScanNeighbour {
  int axis = -1;
  int gap = 0;
};
inline ScanNeighbour nearestScanNeighbour(const std::array<int, 3>& gaps, int h) noexcept {
  ScanNeighbour best;
  for (int axis = 0; axis < 3; ++axis) {
    const int gap = gaps[static_cast<std::size_t>(axis)];
    if (scanReuses(gap, h) && (best.axis < 0 || gap < best.gap)) {
      best = {axis, gap};
    }
  }
  return best;
}

}  // namespace lidarscope::core
