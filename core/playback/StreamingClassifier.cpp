#include "core/playback/StreamingClassifier.h"

#include <absl/container/flat_hash_map.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <tuple>

#include "core/common/Error.h"
#include "core/common/HugePages.h"
#include "core/common/Parallel.h"
#include "core/grid/RadixSort.h"
#include "core/support/MomentKernels.h"
#include "core/support/ScanSupport.h"
#include "core/support/SupportSums.h"

namespace lidarscope::core {

namespace {
/// Dirty voxels from which features and classes are computed on all the settings' threads.
constexpr std::size_t kParallelDirtyVoxels = 4096;
/// Chunks from which the insert runs on two workers, and the parts the grid's hash takes them in
/// (the follower takes each part's row index entries, touched voxels and moments while the next is
/// hashed).
constexpr std::size_t kOverlappedInsertPoints = 8192;
constexpr std::size_t kOverlappedInsertPart = 2048;
/// The incremental method's blocks of touched voxels: 2^4 = 16 voxels along each axis.
constexpr int kBlockBits = 4;
constexpr std::int32_t kBlockEdge = 1 << kBlockBits;

// Block coordinates (i, j, k) packed so that keys ascend in (k, j, i) order; each fits in 17
// bits (voxel keys have 21).
std::uint64_t blockSortKey(const std::array<std::int32_t, 3>& block) noexcept {
  constexpr std::int32_t kOffset = VoxelKey::kRange >> kBlockBits;
  return (static_cast<std::uint64_t>(block[2] + kOffset) << 34) |
         (static_cast<std::uint64_t>(block[1] + kOffset) << 17) |
         static_cast<std::uint64_t>(block[0] + kOffset);
}

}  // namespace

template <typename OnCells>
void StreamingClassifier::forCellsInReach(const VoxelKey& centre, std::int32_t lo, std::int32_t hi,
                                          RunScratch& scratch, OnCells&& onCells) const {
  m_rows.window(0, centre.j, centre.k, m_halfWidth, scratch.window);
  for (const RowIndex::Row* row : scratch.window) {
    ++scratch.reads;
    if (row == nullptr) {
      continue;
    }
    const auto begin = RowIndex::lowerBound(*row, lo);
    auto end = begin;
    while (end != row->end() && end->at <= hi) {
      ++end;
    }
    if (end != begin) {
      const auto n = static_cast<std::size_t>(end - begin);
      scratch.reads += n;
      onCells(&*begin, n);
    }
  }
}

template <typename OnVoxel>
void StreamingClassifier::visitCube(const VoxelKey& c, RunScratch& scratch,
                                    OnVoxel&& onVoxel) const {
  const int h = m_halfWidth;
  forCellsInReach(c, c.i - h, c.i + h, scratch, [&](const RowIndex::Entry* cells, std::size_t n) {
    for (std::size_t q = 0; q < n; ++q) {
      onVoxel(cells[q].voxel);
    }
  });
}

StreamingClassifier::StreamingClassifier(const AnalysisSettings& settings, SupportMethod method,
                                         const MixtureModel& model)
    : m_settings(settings),
      m_method(method),
      m_posterior(model, model.usePriors),
      m_grid((settings.validate(), settings.voxelSize)) {
  m_halfWidth = supportHalfWidth(settings.supportRadius, settings.voxelSize);
  m_classes.names = model.classNames;
  // Every method reads cubes as rows along x; the scans' slabs are rows along the next axis.
  std::array<bool, 3> axes = {true, false, false};
  if (method == SupportMethod::DefaultScan) {
    axes[(static_cast<std::size_t>(settings.scanAxis) + 1) % 3] = true;
  } else if (method == SupportMethod::OptimizedScan) {
    axes = {true, true, true};
  }
  m_rows = RowIndex(axes);
}

void StreamingClassifier::reset() {
  m_grid.reset();
  m_rows.reset();
  m_sums.clear();
  m_classes.label.clear();
  m_classes.confidence.clear();
  m_stamp.clear();  // regrown with zeros, below every generation to come
  m_touched.clear();
  m_deltas.clear();
  m_deltaSlot.clear();
  clearUpdate();
}

void StreamingClassifier::clearUpdate() {
  // The lists keep their memory from chunk to chunk.
  std::vector<std::uint32_t> dirty = std::move(m_update.dirty);
  std::vector<std::uint8_t> classified = std::move(m_update.classified);
  m_update = ChunkUpdate{};
  m_update.dirty = std::move(dirty);
  m_update.dirty.clear();
  m_update.classified = std::move(classified);
  m_update.classified.clear();
}

EigenFeature StreamingClassifier::feature(std::uint32_t voxel) const {
  EigenFeature out;
  eigenFeaturesOfVoxels(m_grid, m_sums, &voxel, 1, m_settings.minSupportPoints, &out);
  return out;
}

void StreamingClassifier::prefaultAhead(std::size_t newVoxels, std::size_t newPoints) {
  m_prefaulter.keepAhead(m_grid.keys(), newVoxels);
  m_prefaulter.keepAhead(m_grid.allFixedMoments(), newVoxels);
  m_prefaulter.keepAhead(m_grid.pointVoxel(), newPoints);
  m_prefaulter.keepAhead(m_sums, newVoxels);
  m_prefaulter.keepAhead(m_classes.label, newVoxels);
  m_prefaulter.keepAhead(m_classes.confidence, newVoxels);
  m_prefaulter.keepAhead(m_stamp, newVoxels);
  m_prefaulter.keepAhead(m_deltaSlot, newVoxels);
}

bool StreamingClassifier::mark(std::uint32_t v) {
  if (m_stamp[v] == m_generation) {
    return false;
  }
  m_stamp[v] = m_generation;
  return true;
}

void StreamingClassifier::followInsert(const float* x, const float* y, const float* z,
                                       std::size_t chunkFirstPoint, std::size_t fromPoint,
                                       std::size_t toPoint, std::size_t fromVoxel,
                                       std::size_t toVoxel, std::uint32_t firstNew,
                                       const InsertView& view) {
  for (std::size_t v = fromVoxel; v < toVoxel; ++v) {
    m_rows.insert(view.keys[v], static_cast<std::uint32_t>(v));
  }
  m_sums.resize(toVoxel);
  m_classes.label.resize(toVoxel, kUnknownClass);
  m_classes.confidence.resize(toVoxel, 0.0F);
  m_stamp.resize(toVoxel, 0);
  // Touched voxels: every voxel that received a point (new ones included). The incremental
  // method keeps each old one's moments from before the chunk: its change is what the grid has
  // after the chunk minus that (ring arithmetic: exact).
  const bool incremental = m_method == SupportMethod::Incremental;
  for (std::size_t p = fromPoint; p < toPoint; ++p) {
    const std::uint32_t v = view.pointVoxel[p];
    if (mark(v)) {
      m_touched.push_back(v);
      if (incremental && v < firstNew) {
        m_deltaSlot[v] = static_cast<std::uint32_t>(m_deltas.size());
        m_deltas.push_back(m_grid.fixedMoments(v));  // no point of this chunk added yet
      }
    }
  }
  const std::size_t offset = fromPoint - chunkFirstPoint;
  m_grid.addMoments(x + offset, y + offset, z + offset, fromPoint, toPoint - fromPoint);
}

std::uint32_t StreamingClassifier::insertChunk(const float* x, const float* y, const float* z,
                                               std::size_t count) {
  // The whole chunk is checked first (its points and their count), so a bad one changes nothing.
  m_grid.checkPoints(x, y, z, count);
  const std::size_t firstPoint = m_grid.pointCount();
  const auto firstNew = static_cast<std::uint32_t>(m_grid.voxelCount());
  ++m_generation;
  m_touched.clear();
  m_deltas.clear();
  if (m_method == SupportMethod::Incremental) {
    m_deltaSlot.resize(firstNew);
  }
  // Side by side only when nothing the follower reads can move while the grid appends (at most
  // one new voxel per point).
  const bool staysInPlace = m_grid.keys().capacity() >= firstNew + count &&
                            m_grid.allFixedMoments().capacity() >= firstNew + count &&
                            m_grid.pointVoxel().capacity() >= firstPoint + count;
  const InsertView view{m_grid.keys().data(), m_grid.pointVoxel().data()};
  if (count < kOverlappedInsertPoints || effectiveThreads(m_settings.threads) < 2 ||
      !staysInPlace) {
    m_grid.assignVoxels(x, y, z, count);
    const InsertView grown{m_grid.keys().data(), m_grid.pointVoxel().data()};
    followInsert(x, y, z, firstPoint, firstPoint, m_grid.pointCount(), firstNew,
                 m_grid.voxelCount(), firstNew, grown);
  } else {
    // Finding the points' voxels (the grid's hash) is serial, so the rest follows on the other
    // worker: the grid takes the chunk in parts and publishes its point and voxel counts after
    // each; the follower inserts the new voxels into the row index, lists the touched ones and
    // adds the moments.
    std::atomic<std::size_t> publishedPoints{firstPoint};
    std::atomic<std::size_t> publishedVoxels{firstNew};
    std::atomic<bool> gridDone{false};
    const auto grid = [&] {
      struct Finish {
        std::atomic<bool>& done;
        ~Finish() { done.store(true, std::memory_order_release); }  // also when a part throws
      } finish{gridDone};
      for (std::size_t start = 0; start < count; start += kOverlappedInsertPart) {
        const std::size_t n = std::min(kOverlappedInsertPart, count - start);
        m_grid.assignVoxels(x + start, y + start, z + start, n);
        publishedVoxels.store(m_grid.voxelCount(), std::memory_order_release);
        publishedPoints.store(firstPoint + start + n, std::memory_order_release);
      }
    };
    const auto follow = [&] {
      std::size_t points = firstPoint;
      std::size_t voxels = firstNew;
      for (;;) {
        const bool last = gridDone.load(std::memory_order_acquire);
        const std::size_t pointsUpto = publishedPoints.load(std::memory_order_acquire);
        const std::size_t voxelsUpto = publishedVoxels.load(std::memory_order_acquire);
        if (pointsUpto > points) {
          followInsert(x, y, z, firstPoint, points, pointsUpto, voxels, voxelsUpto, firstNew, view);
          points = pointsUpto;
          voxels = voxelsUpto;
        }
        if (last) {
          return;  // the counts were read after the grid's last part: nothing more will come
        }
        if (pointsUpto == points) {
          std::this_thread::yield();
        }
      }
    };
    runBeside(grid, follow, m_settings.threads);
  }
  if (m_method == SupportMethod::Incremental) {
    for (const std::uint32_t v : m_touched) {
      if (v < firstNew) {  // an old voxel's change over the chunk: after minus before
        FixedMoments& change = m_deltas[m_deltaSlot[v]];
        FixedMoments after = m_grid.fixedMoments(v);
        after -= change;
        change = after;
      }
    }
  }
  return firstNew;
}

const ChunkUpdate& StreamingClassifier::ingest(const float* x, const float* y, const float* z,
                                               std::size_t count) {
  clearUpdate();
  m_update.points = count;
  if (count == 0) {
    return m_update;
  }
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point from, Clock::time_point to) {
    return std::chrono::duration<double>(to - from).count();
  };
  const Clock::time_point started = Clock::now();
  const std::size_t firstPoint = m_grid.pointCount();
  // Address space for a few million voxels and points up front (at most one new voxel per point):
  // growing by copying would first-touch every page again; reserved pages cost nothing until
  // written.
  if (const std::size_t most = m_grid.voxelCount() + count;
      m_sums.capacity() < most || m_grid.pointVoxel().capacity() < firstPoint + count) {
    const std::size_t room = std::max<std::size_t>(most * 2, std::size_t{1} << 22);
    m_grid.reserve(room, std::max<std::size_t>((firstPoint + count) * 2, std::size_t{1} << 23));
    reserveHuge(m_sums, room);
    reserveHuge(m_classes.label, room);
    reserveHuge(m_classes.confidence, room);
    reserveHuge(m_stamp, room);
    if (m_method == SupportMethod::Incremental) {
      reserveHuge(m_deltaSlot, room);
    }
    m_rows.reserve(room);
  }
  const std::uint32_t firstNew = insertChunk(x, y, z, count);
  const std::size_t voxels = m_grid.voxelCount();
  m_update.newVoxels = voxels - firstNew;
  m_update.touchedVoxels = m_touched.size();
  const std::vector<std::uint32_t>& touched = m_touched;

