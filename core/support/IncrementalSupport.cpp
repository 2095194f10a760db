// The incremental support update. Touched voxels are grouped by block of 16^3 voxels. A block
// copies the occupied cells of its reach once (one row lookup per row of its box grown by h, from
// the row index's tiles, and one read of each cell's moments); then each touched voxel of the
// block sums its cube (if new) and adds its change to the old cells in it (exact in FixedMoments)
// from that copy, (2h + 1) contiguous ranges of cells per voxel. Streaming chunks touch about two
// voxels per run along x, so runs would read each neighbouring row many times over; a block
// reads it once.

#include "core/support/detail/IncrementalSupport.h"

#include <algorithm>
#include <array>
#include <climits>

#include "core/common/Parallel.h"
#include "core/grid/RadixSort.h"
#include "core/support/detail/MomentKernels.h"

namespace lidarscope::core::detail {

namespace {

/// Blocks of touched voxels: 2^4 = 16 voxels along each axis.
constexpr int kBlockBits = 4;
constexpr std::int32_t kBlockEdge = 1 << kBlockBits;

std::array<std::int32_t, 3> blockOf(const VoxelKey& key) noexcept {
  // Arithmetic shifts: floor division, so negative coordinates block the same way.
  return {key.i >> kBlockBits, key.j >> kBlockBits, key.k >> kBlockBits};
}

// Block coordinates (i, j, k) packed so that keys ascend in (k, j, i) order; each fits in 17
// bits (voxel keys have 21).
std::uint64_t blockSortKey(const std::array<std::int32_t, 3>& block) noexcept {
  constexpr std::int32_t kOffset = VoxelKey::kRange >> kBlockBits;
  return (static_cast<std::uint64_t>(block[2] + kOffset) << 34) |
         (static_cast<std::uint64_t>(block[1] + kOffset) << 17) |
         static_cast<std::uint64_t>(block[0] + kOffset);
}

}  // namespace

void IncrementalUpdate::beginChunk(std::uint32_t firstNew) {
  m_firstNew = firstNew;
  m_changes.clear();
  m_changeSlot.resize(firstNew);
}

void IncrementalUpdate::recordBefore(std::uint32_t v, const FixedMoments& before) {
  m_changeSlot[v] = static_cast<std::uint32_t>(m_changes.size());
  m_changes.push_back(before);
}

void IncrementalUpdate::finishChanges(const VoxelGrid& grid,
                                      const std::vector<std::uint32_t>& touched) {
  for (const std::uint32_t v : touched) {
    if (v < m_firstNew) {
      FixedMoments& change = m_changes[m_changeSlot[v]];
      FixedMoments after = grid.fixedMoments(v);
      after -= change;
      change = after;
    }
  }
}

void IncrementalUpdate::reset() {
  m_changes.clear();
  m_changeSlot.clear();
}

void IncrementalUpdate::groupByBlock(const VoxelGrid& grid,
                                     const std::vector<std::uint32_t>& touched) {
  // Sorted by block in (k, j, i) order: the block relative to the chunk's lowest, packed above
  // the voxel in one 64-bit item, radix sorted (stable: a block's voxels keep the touched order).
  // A chunk spread too far for 32 bits of block coordinates (points kilometres apart) takes
  // std::sort instead.
  std::array<std::int32_t, 3> lowBlock = {INT32_MAX, INT32_MAX, INT32_MAX};
  std::array<std::int32_t, 3> highBlock = {INT32_MIN, INT32_MIN, INT32_MIN};
  for (const std::uint32_t t : touched) {
    const auto block = blockOf(grid.key(t));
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
      const auto block = blockOf(grid.key(touched[q]));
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
      byBlock.emplace_back(blockSortKey(blockOf(grid.key(t))), t);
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
  m_blockVoxels.resize(sorted.size());
  m_blockBounds.clear();
  for (std::size_t q = 0; q < sorted.size(); ++q) {
    m_blockVoxels[q] = static_cast<std::uint32_t>(sorted[q]);
    if (q == 0 || (sorted[q] >> 32) != (sorted[q - 1] >> 32)) {
      m_blockBounds.push_back(static_cast<std::uint32_t>(q));
    }
  }
  m_blockBounds.push_back(static_cast<std::uint32_t>(m_blockVoxels.size()));
}

std::size_t IncrementalUpdate::update(const VoxelGrid& grid, const RowIndex& rows, int h,
                                      const std::vector<std::uint32_t>& touched, int threads,
                                      VoxelMarks& marks, std::vector<FixedMoments>& sums,
                                      std::vector<std::uint32_t>& dirty,
                                      DirtySumsCounters& counters) {
  groupByBlock(grid, touched);
  const Chunk chunk{grid, rows, h, marks, sums};
  const std::vector<std::uint32_t>& voxels = m_blockVoxels;
  const std::size_t blocks = m_blockBounds.size() - 1;
  std::vector<std::uint32_t>& order = m_blockOrder;
  order.resize(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    order[b] = static_cast<std::uint32_t>(b);
  }
  if (voxels.size() < kParallelDirtyVoxels) {
    updateBlocks(chunk, order.data(), blocks, m_scratch);
    dirty.insert(dirty.end(), m_scratch.dirty.begin(), m_scratch.dirty.end());
    m_scratch.dirty.clear();
    counters.reads += m_scratch.rows.reads;
    m_scratch.rows.reads = 0;
    return 0;
  }
  // Big chunks: slabs of block layers (along y or z, whichever the blocks spread over more), at
  // least 2h + 1 voxel layers thick. A block writes only to cells within h of its own, so slabs
  // two apart never write the same cell: the even slabs run in parallel, then the odd ones. The
  // split depends on the chunk alone, so 1 and 2 threads give the same result, the dirty voxels
  // listed in slab order.
  const std::int32_t blocksPerSlab = (2 * h + 1 + kBlockEdge - 1) / kBlockEdge;
  std::int32_t low[2] = {INT32_MAX, INT32_MAX};
  std::int32_t high[2] = {INT32_MIN, INT32_MIN};
  for (std::size_t b = 0; b < blocks; ++b) {
    const auto block = blockOf(grid.key(voxels[m_blockBounds[b]]));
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
    return (blockOf(grid.key(voxels[m_blockBounds[b]]))[1 + axis] -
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
    parallelChunks(m_slabsOfParity.size(), 1, threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t c = begin; c < end; ++c) {
        const std::size_t s = m_slabsOfParity[c];
        updateBlocks(chunk, order.data() + m_slabStart[s], m_slabStart[s + 1] - m_slabStart[s],
                     m_slabScratch[s]);
      }
    });
    for (const std::uint32_t s : m_slabsOfParity) {
      BlockScratch& scratch = m_slabScratch[s];
      dirty.insert(dirty.end(), scratch.dirty.begin(), scratch.dirty.end());
      scratch.dirty.clear();
      counters.reads += scratch.rows.reads;
      scratch.rows.reads = 0;
    }
  }
  return slabs;
}

void IncrementalUpdate::updateBlocks(const Chunk& chunk, const std::uint32_t* blocks,
                                     std::size_t count, BlockScratch& scratch) const {
  const VoxelGrid& grid = chunk.grid;
  const int h = chunk.h;
  const std::vector<std::uint32_t>& voxels = m_blockVoxels;
  BlockCells& cells = scratch.cells;
  std::vector<const RowIndex::Row*>& window = scratch.rows.window;
  for (std::size_t c = 0; c < count; ++c) {
    const std::size_t r0 = m_blockBounds[blocks[c]];
    const std::size_t r1 = m_blockBounds[blocks[c] + 1];
    // The box of the block's touched voxels, grown by h: every cell any of their cubes holds.
    VoxelKey lo = grid.key(voxels[r0]);
    VoxelKey hi = lo;
    for (std::size_t q = r0 + 1; q < r1; ++q) {
      const VoxelKey& key = grid.key(voxels[q]);
      lo = {std::min(lo.i, key.i), std::min(lo.j, key.j), std::min(lo.k, key.k)};
      hi = {std::max(hi.i, key.i), std::max(hi.j, key.j), std::max(hi.k, key.k)};
    }
    const std::int32_t j0 = lo.j - h;
    const std::int32_t k0 = lo.k - h;
    chunk.rows.rectangle(0, j0, hi.j + h, k0, hi.k + h, window);
    const auto width = static_cast<std::size_t>(hi.j - lo.j + 2 * h + 1);
    scratch.rows.reads += window.size();
    const std::size_t slots = window.size();
    cells.slotStart.resize(slots + 1);
    // Rows and moments are scattered over memory: both are fetched a few ahead of their use.
    constexpr std::size_t kAhead = 8;
    // Written by index into buffers grown ahead of each row (most rows hold one to three cells:
    // a short one is scanned, a long one searched).
    std::size_t n = 0;
    const std::int32_t xLow = lo.i - h;
    const std::int32_t xHigh = hi.i + h;
    for (std::size_t s = 0; s < slots; ++s) {
      if (s + kAhead < slots && window[s + kAhead] != nullptr) {
        __builtin_prefetch(window[s + kAhead]);
      }
      cells.slotStart[s] = static_cast<std::uint32_t>(n);
      const RowIndex::Row* row = window[s];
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
      if (const auto most = n + static_cast<std::size_t>(end - entry) + kBlockCubePadding;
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
    scratch.rows.reads += n;
    if (cells.at.size() < n + kBlockCubePadding) {  // the kernel reads that far past the last cell
      cells.at.resize(n + kBlockCubePadding);
      cells.voxel.resize(cells.at.size());
    }
    cells.moments.resize(n);
    for (std::size_t e = 0; e < n; ++e) {
      if (e + kAhead < n) {
        const auto* ahead =
            reinterpret_cast<const char*>(&grid.fixedMoments(cells.voxel[e + kAhead]));
        __builtin_prefetch(ahead);
        __builtin_prefetch(ahead + sizeof(FixedMoments) - 1);
      }
      cells.moments[e] = grid.fixedMoments(cells.voxel[e]);
    }
    cells.change.assign(n, FixedMoments{});
    const std::uint32_t* const voxel = cells.voxel.data();
    FixedMoments* const change = cells.change.data();
    const BlockCube cube{cells.at.data(),        voxel, cells.moments.data(), change,
                         cells.slotStart.data(), width};
    for (std::size_t q = r0; q < r1; ++q) {
      const std::uint32_t v = voxels[q];
      const VoxelKey& key = grid.key(v);
      const bool isNew = v >= m_firstNew;
      // Its moment change: all of a new voxel's moments, the chunk's points of an old one.
      const FixedMoments& delta = isNew ? grid.fixedMoments(v) : m_changes[m_changeSlot[v]];
      FixedMoments own;
      // Per layer k + dk, the slots j - h .. j + h are consecutive: one range of cells.
      const std::size_t firstSlot = static_cast<std::size_t>(key.k - h - k0) * width +
                                    static_cast<std::size_t>(key.j - h - j0);
      gatherAndSpread(cube, firstSlot, h, key.i - h, m_firstNew, delta, isNew ? &own : nullptr);
      if (isNew) {
        chunk.sums[v] = own;  // new voxels sum their whole cube
        // New voxels are dirty through their own block (each is in its own cube); old ones
        // below, once they received a change (every change counts at least one point).
        if (chunk.marks.mark(v)) {
          scratch.dirty.push_back(v);
        }
      }
    }
    for (std::size_t e = 0; e < n; ++e) {
      if (change[e].n != 0) {
        chunk.sums[voxel[e]] += change[e];
        if (chunk.marks.mark(voxel[e])) {
          scratch.dirty.push_back(voxel[e]);
        }
      }
    }
  }
}

}  // namespace lidarscope::core::detail
