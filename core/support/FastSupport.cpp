// Fast: row prefix sums swept against neighbouring rows ("row sweep"), our own method.
//
// Voxels in (k, j, i) order form rows along x. The support cube of voxel (i, j, k) is the union of
// the k x k rows (j + dj, k + dk) cut to [i - h, i + h]. For a whole target row these neighbour
// rows are found by k monotone cursors (no hashing), and each is swept once against the target row
// with a sliding window (add the voxel entering at x + h, subtract the one leaving at x - h).
// Every occupied voxel of a neighbour row is read at most twice per sweep; empty rows and empty
// cells cost nothing, so sparse lidar grids pay for what they hold, not for k^3.

#include <algorithm>
#include <atomic>
#include <vector>

#include "core/common/HugePages.h"
#include "core/common/Parallel.h"
#include "core/support/ScanOrder.h"
#include "core/support/SupportSums.h"

namespace lidarscope::core::detail {

namespace {

std::uint32_t biased(std::int32_t c) { return static_cast<std::uint32_t>(c) ^ 0x80000000U; }

bool rowBefore(const SweepRow& row, std::uint32_t k, std::uint32_t j) {
  return row.k < k || (row.k == k && row.j < j);
}

}  // namespace

void fastSums(const VoxelGrid& grid, int h, int threads, SupportResult& out, TaskContext& task) {
  // Batch-built grids are already in (k, j, i) order; others get a sorted permutation.
  const std::size_t count = grid.voxelCount();
  SupportWorkspace& work = out.workspace;
  const std::vector<std::uint32_t>& order = work.order;
  const bool identity = scanOrder(grid, ScanAxis::X, work.order, work.sortItems);
  // Sorted copies of what the sweep reads: x per voxel (4 bytes) and the moments (only when the
  // grid is not already sorted), plus one record per row.
  std::vector<std::int32_t>& xs = work.xs;
  resizeHuge(xs, count);
  // Inclusive prefix sums of the moments along each row: a run's sum is two loads.
  std::vector<FixedMoments>& prefix = work.sortedMoments;
  resizeHuge(prefix, count);
  std::vector<SweepRow>& rows = work.rows;
  rows.clear();
  for (std::size_t s = 0; s < count; ++s) {
    const VoxelKey& key = grid.key(order[s]);
    xs[s] = key.i;
    if (rows.empty() || rows.back().k != biased(key.k) || rows.back().j != biased(key.j)) {
      rows.push_back({biased(key.k), biased(key.j), static_cast<std::uint32_t>(s), 0, key.i, key.i});
      prefix[s] = grid.fixedMoments(order[s]);
    } else {
      prefix[s] = prefix[s - 1];
      prefix[s] += grid.fixedMoments(order[s]);
    }
    rows.back().end = static_cast<std::uint32_t>(s + 1);
    rows.back().last = key.i;
  }
  static_cast<void>(identity);
  task.checkCancelled();

  std::atomic<std::uint64_t> reads{0};
  std::atomic<std::size_t> done{0};
  const int width = 2 * h + 1;
  parallelChunks(rows.size(), 4096, threads, [&](std::size_t firstRow, std::size_t lastRow) {
    task.checkCancelled();
    std::uint64_t localReads = 0;
    // One cursor per dk: the first row at or after (k + dk, j - h); moves forward only.
    std::vector<std::size_t> cursor(static_cast<std::size_t>(width));
    const SweepRow& first = rows[firstRow];
    const auto offset = [](std::uint32_t c, int d) { return c + static_cast<std::uint32_t>(d); };
    for (int dk = -h; dk <= h; ++dk) {
      cursor[static_cast<std::size_t>(dk + h)] = static_cast<std::size_t>(
          std::partition_point(rows.begin(), rows.end(),
                               [&](const SweepRow& row) {
                                 return rowBefore(row, offset(first.k, dk), offset(first.j, -h));
                               }) -
          rows.begin());
    }
    std::vector<FixedMoments> sums;
    for (std::size_t r = firstRow; r < lastRow; ++r) {
      const SweepRow& target = rows[r];
      const std::uint32_t length = target.end - target.begin;
      if (sums.size() < length) {
        sums.resize(length);
      }
      std::fill(sums.begin(), sums.begin() + length, FixedMoments{});
      const std::int32_t* targetX = xs.data() + target.begin;
      const std::uint32_t jLow = offset(target.j, -h);
      const std::uint32_t jHigh = offset(target.j, h);
      for (int dk = -h; dk <= h; ++dk) {
        std::size_t& c = cursor[static_cast<std::size_t>(dk + h)];
        const std::uint32_t kRow = offset(target.k, dk);
        while (c < rows.size() && rowBefore(rows[c], kRow, jLow)) {
          ++c;
        }
        for (std::size_t q = c; q < rows.size() && rows[q].k == kRow && rows[q].j <= jHigh; ++q) {
          const SweepRow& neighbour = rows[q];
          // Rows that end before the target row's reach, or start after it, add nothing.
          if (neighbour.last < target.first - h || neighbour.first > target.last + h) {
            continue;
          }
          const std::uint32_t begin = neighbour.begin;
          const std::uint32_t end = neighbour.end;
          // lo: first voxel with x >= target x - h; hi: one past the last with x <= target x + h.
          std::uint32_t lo = begin;
          std::uint32_t hi = begin;
          for (std::uint32_t t = 0; t < length; ++t) {
            const std::int32_t x = targetX[t];
            while (lo < end && xs[lo] < x - h) {
              ++lo;
            }
            if (hi < lo) {
              hi = lo;
            }
            while (hi < end && xs[hi] <= x + h) {
              ++hi;
            }
            if (hi > lo) {
              sums[t] += prefix[hi - 1];
              if (lo > begin) {
                sums[t] -= prefix[lo - 1];
              }
              localReads += lo > begin ? 2 : 1;
            }
          }
        }
      }
      for (std::uint32_t t = 0; t < length; ++t) {
        out.sums[order[target.begin + t]] = sums[t];
      }
    }
    reads += localReads;
    task.reportProgress(static_cast<double>(done += lastRow - firstRow) / static_cast<double>(rows.size()),
                        "support");
  });
  out.stats.reads = reads;
}

}  // namespace lidarscope::core::detail