  prefaultAhead(voxels - firstNew, count);
  const Clock::time_point inserted = Clock::now();
  m_update.seconds.insert = seconds(started, inserted);
  // Dirty voxels: occupied voxels whose cube holds a touched voxel (the cube is symmetric).
  ++m_generation;
  if (m_method == SupportMethod::Incremental) {
    incrementalUpdate(touched, firstNew);
  } else {
    markAround(touched);
    if (m_method == SupportMethod::DefaultScan || m_method == SupportMethod::OptimizedScan) {
      ScanCounters counters;
      scanDirtySums(
          m_grid, m_rows, m_halfWidth, m_method == SupportMethod::OptimizedScan,
          m_settings.scanAxis, m_update.dirty, m_sums,
          [this](std::uint32_t v) {
            FixedMoments sums;
            visitCube(m_grid.key(v), m_scratch,
                      [&](std::uint32_t cell) { sums += m_grid.fixedMoments(cell); });
            return sums;
          },
          counters);
      m_update.reads += counters.reads;
      m_update.reused += counters.reused;
    } else if (m_method == SupportMethod::Fast) {
      fastSums();
    } else {
      // Each dirty voxel writes only its own sums: big chunks on every thread.
      const std::vector<std::uint32_t>& dirty = m_update.dirty;
      std::atomic<std::uint64_t> reads{0};
      const int threads = dirty.size() < kParallelDirtyVoxels ? 1 : m_settings.threads;
      parallelChunks(dirty.size(), 256, threads, [&](std::size_t begin, std::size_t end) {
        RunScratch scratch;
        for (std::size_t d = begin; d < end; ++d) {
          FixedMoments sums;
          visitCube(m_grid.key(dirty[d]), scratch,
                    [&](std::uint32_t v) { sums += m_grid.fixedMoments(v); });
          m_sums[dirty[d]] = sums;
        }
        reads += scratch.reads;
      });
      m_update.reads += reads;
    }
  }
  // Reads through m_scratch (the scans, the dirty marking); the parallel paths add their own.
  m_update.reads += m_scratch.reads;
  m_scratch.reads = 0;
  m_update.dirtyVoxels = m_update.dirty.size();
  m_update.seconds.support = seconds(inserted, Clock::now());
  updateFeatures();
  return m_update;
}

