// Fast: a separable sweep along x with running sums, LidarScope's own method (in neither paper).
//
// The cube sum S(i, j, k) = sum over dk, dj, di in [-h, h] of M(i + di, j + dj, k + dk) is taken
// one axis at a time. Voxels are visited in x order. While the sweep stands at slab x, every
// voxel with x' in [x - h, x + h] (the x window) has been added into the running sums
// R(j', k') for j' in [j - h, j + h] and every voxel that left the window subtracted again, so
// R(j, k) = sum over dj, di of M(x + di, j + dj, k): the x and y stages at once. A voxel's cube
// sum is then the cells R(j, k + dk): at most 2h + 1 reads. Per voxel the work is 2 (2h + 1) cell
// updates over consecutive memory and those reads, with no search, whatever the grid's sparsity
// (a sweep over neighbour rows would visit many rows holding a single voxel).
//
// R lives only where it can be non-zero: the occupied (j, k) rows dilated by h along j, numbered
// in (k, j) order, so that the 2h + 1 cells a voxel updates are consecutive; a voxel reads only
// the cells (j, k + dk) that some row reaches (flat ground: 2 or 3 of them). Integer sums
// (FixedMoments) make every add and subtract exact: the result equals direct summation bit for
// bit, and R is all zero again when the sweep ends, so warm runs clear nothing.
//
// Threads take bands of z layers: a band sweeps the voxels of its layers and of h layers either
// side (they feed its cells), and writes the sums of its own layers only. The sums do not depend
// on the banding.

#include <algorithm>
#include <atomic>
#include <limits>
#include <vector>

#include "core/common/HugePages.h"
#include "core/common/Parallel.h"
#include "core/support/SupportSums.h"
#include "core/support/detail/MomentKernels.h"
#include "core/support/detail/ScanOrder.h"
#include "core/support/detail/StreamingMethods.h"
#include "core/support/detail/SupportWorkspace.h"

namespace lidarscope::core::detail {

namespace {

constexpr std::uint32_t kNotTarget = std::numeric_limits<std::uint32_t>::max();

std::uint32_t biased(std::int32_t c) { return static_cast<std::uint32_t>(c) ^ 0x80000000U; }

/// One z layer: its rows [firstRow, lastRow) in (k, j) order.
struct LayerSpan {
  std::size_t firstRow;
  std::size_t lastRow;
};

/// A band: its target rows [targetFirst, targetLast) and the source rows [sourceFirst,
/// sourceLast) that reach them (the target rows plus h layers either side).
struct BandRange {
  std::size_t sourceFirst;
  std::size_t sourceLast;
  std::size_t targetFirst;
  std::size_t targetLast;
};

/// Cuts the layers into at most `wanted` bands of about equal voxel counts, each at least 4h
/// layers thick so the halo sweeps (2h layers) stay below half of the band's work.
std::vector<BandRange> layerBands(const std::vector<SweepRow>& rows, std::size_t voxels, int h,
                                  int wanted) {
  std::vector<LayerSpan> layers;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (layers.empty() || rows[layers.back().firstRow].k != rows[r].k) {
      layers.push_back({r, r});
    }
    layers.back().lastRow = r + 1;
  }
  const auto voxelsBefore = [&](std::size_t row) {
    return row < rows.size() ? static_cast<std::size_t>(rows[row].begin) : voxels;
  };
  const std::size_t minLayers = static_cast<std::size_t>(4 * h);
  const std::size_t bands = std::max<std::size_t>(
      1, std::min<std::size_t>(static_cast<std::size_t>(wanted), layers.size() / minLayers));
  std::vector<BandRange> out;
  std::size_t layer = 0;
  for (std::size_t b = 0; b < bands && layer < layers.size(); ++b) {
    const std::size_t firstLayer = layer;
    const std::size_t goal = voxels * (b + 1) / bands;
    layer += minLayers;
    while (layer < layers.size() &&
           (b + 1 == bands || voxelsBefore(layers[layer].firstRow) < goal)) {
      ++layer;
    }
    layer = std::min(layer, layers.size());
    BandRange band{};
    band.targetFirst = layers[firstLayer].firstRow;
    band.targetLast = layers[layer - 1].lastRow;
    const std::uint32_t kLow = rows[band.targetFirst].k - static_cast<std::uint32_t>(h);
    const std::uint32_t kHigh = rows[band.targetLast - 1].k + static_cast<std::uint32_t>(h);
    std::size_t s = firstLayer;
    while (s > 0 && rows[layers[s - 1].firstRow].k >= kLow) {
      --s;
    }
    std::size_t e = layer;
    while (e < layers.size() && rows[layers[e].firstRow].k <= kHigh) {
      ++e;
    }
    band.sourceFirst = layers[s].firstRow;
    band.sourceLast = layers[e - 1].lastRow;
    out.push_back(band);
  }
  return out;
}

class BandSweep {
 public:
  /// done counts the voxels whose sums are written, over all bands (for progress).
  BandSweep(const VoxelGrid& grid, const std::vector<std::uint32_t>& order,
            const std::vector<SweepRow>& rows, int h, SweepBand& work,
            std::atomic<std::size_t>& done)
      : m_grid(grid),
        m_order(order),
        m_rows(rows),
        m_h(h),
        m_width(2 * h + 1),
        m_work(work),
        m_done(done) {}

