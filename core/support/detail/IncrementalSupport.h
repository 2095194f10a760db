#pragma once
// The incremental support update (a streaming method only): each voxel that received points adds
// its moment change to the sums of the occupied voxels whose cube holds it, and each new voxel
// sums its own cube once. Ring arithmetic in FixedMoments makes the result exact: the same sums
// as summing every cube again.

#include <cstdint>
#include <utility>
#include <vector>

#include "core/grid/FixedMoments.h"
#include "core/grid/RowIndex.h"
#include "core/grid/VoxelGrid.h"
#include "core/support/detail/RowCubes.h"
#include "core/support/detail/StreamingMethods.h"
#include "core/support/detail/VoxelMarks.h"

namespace lidarscope::core::detail {

class IncrementalUpdate {
 public:
  /// Starts a chunk whose first new voxel will be `firstNew`.
  void beginChunk(std::uint32_t firstNew);
  /// Old voxel v received its first point of the chunk; `before` is its moments before the chunk.
  void recordBefore(std::uint32_t v, const FixedMoments& before);
  /// Once the chunk's moments are in the grid: each old touched voxel's change, after minus before.
  void finishChanges(const VoxelGrid& grid, const std::vector<std::uint32_t>& touched);
  /// Updates the sums of the old voxels around the touched ones and sums the new ones; marks each
  /// voxel whose sums changed and appends it to `dirty` (one list for 1 and 2 threads alike).
  /// Returns the slabs of blocks updated in parallel (0: one pass).
  std::size_t update(const VoxelGrid& grid, const RowIndex& rows, int h,
                     const std::vector<std::uint32_t>& touched, int threads, VoxelMarks& marks,
                     std::vector<FixedMoments>& sums, std::vector<std::uint32_t>& dirty,
                     DirtySumsCounters& counters);
  /// Forgets the stream, keeping the memory.
  void reset();
  /// The growing per-voxel array (for prefaulting and reserving).
  std::vector<std::uint32_t>& changeSlots() noexcept { return m_changeSlot; }

 private:
  /// A copy of the occupied cells around one block of touched voxels: the rows of the block's
  /// reach, slot by slot (j fastest, then k), each slot's cells sorted along x.
  struct BlockCells {
    std::vector<std::uint32_t> slotStart;  ///< cells of slot s: [slotStart[s], slotStart[s + 1])
    std::vector<std::int32_t> at;          ///< x of each cell
    std::vector<std::uint32_t> voxel;
    std::vector<FixedMoments> moments;  ///< the cell's own moments (read once from the grid)
    std::vector<FixedMoments> change;   ///< what the block's touched voxels add to its sums
  };
  /// One worker's scratch: the row window, a block's cells, the voxels it marked dirty.
  struct BlockScratch {
    RowScratch rows;
    BlockCells cells;
    std::vector<std::uint32_t> dirty;
  };
  /// What the blocks of one chunk share.
  struct Chunk {
    const VoxelGrid& grid;
    const RowIndex& rows;
    int h;
    VoxelMarks& marks;
    std::vector<FixedMoments>& sums;
  };
  /// Groups the touched voxels by block (m_blockVoxels, m_blockBounds).
  void groupByBlock(const VoxelGrid& grid, const std::vector<std::uint32_t>& touched);
  /// The update of the blocks numbered in `blocks`.
  void updateBlocks(const Chunk& chunk, const std::uint32_t* blocks, std::size_t count,
                    BlockScratch& scratch) const;

  std::uint32_t m_firstNew = 0;
  /// The chunk's moment change of each old touched voxel, at m_changeSlot[voxel].
  std::vector<FixedMoments> m_changes;
  std::vector<std::uint32_t> m_changeSlot;
  // The chunk's touched voxels grouped by block of 16^3 voxels, and per slab of block layers its
  // blocks and scratch (big chunks run in parallel).
  std::vector<std::uint32_t> m_blockVoxels;  ///< the touched voxels, block by block
  std::vector<std::uint32_t> m_blockBounds;
  std::vector<std::uint64_t> m_blockSortItems;  ///< (block relative to the chunk's lowest, voxel)
  std::vector<std::uint64_t> m_blockSortScratch;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> m_touchedByBlock;  ///< chunks spread too far
  std::vector<std::uint32_t> m_blockOrder;
  std::vector<std::uint32_t> m_slabStart;
  std::vector<std::int64_t> m_slabId;  ///< block layer / blocks per slab, from the chunk's lowest
  std::vector<std::uint32_t> m_slabsOfParity;
  BlockScratch m_scratch;  ///< the calling thread's
  std::vector<BlockScratch> m_slabScratch;
};

}  // namespace lidarscope::core::detail