template <typename KeyOf>
void StreamingClassifier::listRuns(std::size_t count, KeyOf&& keyOf) {
  m_runBounds.clear();
  for (std::size_t r0 = 0; r0 < count; r0 = runEnd(count, r0, keyOf)) {
    m_runBounds.push_back(static_cast<std::uint32_t>(r0));
  }
  m_runBounds.push_back(static_cast<std::uint32_t>(count));
}

void StreamingClassifier::incrementalUpdate(const std::vector<std::uint32_t>& touched,
                                            std::uint32_t firstNew) {
  // Each touched voxel's moment change, grouped by block of 16^3 voxels. A block copies the
  // occupied cells of its reach once (one row lookup per row of its box grown by h, from the row
  // index's tiles, and one read of each cell's moments); then each touched voxel of the block sums
  // its cube (if new) and adds its change to the old cells in it (exact in FixedMoments) from that
  // copy, (2h + 1) contiguous ranges of cells per voxel. On Oakland in 16,000-point chunks the
  // touched voxels are 2.1 per run along x: runs read each neighbouring row about ten times over,
  // blocks of 16^3 three times fewer rows and five times fewer cells.
  const auto blockOf = [](const VoxelKey& key) {
    // Arithmetic shifts: floor division, so negative coordinates block the same way.
    return std::array<std::int32_t, 3>{key.i >> kBlockBits, key.j >> kBlockBits,
                                       key.k >> kBlockBits};
  };
  // Sorted by block in (k, j, i) order: the block relative to the chunk's lowest, packed above
  // the voxel in one 64-bit item, radix sorted (stable: a block's voxels keep the touched order).
  // A chunk spread too far for 32 bits of block coordinates (points kilometres apart) takes
  // std::sort instead.
  std::array<std::int32_t, 3> lowBlock = {INT32_MAX, INT32_MAX, INT32_MAX};
  std::array<std::int32_t, 3> highBlock = {INT32_MIN, INT32_MIN, INT32_MIN};
  for (const std::uint32_t t : touched) {
    const auto block = blockOf(m_grid.key(t));
    for (std::size_t a = 0; a < 3; ++a) {
      lowBlock[a] = std::min(lowBlock[a], block[a]);
      highBlock[a] = std::max(highBlock[a], block[a]);
    }
  }
  std::array<int, 3> bits{};
  for (std::size_t a = 0; a < 3; ++a) {
    bits[a] = bitsFor(static_cast<std::uint64_t>(highBlock[a] - lowBlock[a]) + 1);
  }
  const int keyBits = bits[0] + bits[1] + bits[2];
  std::vector<std::uint64_t>& sorted = m_blockSortItems;
  sorted.resize(touched.size());
  if (keyBits <= 32) {
    for (std::size_t q = 0; q < touched.size(); ++q) {
      const auto block = blockOf(m_grid.key(touched[q]));
      const std::uint64_t relative =
          (static_cast<std::uint64_t>(block[2] - lowBlock[2]) << (bits[0] + bits[1])) |
          (static_cast<std::uint64_t>(block[1] - lowBlock[1]) << bits[0]) |
          static_cast<std::uint64_t>(block[0] - lowBlock[0]);
      sorted[q] = (relative << 32) | touched[q];
    }
    if (keyBits > 0) {
      radixSortByBits(sorted, m_blockSortScratch, 32, keyBits);
    }
  } else {
    std::vector<std::pair<std::uint64_t, std::uint32_t>>& byBlock = m_touchedByBlock;
    byBlock.clear();
    for (const std::uint32_t t : touched) {
      byBlock.emplace_back(blockSortKey(blockOf(m_grid.key(t))), t);
    }
    std::stable_sort(byBlock.begin(), byBlock.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t q = 0; q < byBlock.size(); ++q) {
      // The block's rank as the key: equal blocks stay together, in order.
      const bool sameBlock = q > 0 && byBlock[q].first == byBlock[q - 1].first;
      const std::uint64_t rank = q == 0 ? 0 : (sorted[q - 1] >> 32) + (sameBlock ? 0 : 1);
      sorted[q] = (rank << 32) | byBlock[q].second;
    }
  }
  std::vector<std::uint32_t>& voxels = m_blockVoxels;
  voxels.resize(sorted.size());
  m_blockBounds.clear();
  for (std::size_t q = 0; q < sorted.size(); ++q) {
    voxels[q] = static_cast<std::uint32_t>(sorted[q]);
    if (q == 0 || (sorted[q] >> 32) != (sorted[q - 1] >> 32)) {
      m_blockBounds.push_back(static_cast<std::uint32_t>(q));
    }
  }
  m_blockBounds.push_back(static_cast<std::uint32_t>(voxels.size()));
  const std::size_t blocks = m_blockBounds.size() - 1;
  std::vector<std::uint32_t>& order = m_slabBlocks;
  order.resize(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    order[b] = static_cast<std::uint32_t>(b);
  }
  if (voxels.size() < kParallelDirtyVoxels) {
    updateBlocks(order.data(), blocks, firstNew, m_scratch);
    m_update.dirty.swap(m_scratch.dirty);
    m_scratch.dirty.clear();
    m_update.reads += m_scratch.reads;
    m_scratch.reads = 0;
    return;
  }
  // Big chunks: slabs of block layers (along y or z, whichever the blocks spread over more), at
  // least 2h + 1 voxel layers thick. A block writes only to cells within h of its own, so slabs
  // two apart never write the same cell: the even slabs run in parallel, then the odd ones. The
  // split depends on the chunk alone, so 1 and 2 threads give the same result, the dirty voxels
  // listed in slab order.
  const std::int32_t blocksPerSlab = (2 * m_halfWidth + 1 + kBlockEdge - 1) / kBlockEdge;
  std::int32_t low[2] = {INT32_MAX, INT32_MAX};
  std::int32_t high[2] = {INT32_MIN, INT32_MIN};
  for (std::size_t b = 0; b < blocks; ++b) {
    const auto block = blockOf(m_grid.key(voxels[m_blockBounds[b]]));
    for (int a = 0; a < 2; ++a) {
      low[a] = std::min(low[a], block[1 + a]);
      high[a] = std::max(high[a], block[1 + a]);
    }
  }
  const int axis =
      static_cast<std::int64_t>(high[1]) - low[1] >= static_cast<std::int64_t>(high[0]) - low[0]
          ? 1
          : 0;
  const auto slabOf = [&](std::uint32_t b) {
    return (blockOf(m_grid.key(voxels[m_blockBounds[b]]))[1 + axis] -
            static_cast<std::int64_t>(low[axis])) /
           blocksPerSlab;
  };
  // Blocks grouped by slab, each slab keeping the blocks' order; only occupied slabs are listed (a
  // far outlier leaves empty slabs between, which cost nothing).
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return slabOf(a) < slabOf(b); });
  m_slabStart.clear();
  m_slabId.clear();
  for (std::size_t q = 0; q < blocks; ++q) {
    if (q == 0 || slabOf(order[q]) != m_slabId.back()) {
      m_slabStart.push_back(static_cast<std::uint32_t>(q));
      m_slabId.push_back(slabOf(order[q]));
    }
  }
  m_slabStart.push_back(static_cast<std::uint32_t>(blocks));
  const std::size_t slabs = m_slabId.size();
  m_update.slabs = slabs;
  if (m_slabScratch.size() < slabs) {
    m_slabScratch.resize(slabs);
  }
  // Even slab numbers, then odd: two slabs of one parity are at least two slabs apart.
  for (std::int64_t parity = 0; parity < 2; ++parity) {
    m_slabsOfParity.clear();
    for (std::size_t s = 0; s < slabs; ++s) {
      if (m_slabId[s] % 2 == parity) {
        m_slabsOfParity.push_back(static_cast<std::uint32_t>(s));
      }
    }
    parallelChunks(
        m_slabsOfParity.size(), 1, m_settings.threads, [&](std::size_t begin, std::size_t end) {
          for (std::size_t c = begin; c < end; ++c) {
            const std::size_t s = m_slabsOfParity[c];
            updateBlocks(order.data() + m_slabStart[s], m_slabStart[s + 1] - m_slabStart[s],
                         firstNew, m_slabScratch[s]);
          }
        });
    for (const std::uint32_t s : m_slabsOfParity) {
      RunScratch& scratch = m_slabScratch[s];
      m_update.dirty.insert(m_update.dirty.end(), scratch.dirty.begin(), scratch.dirty.end());
      scratch.dirty.clear();
      m_update.reads += scratch.reads;
      scratch.reads = 0;
    }
  }
}