  /// Writes the sums of the band's target voxels into sums; returns the reads.
  std::uint64_t run(const BandRange& band, std::vector<FixedMoments>& sums, TaskContext& task) {
    const std::uint32_t cells = numberCells(band);
    const std::uint64_t reads = listReadCells(band);
    sortEvents(band);
    prepareRunning(cells);
    sweep(sums, task);
    return reads;
  }

 private:
  std::size_t voxelEnd(std::size_t row) const {
    return row + 1 < m_rows.size() ? m_rows[row + 1].begin : m_order.size();
  }

  /// Numbers the dilated cells of the source rows; returns their count.
  std::uint32_t numberCells(const BandRange& band) {
    m_intervals.clear();
    reserveHugeToFill(m_intervals, band.sourceLast - band.sourceFirst);  // at most one per row
    resizeHuge(m_work.cellBase, band.sourceLast - band.sourceFirst);
    const auto h = static_cast<std::uint32_t>(m_h);
    std::uint32_t next = 0;
    for (std::size_t r = band.sourceFirst; r < band.sourceLast; ++r) {
      const SweepRow& row = m_rows[r];
      const std::uint32_t low = row.j - h;
      const std::uint32_t high = row.j + h;
      if (m_intervals.empty() || m_intervals.back().k != row.k ||
          low > m_intervals.back().jLast + 1) {
        m_intervals.push_back({row.k, low, high, next});
      } else {
        m_intervals.back().jLast = high;  // rows come in j order: the interval grows at its end
      }
      const CellInterval& interval = m_intervals.back();
      m_work.cellBase[r - band.sourceFirst] = interval.base + (low - interval.jFirst);
      next = interval.base + (interval.jLast - interval.jFirst + 1);
    }
    return next;
  }

