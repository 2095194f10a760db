// Fast: row prefix sums swept against neighbouring rows ("row sweep"), our own method.
//
// Voxels in (k, j, i) order form rows along x. Per row we keep inclusive prefix sums of the
// moments, so the sum of any run of a row between two x bounds costs two loads. The support cube
// of voxel (i, j, k) is the union of the k x k rows (j + dj, k + dk) cut to [i - h, i + h]; for a
// whole target row these neighbour rows are found by k monotone cursors (no hashing), and each is
// merged once against the target row with two moving pointers. Cost per voxel: one prefix
// difference per non-empty neighbour row; empty rows and empty cells cost nothing, so sparse lidar
// grids pay for what they hold, not for k^3.

#include <algorithm>
#include <atomic>
#include <vector>

#include "core/common/Parallel.h"
#include "core/support/ScanOrder.h"
#include "core/support/SupportSums.h"

namespace lidarscope::core::detail {

namespace {

struct Row {
  std::int32_t k;
  std::int32_t j;
  std::uint32_t begin;  // in sorted voxel order
  std::uint32_t end;
};

bool rowBefore(const Row& row, std::int32_t k, std::int32_t j) {
  return row.k < k || (row.k == k && row.j < j);
}

}  // namespace

void fastSums(const VoxelGrid& grid, int h, int threads, SupportResult& out, TaskContext& task) {
  const auto order = scanOrder(grid, ScanAxis::X);
  const std::size_t count = order.size();
  // Sorted copies: x coordinate and prefix sums per row.
  std::vector<std::int32_t> xs(count);
  std::vector<FixedMoments> prefix(count);
  std::vector<Row> rows;
  rows.reserve(count / 2 + 1);
  for (std::size_t s = 0; s < count; ++s) {
    const VoxelKey& key = grid.key(order[s]);
    xs[s] = key.i;
    if (rows.empty() || rows.back().k != key.k || rows.back().j != key.j) {
      rows.push_back({key.k, key.j, static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(s)});
      prefix[s] = grid.fixedMoments(order[s]);
    } else {
      prefix[s] = prefix[s - 1];
      prefix[s] += grid.fixedMoments(order[s]);
    }
    rows.back().end = static_cast<std::uint32_t>(s + 1);
  }
  task.checkCancelled();

  std::atomic<std::uint64_t> reads{0};
  std::atomic<std::size_t> done{0};
  const int width = 2 * h + 1;
  parallelChunks(rows.size(), 2048, threads, [&](std::size_t firstRow, std::size_t lastRow) {
    task.checkCancelled();
    std::uint64_t localReads = 0;
    // One cursor per dk: the first row at or after (k + dk, j - h); moves forward only.
    std::vector<std::size_t> cursor(static_cast<std::size_t>(width));
    {
      const Row& first = rows[firstRow];
      for (int dk = -h; dk <= h; ++dk) {
        cursor[static_cast<std::size_t>(dk + h)] = static_cast<std::size_t>(
            std::partition_point(rows.begin(), rows.end(),
                                 [&](const Row& row) { return rowBefore(row, first.k + dk, first.j - h); }) -
            rows.begin());
      }
    }
    std::vector<FixedMoments> sums;
    for (std::size_t r = firstRow; r < lastRow; ++r) {
      const Row& target = rows[r];
      const std::uint32_t length = target.end - target.begin;
      sums.assign(length, FixedMoments{});
      for (int dk = -h; dk <= h; ++dk) {
        std::size_t& c = cursor[static_cast<std::size_t>(dk + h)];
        while (c < rows.size() && rowBefore(rows[c], target.k + dk, target.j - h)) {
          ++c;
        }
        for (std::size_t q = c;
             q < rows.size() && rows[q].k == target.k + dk && rows[q].j <= target.j + h; ++q) {
          const Row& neighbour = rows[q];
          // Merge: for each target voxel, the neighbour run within [x - h, x + h].
          std::uint32_t lo = neighbour.begin;
          std::uint32_t hi = neighbour.begin;  // one past the last voxel with x <= target x + h
          for (std::uint32_t t = 0; t < length; ++t) {
            const std::int32_t x = xs[target.begin + t];
            while (lo < neighbour.end && xs[lo] < x - h) {
              ++lo;
            }
            if (hi < lo) {
              hi = lo;
            }
            while (hi < neighbour.end && xs[hi] <= x + h) {
              ++hi;
            }
            if (hi > lo) {
              sums[t] += prefix[hi - 1];
              if (lo > neighbour.begin) {
                sums[t] -= prefix[lo - 1];
              }
              localReads += lo > neighbour.begin ? 2 : 1;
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