void StreamingClassifier::updateBlocks(const std::uint32_t* blocks, std::size_t count,
                                       std::uint32_t firstNew, RunScratch& scratch) {
  const int h = m_halfWidth;
  const std::vector<std::uint32_t>& voxels = m_blockVoxels;
  BlockCells& cells = scratch.block;
  for (std::size_t c = 0; c < count; ++c) {
    const std::size_t r0 = m_blockBounds[blocks[c]];
    const std::size_t r1 = m_blockBounds[blocks[c] + 1];
    // The box of the block's touched voxels, grown by h: every cell any of their cubes holds.
    VoxelKey lo = m_grid.key(voxels[r0]);
    VoxelKey hi = lo;
    for (std::size_t q = r0 + 1; q < r1; ++q) {
      const VoxelKey& key = m_grid.key(voxels[q]);
      lo = {std::min(lo.i, key.i), std::min(lo.j, key.j), std::min(lo.k, key.k)};
      hi = {std::max(hi.i, key.i), std::max(hi.j, key.j), std::max(hi.k, key.k)};
    }
    const std::int32_t j0 = lo.j - h;
    const std::int32_t k0 = lo.k - h;
    m_rows.rectangle(0, j0, hi.j + h, k0, hi.k + h, scratch.window);
    const auto width = static_cast<std::size_t>(hi.j - lo.j + 2 * h + 1);
    scratch.reads += scratch.window.size();
    const std::size_t slots = scratch.window.size();
    cells.slotStart.resize(slots + 1);
    // Rows and moments are scattered over memory: both are fetched a few ahead of their use.
    constexpr std::size_t kAhead = 8;
    // Written by index into buffers grown ahead of each row (most rows hold one to three cells:
    // a short one is scanned, a long one searched).
    std::size_t n = 0;
    const std::int32_t xLow = lo.i - h;
    const std::int32_t xHigh = hi.i + h;
    for (std::size_t s = 0; s < slots; ++s) {
      if (s + kAhead < slots && scratch.window[s + kAhead] != nullptr) {
        __builtin_prefetch(scratch.window[s + kAhead]);
      }
      cells.slotStart[s] = static_cast<std::uint32_t>(n);
      const RowIndex::Row* row = scratch.window[s];
      if (row == nullptr) {
        continue;
      }
      const RowIndex::Entry* entry = row->data();
      const RowIndex::Entry* const end = entry + row->size();
      if (end - entry > 8) {
        entry = &*RowIndex::lowerBound(*row, xLow);
      } else {
        while (entry != end && entry->at < xLow) {
          ++entry;
        }
      }
      if (const auto most = n + static_cast<std::size_t>(end - entry) + detail::kBlockCubePadding;
          most > cells.at.size()) {
        cells.at.resize(std::max(most, 2 * cells.at.size()));
        cells.voxel.resize(cells.at.size());
      }
      for (; entry != end && entry->at <= xHigh; ++entry, ++n) {
        cells.at[n] = entry->at;
        cells.voxel[n] = entry->voxel;
      }
    }
    cells.slotStart[slots] = static_cast<std::uint32_t>(n);
    scratch.reads += n;
    if (cells.at.size() <
        n + detail::kBlockCubePadding) {  // the kernel reads that far past the last cell
      cells.at.resize(n + detail::kBlockCubePadding);
      cells.voxel.resize(cells.at.size());
    }
    cells.moments.resize(n);
    for (std::size_t e = 0; e < n; ++e) {
      if (e + kAhead < n) {
        const auto* ahead =
            reinterpret_cast<const char*>(&m_grid.fixedMoments(cells.voxel[e + kAhead]));
        __builtin_prefetch(ahead);
        __builtin_prefetch(ahead + sizeof(FixedMoments) - 1);
      }
      cells.moments[e] = m_grid.fixedMoments(cells.voxel[e]);
    }
    cells.change.assign(n, FixedMoments{});
    const std::uint32_t* const voxel = cells.voxel.data();
    FixedMoments* const change = cells.change.data();
    const detail::BlockCube cube{cells.at.data(),        voxel, cells.moments.data(), change,
                                 cells.slotStart.data(), width};
    for (std::size_t q = r0; q < r1; ++q) {
      const std::uint32_t v = voxels[q];
      const VoxelKey& key = m_grid.key(v);
      const bool isNew = v >= firstNew;
      // Its moment change: all of a new voxel's moments, the chunk's points of an old one.
      const FixedMoments& delta = isNew ? m_grid.fixedMoments(v) : m_deltas[m_deltaSlot[v]];
      FixedMoments own;
      // Per layer k + dk, the slots j - h .. j + h are consecutive: one range of cells.
      const std::size_t firstSlot = static_cast<std::size_t>(key.k - h - k0) * width +
                                    static_cast<std::size_t>(key.j - h - j0);
      detail::gatherAndSpread(cube, firstSlot, h, key.i - h, firstNew, delta,
                              isNew ? &own : nullptr);
      if (isNew) {
        m_sums[v] = own;  // new voxels sum their whole cube
        // New voxels are dirty through their own block (each is in its own cube); old ones
        // below, once they received a change (every change counts at least one point).
        if (mark(v)) {
          scratch.dirty.push_back(v);
        }
      }
    }
    for (std::size_t e = 0; e < n; ++e) {
      if (change[e].n != 0) {
        m_sums[voxel[e]] += change[e];
        if (mark(voxel[e])) {
          scratch.dirty.push_back(voxel[e]);
        }
      }
    }
  }
}