  /// For each target row the cells (j, k + dk), dk = -h..h, that some row reaches (the others
  /// stay zero: a flat ground reads 2 or 3 of them whatever k); returns the reads they cost. The
  /// cells are listed column by column (j), each column in layer order, so a row's cells are the
  /// consecutive entries of its column with layers in [k - h, k + h]: two cursors per column find
  /// them as the target rows come in (k, j) order, in time linear in the cells and rows (a cursor
  /// per dk would cost 2h + 1 steps per row).
  std::uint64_t listReadCells(const BandRange& band) {
    std::uint32_t jLow = std::numeric_limits<std::uint32_t>::max();
    std::uint32_t jHigh = 0;
    for (const CellInterval& interval : m_intervals) {
      jLow = std::min(jLow, interval.jFirst);
      jHigh = std::max(jHigh, interval.jLast);
    }
    const std::size_t columns = std::size_t{jHigh - jLow} + 1;
    // Entries per column from a difference array over the intervals, then their starts.
    std::vector<std::uint32_t>& start = m_work.columnStart;
    start.assign(columns + 2, 0);
    for (const CellInterval& interval : m_intervals) {
      ++start[interval.jFirst - jLow + 1];
      --start[interval.jLast - jLow + 2];
    }
    for (std::size_t c = 1; c <= columns; ++c) {
      start[c] += start[c - 1];  // now the entries of column c - 1
    }
    start[0] = 0;
    for (std::size_t c = 1; c <= columns; ++c) {
      start[c] += start[c - 1];  // now the first entry of column c
    }
    const std::size_t cells = start[columns];
    resizeHuge(m_work.columnCells, cells);
    resizeHuge(m_work.columnLayer, cells);
    m_work.columnLow.assign(start.begin(), start.begin() + static_cast<std::ptrdiff_t>(columns));
    std::vector<std::uint32_t>& fill = m_work.columnHigh;  // the high cursors' buffer, lent
    fill.assign(start.begin(), start.begin() + static_cast<std::ptrdiff_t>(columns));
    for (const CellInterval& interval :
         m_intervals) {  // (k, j) order: each column fills in k order
      for (std::uint32_t j = interval.jFirst; j <= interval.jLast; ++j) {
        const std::uint32_t at = fill[j - jLow]++;
        m_work.columnCells[at] = interval.base + (j - interval.jFirst);
        m_work.columnLayer[at] = interval.k;
      }
    }
    fill.assign(start.begin(), start.begin() + static_cast<std::ptrdiff_t>(columns));
    std::vector<std::uint32_t>& low = m_work.columnLow;
    std::vector<std::uint32_t>& high = m_work.columnHigh;
    const std::uint32_t* layer = m_work.columnLayer.data();
    const auto h = static_cast<std::uint32_t>(m_h);
    const std::size_t targets = band.targetLast - band.targetFirst;
    resizeHuge(m_work.readWindows, targets);
    std::uint64_t reads = 0;
    for (std::size_t t = 0; t < targets; ++t) {
      const std::size_t r = band.targetFirst + t;
      const SweepRow& row = m_rows[r];
      const std::size_t c = row.j - jLow;
      const std::uint32_t end = start[c + 1];
      std::uint32_t first = low[c];
      while (first < end && layer[first] + h < row.k) {
        ++first;
      }
      std::uint32_t last = std::max(high[c], first);
      while (last < end && layer[last] <= row.k + h) {
        ++last;
      }
      low[c] = first;
      high[c] = last;
      m_work.readWindows[t] = {first, last};
      reads += std::uint64_t{last - first} * (voxelEnd(r) - row.begin);
    }
    return reads;
  }

  /// The band's voxels as events in x order (a stable counting sort: (k, j) order within a slab,
  /// so the running sums are visited in memory order).
  void sortEvents(const BandRange& band) {
    const std::size_t first = m_rows[band.sourceFirst].begin;
    const std::size_t last = voxelEnd(band.sourceLast - 1);
    std::int32_t xMin = std::numeric_limits<std::int32_t>::max();
    std::int32_t xMax = std::numeric_limits<std::int32_t>::min();
    for (std::size_t s = first; s < last; ++s) {
      const std::int32_t x = m_grid.key(m_order[s]).i;
      xMin = std::min(xMin, x);
      xMax = std::max(xMax, x);
    }
    const std::size_t count = last - first;
    resizeHuge(m_work.events, count);
    const std::size_t span = static_cast<std::size_t>(static_cast<std::int64_t>(xMax) - xMin) + 1;
    std::vector<std::uint32_t>& histogram = m_work.histogram;
    histogram.assign(span + 1, 0);
    for (std::size_t s = first; s < last; ++s) {
      ++histogram[static_cast<std::size_t>(m_grid.key(m_order[s]).i - xMin) + 1];
    }
    for (std::size_t b = 1; b <= span; ++b) {
      histogram[b] += histogram[b - 1];
    }
    for (std::size_t r = band.sourceFirst; r < band.sourceLast; ++r) {
      const std::uint32_t cell = m_work.cellBase[r - band.sourceFirst];
      const bool target = r >= band.targetFirst && r < band.targetLast;
      const auto readRow = target ? static_cast<std::uint32_t>(r - band.targetFirst) : kNotTarget;
      for (std::size_t s = m_rows[r].begin; s < voxelEnd(r); ++s) {
        const std::uint32_t voxel = m_order[s];
        const std::int32_t x = m_grid.key(voxel).i;
        m_work.events[histogram[static_cast<std::size_t>(x - xMin)]++] = {x, cell, readRow, voxel};
      }
    }
  }

  void prepareRunning(std::uint32_t cells) {
    std::vector<FixedMoments>& running = m_work.running;
    if (!m_work.runningClean) {
      std::fill(running.begin(), running.end(), FixedMoments{});
      m_work.runningClean = true;
    }
    if (running.size() < cells) {
      resizeHuge(running, cells);  // new cells are zero
    }
  }

