#pragma once
// Lalonde et al.'s dynamic setting (algorithms.md §6): points arrive in chunks with no bounds known
// in advance; each chunk is inserted into the voxel grid and only the voxels whose support cube
// holds a changed voxel get new support sums, features and classes.

#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "core/classify/MixtureClassifier.h"
#include "core/classify/VoxelClasses.h"
#include "core/common/PagePrefaulter.h"
#include "core/features/EigenFeatures.h"
#include "core/grid/RowIndex.h"
#include "core/grid/VoxelGrid.h"
#include "core/settings/AnalysisSettings.h"
#include "core/support/SupportMethod.h"

namespace lidarscope::core {

// How the dirty voxels' support sums are brought up to date: any SupportMethod. Direct sums each
// dirty voxel's cube again; the scans take them in rows (along the settings' scan axis, or the
// nearest computed dirty voxel within h cells behind along any axis) and swap the slabs that left
// and entered; Fast sweeps runs of dirty voxels along x rows against the prefix sums of their
// (2h+1)^2 neighbouring rows; Incremental adds each changed voxel's moment change to the sums
// that contain it, and new voxels sum their cube once.

/// Wall seconds of a chunk's phases (what the playback report sums up).
struct ChunkPhases {
  double insert = 0.0;    ///< grid, row index, touched voxels
  double support = 0.0;   ///< dirty voxels and their support sums
  double features = 0.0;  ///< eigen decompositions
  double classes = 0.0;   ///< mixture classification
  ChunkPhases& operator+=(const ChunkPhases& o) {
    insert += o.insert;
    support += o.support;
    features += o.features;
    classes += o.classes;
    return *this;
  }
};

struct ChunkUpdate {
  std::size_t points = 0;
  std::size_t newVoxels = 0;
  std::size_t touchedVoxels = 0;  ///< voxels that received points
  std::size_t dirtyVoxels = 0;    ///< voxels whose features were recomputed
  std::uint64_t reads = 0;        ///< row lookups plus occupied cells visited
  std::size_t reused = 0;         ///< scans: dirty voxels whose sums came from a computed neighbour
  std::size_t slabs = 0;  ///< incremental: slabs of layers updated in parallel (0: one pass)
  ChunkPhases seconds;
  /// Dirty voxels, and for each whether it now has a class (support >= min points).
  std::vector<std::uint32_t> dirty;
  std::vector<std::uint8_t> classified;
};

class StreamingClassifier {
 public:
  /// `model` must outlive the classifier. Throws ParameterError for bad settings.
  StreamingClassifier(const AnalysisSettings& settings, SupportMethod method,
                      const MixtureModel& model);

  /// Empties the engine for a new stream with the same settings, keeping the memory of every
  /// buffer (a replay, or the next probe of a rate search, touches no fresh pages).
  void reset();

  /// Inserts points (local frame) and updates everything that depends on them.
  const ChunkUpdate& ingest(const float* x, const float* y, const float* z, std::size_t count);

  const VoxelGrid& grid() const noexcept { return m_grid; }
  const std::vector<FixedMoments>& supportSums() const noexcept { return m_sums; }
  /// The features of `voxel` from its support sums: the record its class was computed from (not
  /// stored: 56 bytes per voxel that the stream never reads again).
  EigenFeature feature(std::uint32_t voxel) const;
  const VoxelClasses& classes() const noexcept { return m_classes; }
  /// The helper that populates pages ahead of the stream; callers may add their own growing
  /// buffers (the playback's per-voxel times).
  PagePrefaulter& prefaulter() noexcept { return m_prefaulter; }