template <typename Centre, typename Wanted>
void StreamingClassifier::sweepRow(const RowIndex::Entry* begin, std::size_t n, std::size_t m,
                                   Centre&& centre, Wanted&& wanted, FixedMoments* sums,
                                   std::vector<FixedMoments>& cellPrefix) const {
  const int h = m_halfWidth;
  cellPrefix.resize(n + 1);
  cellPrefix[0] = FixedMoments{};
  for (std::size_t i = 0; i < n; ++i) {
    cellPrefix[i + 1] = cellPrefix[i];
    cellPrefix[i + 1] += m_grid.fixedMoments(begin[i].voxel);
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
    if (wanted(q)) {
      sums[q] += cellPrefix[j1];
      sums[q] -= cellPrefix[j0];
    }
  }
}

void StreamingClassifier::markAround(const std::vector<std::uint32_t>& touched) {
  // Runs of touched voxels along x rows, as in fastSums: each neighbouring row is read once per
  // run, and a cell is dirty when a voxel of the run lies within h of it.
  const int h = m_halfWidth;
  std::vector<std::uint32_t>& order = m_runOrder;
  sortRowMajor(touched, order);
  for (std::size_t r0 = 0; r0 < order.size();) {
    const std::size_t r1 = runEnd(
        order.size(), r0, [&](std::size_t q) -> const VoxelKey& { return m_grid.key(order[q]); });
    const VoxelKey& first = m_grid.key(order[r0]);
    const std::int32_t lo = first.i - h;
    const std::int32_t hi = m_grid.key(order[r1 - 1]).i + h;
    forCellsInReach(first, lo, hi, m_scratch, [&](const RowIndex::Entry* cells, std::size_t n) {
      std::size_t a = r0;  // the first run voxel not left of the cell's reach
      for (std::size_t q = 0; q < n; ++q) {
        while (a < r1 && m_grid.key(order[a]).i < cells[q].at - h) {
          ++a;
        }
        if (a < r1 && m_grid.key(order[a]).i <= cells[q].at + h && mark(cells[q].voxel)) {
          m_update.dirty.push_back(cells[q].voxel);
        }
      }
    });
    r0 = r1;
  }
}

