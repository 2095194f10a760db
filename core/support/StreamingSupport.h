#pragma once
// The support sums of a growing voxel grid, kept up to date chunk by chunk: Lalonde et al.'s
// dynamic setting (algorithms.md §6) for every support method. The streaming engine inserts a
// chunk's points into its grid, says which voxels received points (touch), and asks for the dirty
// voxels (the occupied voxels whose cube holds a touched one) with their new sums (update). Every
// method gives the same sums bit for bit as computeSupportSums on the whole grid.
//
// Direct sums each dirty voxel's cube again; the scans take the dirty voxels in rows (along the
// scan axis, or the nearest computed dirty voxel within h cells behind along any axis) and swap
// the slabs that left and entered; Fast sweeps runs of dirty voxels along x rows with prefix
// sums; Incremental adds each touched voxel's moment change to the sums that contain it, and new
// voxels sum their cube once.

#include <cstdint>
#include <memory>
#include <vector>

#include "core/common/PagePrefaulter.h"
#include "core/grid/FixedMoments.h"
#include "core/grid/VoxelGrid.h"
#include "core/support/SupportMethod.h"

namespace lidarscope::core {

/// What one chunk's update did.
struct SupportUpdate {
  /// The voxels whose sums were brought up to date, each once, in an order that depends on the
  /// chunk alone (not on the threads).
  std::vector<std::uint32_t> dirty;
  std::uint64_t reads = 0;  ///< row lookups plus occupied cells visited
  std::size_t reused = 0;   ///< scans: dirty voxels whose sums came from a computed neighbour
  std::size_t slabs = 0;    ///< incremental: slabs of blocks updated in parallel (0: one pass)
};

class StreamingSupport {
 public:
  /// Cubes of half-width `halfWidth` voxels (from supportHalfWidth); `threads` as in the settings
  /// (0: all cores). Throws ParameterError for a half-width outside [1, 127].
  StreamingSupport(SupportMethod method, int halfWidth, ScanAxis scanAxis, int threads);
  ~StreamingSupport();
  StreamingSupport(StreamingSupport&&) noexcept;
  StreamingSupport& operator=(StreamingSupport&&) noexcept;

  /// Forgets the stream, keeping the memory of every buffer (a replay touches no fresh pages).
  void reset();
  /// Address space for `voxels` voxels, so that growing does not move the arrays.
  void reserve(std::size_t voxels);
  /// Starts a chunk; the grid holds `voxelCount` voxels, all added before.
  void beginChunk(std::size_t voxelCount);
  /// The grid's new voxels [from, to), at keys[from..to). May run on another thread than the
  /// grid's inserts, as long as one thread makes every addVoxels and touch call of a chunk.
  void addVoxels(const VoxelKey* keys, std::size_t from, std::size_t to);
  /// Voxel v (added) received a point of the chunk. Called before the chunk's moments are added
  /// to the grid: the incremental method keeps an old voxel's moments from before.
  void touch(const VoxelGrid& grid, std::uint32_t v);
  /// Once the chunk's moments are in the grid: the dirty voxels' sums brought up to date.
  const SupportUpdate& update(const VoxelGrid& grid);

  /// Sums of every voxel added so far (index = voxel).
  const std::vector<FixedMoments>& sums() const noexcept;
  /// The voxels touched by the current chunk, each once.
  const std::vector<std::uint32_t>& touched() const noexcept;
  /// Asks `prefaulter` for the pages the next chunks grow the per-voxel arrays into.
  void prefaultAhead(PagePrefaulter& prefaulter, std::size_t newVoxels);

 private:
  struct State;
  std::unique_ptr<State> m_state;
};

}  // namespace lidarscope::core