 private:
  /// The chunk into the grid, its new voxels into the row index and the per-voxel arrays, its
  /// touched voxels listed (m_touched) with the old ones' change (m_deltas, incremental): the
  /// grid's hash on one worker and the rest following on the other for big chunks. Returns the
  /// first new voxel.
  std::uint32_t insertChunk(const float* x, const float* y, const float* z, std::size_t count);
  /// Where the follower reads the grid's keys and point voxels (captured before the grid grows:
  /// reserved, they stay in place).
  struct InsertView {
    const VoxelKey* keys;
    const std::uint32_t* pointVoxel;
  };
  /// insertChunk's follower for the points [fromPoint, toPoint) and voxels [fromVoxel, toVoxel)
  /// the grid has assigned: row index, per-voxel arrays, touched voxels, then their moments.
  void followInsert(const float* x, const float* y, const float* z, std::size_t chunkFirstPoint,
                    std::size_t fromPoint, std::size_t toPoint, std::size_t fromVoxel,
                    std::size_t toVoxel, std::uint32_t firstNew, const InsertView& view);
  /// m_update emptied for the next chunk, its lists keeping their memory.
  void clearUpdate();
  /// Marks voxel v for this chunk; false when it already was.
  bool mark(std::uint32_t v);
  /// Asks the prefaulter for the pages the next chunks will grow the arrays into.
  void prefaultAhead(std::size_t newVoxels, std::size_t newPoints);
  void updateFeatures();
  /// The incremental method's copy of the occupied cells around one block of touched voxels:
  /// the rows of the block's reach, slot by slot (j fastest, then k), each slot's cells sorted
  /// along x.
  struct BlockCells {
    std::vector<std::uint32_t> slotStart;  ///< cells of slot s: [slotStart[s], slotStart[s + 1])
    std::vector<std::int32_t> at;          ///< x of each cell
    std::vector<std::uint32_t> voxel;
    std::vector<FixedMoments> moments;  ///< the cell's own moments (read once from the grid)
    std::vector<FixedMoments> change;   ///< what the block's touched voxels add to its sums
  };
  /// What one worker needs to process runs or blocks of voxels: the row window, prefix sums,
  /// the voxels it marked dirty and its reads.
  struct RunScratch {
    std::vector<const RowIndex::Row*> window;
    std::vector<FixedMoments> cellPrefix;
    std::vector<FixedMoments> own;
    BlockCells block;
    std::vector<std::uint32_t> dirty;
    std::uint64_t reads = 0;
  };
  /// onCells(cells, n) for the occupied cells within [lo, hi] (along x) of each of the (2h+1)^2 x
  /// rows around `centre` that has any; counts each row and cell as a read.
  template <typename OnCells>
  void forCellsInReach(const VoxelKey& centre, std::int32_t lo, std::int32_t hi,
                       RunScratch& scratch, OnCells&& onCells) const;
  /// Every occupied cell of the cube around `centre` (rows along x through the row index).
  template <typename OnVoxel>
  void visitCube(const VoxelKey& centre, RunScratch& scratch, OnVoxel&& onVoxel) const;
  /// Incremental method: updates the sums of old voxels and sums new ones (blocks of touched
  /// voxels).
  void incrementalUpdate(const std::vector<std::uint32_t>& touched, std::uint32_t firstNew);
  /// The incremental update of the blocks numbered in `blocks` (block b's touched voxels are
  /// m_blockVoxels[m_blockBounds[b]] up to m_blockBounds[b + 1]).
  void updateBlocks(const std::uint32_t* blocks, std::size_t count, std::uint32_t firstNew,
                    RunScratch& scratch);
  /// Marks dirty every occupied voxel within the cube of a touched one (all methods but
  /// Incremental, which marks while it updates).
  void markAround(const std::vector<std::uint32_t>& touched);
  /// `voxels` in (k, j, i) order: runs along x rows.
  void sortRowMajor(const std::vector<std::uint32_t>& voxels,
                    std::vector<std::uint32_t>& order) const;
  /// One past the run of keys keyOf(r0), keyOf(r0 + 1), ... (sorted, fewer than count): one x
  /// row, gaps of at most 2h + 1.
  template <typename KeyOf>
  std::size_t runEnd(std::size_t count, std::size_t r0, KeyOf&& keyOf) const;
  /// m_runBounds = the starts of the runs of keyOf(0..count) (sorted), then count.
  template <typename KeyOf>
  void listRuns(std::size_t count, KeyOf&& keyOf);
  /// Fast method: the sums of the dirty voxels from row prefix sums.
  void fastSums();
  /// Adds to sums[q] the moments of the cells [begin, begin + n) of a row (sorted along it) that
  /// lie within h of centre(q), for the q in [0, m) with wanted(q); centres ascend with q. One
  /// pass: prefix sums over the cells and a window that only moves forward.
  template <typename Centre, typename Wanted>
  void sweepRow(const RowIndex::Entry* begin, std::size_t n, std::size_t m, Centre&& centre,
                Wanted&& wanted, FixedMoments* sums, std::vector<FixedMoments>& cellPrefix) const;

  AnalysisSettings m_settings;
  SupportMethod m_method;
  MixturePosterior m_posterior;  ///< the model's classifier, copied by each worker
  int m_halfWidth = 0;
  VoxelGrid m_grid;
  /// The grid's occupied cells by row: the cube sweeps skip empty cells without probing them.
  RowIndex m_rows;
  std::vector<FixedMoments> m_sums;
  VoxelClasses m_classes;
  // Per chunk: generation stamps for de-duplication.
  std::vector<std::uint32_t> m_stamp;
  std::uint32_t m_generation = 0;
  std::vector<std::uint32_t> m_touched;
  /// Incremental: the chunk's moment change of each old touched voxel, at m_deltaSlot[voxel].
  std::vector<FixedMoments> m_deltas;
  std::vector<std::uint32_t> m_deltaSlot;
  ChunkUpdate m_update;
  RunScratch m_scratch;  ///< the calling thread's
  /// Keeps the pages of the growing per-voxel and per-point arrays populated ahead of the stream.
  /// Declared after every buffer it populates, so that its thread stops before they are freed.
  PagePrefaulter m_prefaulter;
  // Incremental method: the chunk's touched voxels grouped by block of 16^3 voxels, and per slab of
  // block layers its blocks and scratch (big chunks run in parallel). The fast method's runs of
  // dirty voxels along x: m_runBounds.
  std::vector<std::uint32_t> m_blockVoxels;  ///< the touched voxels, block by block
  std::vector<std::uint32_t> m_blockBounds;
  std::vector<std::uint64_t> m_blockSortItems;  ///< (block relative to the chunk's lowest, voxel)
  std::vector<std::uint64_t> m_blockSortScratch;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> m_touchedByBlock;  ///< chunks spread too far
  std::vector<std::uint32_t> m_runBounds;
  std::vector<std::uint32_t> m_slabBlocks;
  std::vector<std::uint32_t> m_slabStart;
  std::vector<std::int64_t> m_slabId;  ///< block layer / blocks per slab, from the chunk's lowest
  std::vector<std::uint32_t> m_slabsOfParity;
  std::vector<RunScratch> m_slabScratch;
  std::vector<std::uint32_t> m_runOrder;
};

}  // namespace lidarscope::core