void StreamingClassifier::sortRowMajor(const std::vector<std::uint32_t>& voxels,
                                       std::vector<std::uint32_t>& order) const {
  order = voxels;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const VoxelKey& p = m_grid.key(a);
    const VoxelKey& q = m_grid.key(b);
    return std::tie(p.k, p.j, p.i) < std::tie(q.k, q.j, q.i);
  });
}

template <typename KeyOf>
std::size_t StreamingClassifier::runEnd(std::size_t count, std::size_t r0, KeyOf&& keyOf) const {
  // Same row, and gaps small enough that the cubes' reaches touch.
  const VoxelKey& first = keyOf(r0);
  std::size_t r1 = r0 + 1;
  while (r1 < count && keyOf(r1).k == first.k && keyOf(r1).j == first.j &&
         keyOf(r1).i - keyOf(r1 - 1).i <= 2 * m_halfWidth + 1) {
    ++r1;
  }
  return r1;
}

void StreamingClassifier::fastSums() {
  // The dirty voxels in (k, j, i) order form runs along x rows; a run whose gaps stay within the
  // cube's width reads each neighbouring row once, from one row lookup, for all its voxels. Runs
  // write only their own voxels' sums, so big chunks run them on every thread.
  const int h = m_halfWidth;
  std::vector<std::uint32_t>& order = m_runOrder;
  sortRowMajor(m_update.dirty, order);
  listRuns(order.size(), [&](std::size_t q) -> const VoxelKey& { return m_grid.key(order[q]); });
  std::atomic<std::uint64_t> reads{0};
  const int threads = order.size() < kParallelDirtyVoxels ? 1 : m_settings.threads;
  parallelChunks(
      m_runBounds.size() - 1, 64, threads, [&](std::size_t firstRun, std::size_t lastRun) {
        RunScratch scratch;
        std::vector<FixedMoments>& sums = scratch.own;
        for (std::size_t run = firstRun; run < lastRun; ++run) {
          const std::size_t r0 = m_runBounds[run];
          const std::size_t r1 = m_runBounds[run + 1];
          const std::size_t m = r1 - r0;
          sums.assign(m, FixedMoments{});
          const VoxelKey& first = m_grid.key(order[r0]);
          const std::int32_t lo = first.i - h;
          const std::int32_t hi = m_grid.key(order[r1 - 1]).i + h;
          forCellsInReach(first, lo, hi, scratch, [&](const RowIndex::Entry* cells, std::size_t n) {
            sweepRow(
                cells, n, m, [&](std::size_t q) { return m_grid.key(order[r0 + q]).i; },
                [](std::size_t) { return true; }, sums.data(), scratch.cellPrefix);
          });
          for (std::size_t q = 0; q < m; ++q) {
            m_sums[order[r0 + q]] = sums[q];
          }
        }
        reads += scratch.reads;
      });
  m_update.reads += reads;
}

