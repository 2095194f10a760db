#pragma once
// Lalonde et al.'s dynamic setting (algorithms.md §6): points arrive in chunks with no bounds known
// in advance; each chunk is inserted into the voxel grid and only the voxels whose support cube
// holds a changed voxel get new support sums (StreamingSupport, any support method), features and
// classes. This class orchestrates: the insert (on two workers for big chunks), the support
// update, the features and classes, and the pages prefaulted ahead of the stream.

#include <cstdint>
#include <vector>

#include "core/classify/MixtureClassifier.h"
#include "core/classify/VoxelClasses.h"
#include "core/common/PagePrefaulter.h"
#include "core/features/EigenFeatures.h"
#include "core/grid/VoxelGrid.h"
#include "core/settings/AnalysisSettings.h"
#include "core/support/StreamingSupport.h"
#include "core/support/SupportMethod.h"

namespace lidarscope::core {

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
  const std::vector<FixedMoments>& supportSums() const noexcept { return m_support.sums(); }
  /// The features of `voxel` from its support sums: the record its class was computed from (not
  /// stored: 56 bytes per voxel that the stream never reads again).
  EigenFeature feature(std::uint32_t voxel) const;
  const VoxelClasses& classes() const noexcept { return m_classes; }
  /// The helper that populates pages ahead of the stream; callers may add their own growing
  /// buffers (the playback's per-voxel times).
  PagePrefaulter& prefaulter() noexcept { return m_prefaulter; }

 private:
  /// The chunk into the grid, its new voxels and touched ones to the support: the grid's hash on
  /// one worker and the rest following on the other for big chunks. Returns the first new voxel.
  std::uint32_t insertChunk(const float* x, const float* y, const float* z, std::size_t count);
  /// Where the follower reads the grid's keys and point voxels (captured before the grid grows:
  /// reserved, they stay in place).
  struct InsertView {
    const VoxelKey* keys;
    const std::uint32_t* pointVoxel;
  };
  /// insertChunk's follower for the points [fromPoint, toPoint) and voxels [fromVoxel, toVoxel)
  /// the grid has assigned: the support's row index and touched voxels, the per-voxel arrays,
  /// then the points' moments.
  void followInsert(const float* x, const float* y, const float* z, std::size_t chunkFirstPoint,
                    std::size_t fromPoint, std::size_t toPoint, std::size_t fromVoxel,
                    std::size_t toVoxel, const InsertView& view);
  /// m_update emptied for the next chunk, its lists keeping their memory.
  void clearUpdate();
  /// Asks the prefaulter for the pages the next chunks will grow the arrays into.
  void prefaultAhead(std::size_t newVoxels, std::size_t newPoints);
  void updateFeatures();

  AnalysisSettings m_settings;
  MixturePosterior m_posterior;  ///< the model's classifier, copied by each worker
  VoxelGrid m_grid;
  StreamingSupport m_support;
  VoxelClasses m_classes;
  ChunkUpdate m_update;
  /// Keeps the pages of the growing per-voxel and per-point arrays populated ahead of the stream.
  /// Declared after every buffer it populates, so that its thread stops before they are freed.
  PagePrefaulter m_prefaulter;
};

}  // namespace lidarscope::core