  void sweep(std::vector<FixedMoments>& sums, TaskContext& task) {
    const std::vector<SweepEvent>& events = m_work.events;
    FixedMoments* running = m_work.running.data();
    const std::uint32_t* columnCells = m_work.columnCells.data();
    const ReadWindow* readWindows = m_work.readWindows.data();
    const std::size_t count = events.size();
    const std::size_t width = static_cast<std::size_t>(m_width);
    const auto update = [&](const SweepEvent& e, bool add) {
      const FixedMoments& m = m_grid.fixedMoments(e.voxel);
      if (add) {
        addToEach(running + e.cell, width, m);
      } else {
        subtractFromEach(running + e.cell, width, m);
      }
    };
    // Events come in x order, voxels in (k, j, i) order: the moments are gathered at random, so
    // they are fetched ahead of both the entering and the leaving front.
    constexpr std::size_t kAhead = 16;
    const auto fetchAhead = [&](std::size_t e) {
      if (e + kAhead < count) {
        const auto* m =
            reinterpret_cast<const char*>(&m_grid.fixedMoments(events[e + kAhead].voxel));
        __builtin_prefetch(m);
        __builtin_prefetch(m + sizeof(FixedMoments) - 1);
      }
    };
    m_work.runningClean = false;  // until every voxel has left the window again
    std::size_t entering = 0;
    std::size_t leaving = 0;
    std::size_t written = 0;
    const auto reportWritten = [&] {
      const double fraction =
          static_cast<double>(m_done += written) / static_cast<double>(m_order.size());
      written = 0;
      task.reportProgress(std::min(fraction, 1.0), "support");
    };
    for (std::size_t q = 0, nextCheck = kCheckEvery; q < count;) {
      if (q >= nextCheck) {  // between slabs: the running sums hold a partial window
        nextCheck = q + kCheckEvery;
        reportWritten();
        task.checkCancelled();
      }
      const std::int32_t x = events[q].x;
      while (entering < count && events[entering].x <= x + m_h) {
        fetchAhead(entering);
        update(events[entering++], true);
      }
      while (leaving < count && events[leaving].x < x - m_h) {
        fetchAhead(leaving);
        update(events[leaving++], false);
      }
      for (; q < count && events[q].x == x; ++q) {
        const SweepEvent& e = events[q];
        if (e.readRow == kNotTarget) {
          continue;
        }
        const ReadWindow window = readWindows[e.readRow];
        sumAt(running, columnCells + window.first, window.last - window.first, sums[e.voxel]);
        ++written;
      }
    }
    while (leaving < count) {
      fetchAhead(leaving);
      update(events[leaving++], false);
    }
    m_work.runningClean = true;
    reportWritten();
  }

  static constexpr std::size_t kCheckEvery = 65536;  ///< events between cancel checks

  const VoxelGrid& m_grid;
  const std::vector<std::uint32_t>& m_order;
  const std::vector<SweepRow>& m_rows;
  const int m_h;
  const int m_width;
  SweepBand& m_work;
  std::atomic<std::size_t>& m_done;
  std::vector<CellInterval>& m_intervals{m_work.intervals};
};

}  // namespace

void fastSums(const VoxelGrid& grid, int h, int threads, SupportResult& out, TaskContext& task) {
  const std::size_t count = grid.voxelCount();
  SupportWorkspace& work = out.workspace.get();
  scanOrder(grid, ScanAxis::X, work.order, work.sortItems);  // (k, j, i): batch grids already are
  // The rows are counted first and their buffer sized once: grown by push_back it would be copied
  // and faulted in page by page.
  const auto startsRow = [&](std::size_t s) {
    if (s == 0) {
      return true;
    }
    const VoxelKey& key = grid.key(work.order[s]);
    const VoxelKey& before = grid.key(work.order[s - 1]);
    return key.k != before.k || key.j != before.j;
  };
  std::size_t rowCount = 0;
  for (std::size_t s = 0; s < count; ++s) {
    rowCount += startsRow(s) ? 1 : 0;
  }
  std::vector<SweepRow>& rows = work.rows;
  resizeHuge(rows, rowCount);
  for (std::size_t s = 0, r = 0; s < count; ++s) {
    if (startsRow(s)) {
      const VoxelKey& key = grid.key(work.order[s]);
      rows[r++] = {biased(key.k), biased(key.j), static_cast<std::uint32_t>(s)};
    }
  }
  out.stats.reads = 2 * std::uint64_t{count};
  if (rows.empty()) {
    return;
  }
  task.checkCancelled();
  const std::vector<BandRange> bands = layerBands(rows, count, h, effectiveThreads(threads));
  if (work.bands.size() < bands.size()) {
    work.bands.resize(bands.size());
  }
  std::atomic<std::uint64_t> reads{0};
  std::atomic<std::size_t> done{0};
  parallelChunks(bands.size(), 1, threads, [&](std::size_t first, std::size_t last) {
    for (std::size_t b = first; b < last; ++b) {
      BandSweep sweep(grid, work.order, rows, h, work.bands[b], done);
      reads += sweep.run(bands[b], out.sums, task);
    }
  });
  out.stats.reads += reads;
}