void StreamingClassifier::updateFeatures() {
  const auto started = std::chrono::steady_clock::now();
  const auto& dirty = m_update.dirty;
  m_update.classified.resize(dirty.size());
  // Features and class of each dirty voxel in one pass, written straight to the voxel. Each voxel
  // on its own, so any split over threads gives the same result; small chunks stay on the calling
  // thread, where handing work over would cost more than it saves. The pass's wall time is split
  // between the two phases as the workers' own time was.
  const int threads = dirty.size() < kParallelDirtyVoxels ? 1 : m_settings.threads;
  std::atomic<std::int64_t> featureNanoseconds{0};
  std::atomic<std::int64_t> classNanoseconds{0};
  parallelChunks(dirty.size(), kParallelDirtyVoxels / 2, threads,
                 [&](std::size_t begin, std::size_t end) {
                   using Clock = std::chrono::steady_clock;
                   const auto nanoseconds = [](Clock::time_point from, Clock::time_point to) {
                     return std::chrono::duration_cast<std::chrono::nanoseconds>(to - from).count();
                   };
                   constexpr std::size_t kBatch = 256;
                   EigenFeature batch[kBatch];
                   std::uint8_t labels[kBatch];
                   float confidences[kBatch];
                   MixturePosterior posterior = m_posterior;  // its scratch is its own
                   std::int64_t featureTime = 0;
                   std::int64_t classTime = 0;
                   for (std::size_t first = begin; first < end; first += kBatch) {
                     const std::size_t n = std::min(kBatch, end - first);
                     const Clock::time_point t0 = Clock::now();
                     eigenFeaturesOfVoxels(m_grid, m_sums, dirty.data() + first, n,
                                           m_settings.minSupportPoints, batch);
                     const Clock::time_point t1 = Clock::now();
                     posterior.classify(batch, n, labels, confidences);
                     for (std::size_t i = 0; i < n; ++i) {
                       const std::uint32_t v = dirty[first + i];
                       m_classes.label[v] = labels[i];
                       m_classes.confidence[v] = confidences[i];
                       m_update.classified[first + i] = labels[i] != kUnknownClass ? 1 : 0;
                     }
                     featureTime += nanoseconds(t0, t1);
                     classTime += nanoseconds(t1, Clock::now());
                   }
                   featureNanoseconds += featureTime;
                   classNanoseconds += classTime;
                 });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const auto both = static_cast<double>(featureNanoseconds + classNanoseconds);
  const double featureShare = both > 0.0 ? static_cast<double>(featureNanoseconds) / both : 0.5;
  m_update.seconds.features = wall * featureShare;
  m_update.seconds.classes = wall - m_update.seconds.features;
}

}  // namespace lidarscope::core
