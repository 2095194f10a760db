// Lalonde et al.'s scans, the one home of the default and optimized scan methods: over a whole
// grid (voxels row by row, cells through the grid's hash) and over a stream's dirty voxels (cells
// through its row index), each voxel reusing a computed neighbour by the rule of ScanRule.h.

#include <absl/container/flat_hash_map.h>

#include <algorithm>
#include <array>
#include <tuple>

#include "core/support/SupportSums.h"
#include "core/support/detail/CubeReader.h"
#include "core/support/detail/ScanOrder.h"
#include "core/support/detail/ScanRule.h"
#include "core/support/detail/StreamingMethods.h"
#include "core/support/detail/SupportWorkspace.h"

namespace lidarscope::core::detail {

namespace {

void resetHistograms(SupportStats& stats) {
  for (auto& histogram : stats.gapHistogram) {
    histogram.assign(static_cast<std::size_t>(stats.k) + 1, 0);
  }
}

/// The slab rule (ScanRule.h) over the grid's hash: `sums` of the cube around `from` move d
/// voxels along axis; returns the reads.
std::uint64_t slideCube(const VoxelGrid& grid, const VoxelKey& from, int axis, int d, int h,
                        FixedMoments& sums) {
  const auto addSlab = [&](int slabAxis, std::int32_t at, bool subtract, FixedMoments& into) {
    VoxelKey lo{from.i - h, from.j - h, from.k - h};
    VoxelKey hi{from.i + h, from.j + h, from.k + h};
    std::int32_t& low = slabAxis == 0 ? lo.i : slabAxis == 1 ? lo.j : lo.k;
    std::int32_t& high = slabAxis == 0 ? hi.i : slabAxis == 1 ? hi.j : hi.k;
    low = high = at;
    return accumulateBox(grid, lo, hi, subtract, into);
  };
  return slideCubeSums(axis, along(from, axis), d, h, sums, addSlab);
}

}  // namespace

void defaultScanSums(const VoxelGrid& grid, int h, ScanAxis scanAxis, SupportResult& out,
                     TaskContext& task) {
  SupportStats& stats = out.stats;
  resetHistograms(stats);
  const int axis = static_cast<int>(scanAxis);
  auto& order = out.workspace.get().order;
  scanOrder(grid, scanAxis, order, out.workspace.get().sortItems);
  grid.find({0, 0, 0});  // build the hash index
  const std::size_t noGap = static_cast<std::size_t>(stats.k);
  for (std::size_t s = 0; s < order.size(); ++s) {
    if ((s & 0x3FFF) == 0) {
      task.checkCancelled();
      task.reportProgress(static_cast<double>(s) / static_cast<double>(order.size()), "support");
    }
    const std::uint32_t v = order[s];
    const VoxelKey& key = grid.key(v);
    FixedMoments sums;
    bool reused = false;
    std::size_t bin = noGap;
    if (s > 0) {
      const std::uint32_t previous = order[s - 1];
      const VoxelKey& before = grid.key(previous);
      if (sameRow(before, key, axis)) {
        const int d = along(key, axis) - along(before, axis);
        bin = std::min<std::size_t>(static_cast<std::size_t>(d), noGap);
        if (scanReuses(d, h)) {
          sums = out.sums[previous];
          stats.reads += slideCube(grid, before, axis, d, h, sums);
          reused = true;
        }
      }
    }
    if (!reused) {
      stats.reads += accumulateCube(grid, key, h, sums);
    }
    stats.reused += reused ? 1 : 0;
    ++stats.gapHistogram[axis][bin];
    out.sums[v] = sums;
  }
}

void optimizedScanSums(const VoxelGrid& grid, int h, SupportResult& out, TaskContext& task) {
  SupportStats& stats = out.stats;
  resetHistograms(stats);
  auto& order = out.workspace.get().order;  // (k, j, i): y- and z-rows come back later
  scanOrder(grid, ScanAxis::X, order, out.workspace.get().sortItems);
  grid.find({0, 0, 0});
  // Last visited voxel of each y-row (same i, k) and z-row (same i, j).
  const auto rowKey = [](std::int32_t a, std::int32_t b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
  };
  absl::flat_hash_map<std::uint64_t, std::uint32_t> lastInY;
  absl::flat_hash_map<std::uint64_t, std::uint32_t> lastInZ;
  lastInY.reserve(order.size());
  lastInZ.reserve(order.size());
  const std::size_t noGap = static_cast<std::size_t>(stats.k);
  for (std::size_t s = 0; s < order.size(); ++s) {
    if ((s & 0x3FFF) == 0) {
      task.checkCancelled();
      task.reportProgress(static_cast<double>(s) / static_cast<double>(order.size()), "support");
    }
    const std::uint32_t v = order[s];
    const VoxelKey& key = grid.key(v);
    // Candidates: the previous result along x, y and z, with their gaps.
    std::int64_t candidate[3] = {-1, -1, -1};
    if (s > 0 && sameRow(grid.key(order[s - 1]), key, 0)) {
      candidate[0] = order[s - 1];
    }
    auto& yEntry = lastInY[rowKey(key.i, key.k)];
    auto& zEntry = lastInZ[rowKey(key.i, key.j)];
    const bool hadY = yEntry != 0;
    const bool hadZ = zEntry != 0;
    if (hadY) candidate[1] = yEntry - 1;  // stored + 1 so that 0 means "none"
    if (hadZ) candidate[2] = zEntry - 1;
    std::array<int, 3> gaps = {0, 0, 0};
    for (int axis = 0; axis < 3; ++axis) {
      if (candidate[axis] < 0) {
        ++stats.gapHistogram[axis][noGap];
        continue;
      }
      const int d =
          along(key, axis) - along(grid.key(static_cast<std::size_t>(candidate[axis])), axis);
      ++stats.gapHistogram[axis][std::min<std::size_t>(static_cast<std::size_t>(d), noGap)];
      gaps[static_cast<std::size_t>(axis)] = d;
    }
    FixedMoments sums;
    const ScanNeighbour best = nearestScanNeighbour(gaps, h);
    if (best.axis >= 0) {
      const auto previous = static_cast<std::uint32_t>(candidate[best.axis]);
      sums = out.sums[previous];
      stats.reads += slideCube(grid, grid.key(previous), best.axis, best.gap, h, sums);
      ++stats.reused;
      ++stats.reusedAlong[best.axis];
    } else {
      stats.reads += accumulateCube(grid, key, h, sums);
    }
    out.sums[v] = sums;
    yEntry = v + 1;
    zEntry = v + 1;
  }
}

void scanDirtySums(const VoxelGrid& grid, const RowIndex& rows, int h, bool optimized,
                   ScanAxis scanAxis, const std::vector<std::uint32_t>& dirty,
                   std::vector<FixedMoments>& sums, RowScratch& scratch,
                   DirtySumsCounters& counters) {
  // Default: rows along the settings' scan axis. Optimized: (z, y, x) order, x fastest, and the
  // nearest computed dirty voxel behind along any axis.
  const auto s = optimized ? std::size_t{0} : static_cast<std::size_t>(scanAxis);
  const std::size_t o1 = (s + 1) % 3;
  const std::size_t o2 = (s + 2) % 3;
  const auto coords = [&](std::uint32_t v) {
    const VoxelKey& k = grid.key(v);
    return std::array<std::int32_t, 3>{k.i, k.j, k.k};
  };
  std::vector<std::uint32_t> order = dirty;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const auto p = coords(a);
    const auto q = coords(b);
    return std::tie(p[o2], p[o1], p[s]) < std::tie(q[o2], q[o1], q[s]);
  });
  // Optimized: where each dirty voxel sits in `order`, to find computed ones behind it.
  absl::flat_hash_map<std::uint64_t, std::uint32_t> position;
  if (optimized) {
    position.reserve(order.size());
    for (std::size_t q = 0; q < order.size(); ++q) {
      position.emplace(grid.key(order[q]).packed(), static_cast<std::uint32_t>(q));
    }
  }
  for (std::size_t q = 0; q < order.size(); ++q) {
    const std::uint32_t u = order[q];
    const auto c = coords(u);
    // The computed dirty voxel to reuse (ScanRule.h): the previous one in its row (default), or
    // the nearest behind along any axis (optimized).
    ScanNeighbour neighbour;
    std::uint32_t from = 0;
    if (optimized) {
      std::array<int, 3> gaps = {0, 0, 0};
      std::array<std::uint32_t, 3> found = {0, 0, 0};
      int bound = h + 1;  // a later axis only matters when nearer
      for (std::size_t a = 0; a < 3; ++a) {
        for (std::int32_t d = 1; d < bound; ++d) {
          std::array<std::int32_t, 3> behind = c;
          behind[a] -= d;
          const auto it = position.find(VoxelKey{behind[0], behind[1], behind[2]}.packed());
          if (it != position.end() && it->second < q) {
            gaps[a] = d;
            found[a] = order[it->second];
            bound = d;
            break;
          }
        }
      }
      neighbour = nearestScanNeighbour(gaps, h);
      if (neighbour.axis >= 0) {
        from = found[static_cast<std::size_t>(neighbour.axis)];
      }
    } else if (q > 0) {
      const auto p = coords(order[q - 1]);
      if (p[o1] == c[o1] && p[o2] == c[o2] && scanReuses(c[s] - p[s], h)) {
        neighbour = {static_cast<int>(s), c[s] - p[s]};
        from = order[q - 1];
      }
    }
    if (neighbour.axis >= 0) {
      // The cells at coordinate `at` along the slab's axis within h of the centre in the other
      // two: 2h+1 rows along the next axis (whose own coordinates are the one after it and the
      // slab's axis, the row index's order).
      const auto addSlab = [&](int axis, std::int32_t at, bool subtract, FixedMoments& into) {
        const std::size_t along = (static_cast<std::size_t>(axis) + 1) % 3;
        const std::size_t other = (static_cast<std::size_t>(axis) + 2) % 3;
        std::uint64_t reads = 0;
        for (std::int32_t d = -h; d <= h; ++d) {
          ++reads;
          const RowIndex::Row& row = rows.row(static_cast<int>(along), c[other] + d, at);
          for (auto it = RowIndex::lowerBound(row, c[along] - h);
               it != row.end() && it->at <= c[along] + h; ++it) {
            ++reads;
            if (subtract) {
              into -= grid.fixedMoments(it->voxel);
            } else {
              into += grid.fixedMoments(it->voxel);
            }
          }
        }
        return reads;
      };
      const auto axis = static_cast<std::size_t>(neighbour.axis);
      FixedMoments moved = sums[from];
      counters.reads +=
          slideCubeSums(neighbour.axis, c[axis] - neighbour.gap, neighbour.gap, h, moved, addSlab);
      sums[u] = moved;
      ++counters.reused;
      continue;
    }
    sums[u] = cubeSumThroughRows(grid, rows, grid.key(u), h, scratch);
  }
}

}  // namespace lidarscope::core::detail