// Over a stream's dirty voxels the sweep runs along x rows instead: the dirty voxels in (k, j, i)
// order form runs whose gaps stay within the cube's width; a run reads each of its (2h+1)^2
// neighbouring rows once, from one row lookup, and takes every voxel's share of that row from
// prefix sums over the row's cells with a window that only moves forward. Runs write only their
// own voxels' sums, so big lists run on every thread.

namespace {

/// Adds to sums[q] the moments of the cells [begin, begin + n) of a row (sorted along it) that lie
/// within h of centre(q), for q in [0, m); centres ascend with q.
template <typename Centre>
void sweepRow(const VoxelGrid& grid, const RowIndex::Entry* begin, std::size_t n, std::size_t m,
              int h, Centre&& centre, FixedMoments* sums, std::vector<FixedMoments>& cellPrefix) {
  cellPrefix.resize(n + 1);
  cellPrefix[0] = FixedMoments{};
  for (std::size_t i = 0; i < n; ++i) {
    cellPrefix[i + 1] = cellPrefix[i];
    cellPrefix[i + 1] += grid.fixedMoments(begin[i].voxel);
  }
  std::size_t j0 = 0;  // cells within h of the centre: [j0, j1)
  std::size_t j1 = 0;
  for (std::size_t q = 0; q < m; ++q) {
    const std::int32_t at = centre(q);
    while (j0 < n && begin[j0].at < at - h) {
      ++j0;
    }
    while (j1 < n && begin[j1].at <= at + h) {
      ++j1;
    }
    sums[q] += cellPrefix[j1];
    sums[q] -= cellPrefix[j0];
  }
}

}  // namespace

void fastDirtySums(const VoxelGrid& grid, const RowIndex& rows, int h,
                   const std::vector<std::uint32_t>& dirty, int threads,
                   std::vector<FixedMoments>& sums, std::vector<std::uint32_t>& order,
                   std::vector<std::uint32_t>& runStarts, DirtySumsCounters& counters) {
  sortRowMajor(grid, dirty, order);
  runStarts.clear();
  for (std::size_t r0 = 0; r0 < order.size(); r0 = runEnd(grid, order, r0, h)) {
    runStarts.push_back(static_cast<std::uint32_t>(r0));
  }
  runStarts.push_back(static_cast<std::uint32_t>(order.size()));
  std::atomic<std::uint64_t> reads{0};
  const int workers = order.size() < kParallelDirtyVoxels ? 1 : threads;
  parallelChunks(runStarts.size() - 1, 64, workers, [&](std::size_t firstRun, std::size_t lastRun) {
    RowScratch scratch;
    std::vector<FixedMoments>& runSums = scratch.own;
    for (std::size_t run = firstRun; run < lastRun; ++run) {
      const std::size_t r0 = runStarts[run];
      const std::size_t r1 = runStarts[run + 1];
      const std::size_t m = r1 - r0;
      runSums.assign(m, FixedMoments{});
      const VoxelKey& first = grid.key(order[r0]);
      const std::int32_t lo = first.i - h;
      const std::int32_t hi = grid.key(order[r1 - 1]).i + h;
      forCellsInReach(
          rows, first, h, lo, hi, scratch, [&](const RowIndex::Entry* cells, std::size_t n) {
            sweepRow(
                grid, cells, n, m, h, [&](std::size_t q) { return grid.key(order[r0 + q]).i; },
                runSums.data(), scratch.cellPrefix);
          });
      for (std::size_t q = 0; q < m; ++q) {
        sums[order[r0 + q]] = runSums[q];
      }
    }
    reads += scratch.reads;
  });
  counters.reads += reads;
}

}  // namespace lidarscope::core::detail
