#pragma once
// Sparse voxel grid of sufficient statistics (algorithms.md §1), the structure every later stage
// (support sums, features, playback) reads.

#include <absl/container/flat_hash_map.h>

#include <Eigen/Core>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/common/HugePages.h"
#include "core/common/TaskContext.h"
#include "core/grid/FixedMoments.h"
#include "core/grid/Moments.h"
#include "core/grid/RadixSort.h"
#include "core/grid/VoxelKey.h"

namespace lidarscope::core {

/// Occupied voxels, each with its key and exact moments (FixedMoments, grid frame); a hash map
/// from key to voxel index; and the voxel index of every inserted point.
///
/// Coordinates are the cloud's local frame (PointCloud::origin() removed), quantised to
/// voxel / 4096; voxel (i, j, k) spans [i v, (i + 1) v) on x and so on. build() orders voxels by
/// (k, j, i), x fastest; insertPoints() appends new voxels in order of creation. Voxel indices
/// are stable: a voxel emptied by removal keeps its slot with n = 0.
/// Memory per occupied voxel: 12 bytes of key + 80 of moments + about 16 of hash map; per point
/// 4 bytes (its voxel), plus 8 bytes of reusable scratch during build(). Not thread-safe for
/// mutation; const methods may run concurrently.
class VoxelGrid {
 public:
  /// Throws ParameterError unless voxelSize is positive and finite.
  explicit VoxelGrid(double voxelSize);

  double voxelSize() const noexcept { return m_voxelSize; }
  /// Length of one quantisation step (voxel / 4096).
  double quantum() const noexcept { return m_quantum; }
  std::size_t voxelCount() const noexcept { return m_keys.size(); }
  std::size_t pointCount() const noexcept { return m_pointVoxel.size(); }

  /// What build() fills.
  enum class Contents {
    Moments,   ///< the whole grid
    Numbering  ///< keys and point voxels only (hasMoments() false): the voxel numbering a tiled
               ///< run gives its tiles' voxels, without holding 80 bytes of moments per voxel
  };
  /// Clears the grid and inserts every point of cloud (batch voxelisation, sort-based), on
  /// `threads` workers (0: all cores) for everything but the radix sort; the same grid with any
  /// thread count.
  void build(const PointCloud& cloud, TaskContext& task = TaskContext::none(), int threads = 0,
             Contents contents = Contents::Moments);
  /// False after a Numbering build: fixedMoments() and count() must not be used.
  bool hasMoments() const noexcept { return m_moments.size() == m_keys.size(); }
  /// True when the voxels are numbered in (k, j, i) order, as every sort-based build() numbers
  /// them (a cloud too wide to pack its keys is hashed in order of arrival instead; a stream keeps
  /// the order only while its new voxels come after the old). NeighbourSweep needs it.
  bool keysSorted() const noexcept { return m_keysSorted; }
  /// Appends points (a batch of a stream); point indices continue from pointCount(). Returns the
  /// index of the first voxel this call created. A point outside the grid's range (or NaN)
  /// throws ParameterError before any point of the batch is added.
  std::size_t insertPoints(const float* x, const float* y, const float* z, std::size_t count,
                           TaskContext& task = TaskContext::none());
  /// The two halves of insertPoints(), for a caller that runs them apart (the streaming engine
  /// finds voxels on one worker and sums moments on the other). assignVoxels() appends the points'
  /// voxel indices, creating voxels with zero moments, and returns the first it created;
  /// addMoments() then adds the moments of the points from `firstPoint` on (x, y, z pointing at
  /// that point). Neither checks the points: the caller runs checkPoints() on them first, and
  /// adds the moments of every assigned point before the grid is read. addMoments() may run
  /// beside a later assignVoxels() when the grid's reserve() holds both calls' voxels and points.
  std::size_t assignVoxels(const float* x, const float* y, const float* z, std::size_t count);
  void addMoments(const float* x, const float* y, const float* z, std::size_t firstPoint,
                  std::size_t count);
  /// Throws what insertPoints() would for these points (ParameterError naming the first one
  /// outside the grid's range, or NaN, or for more points than the grid can index), without
  /// changing anything: a caller that inserts a
  /// batch in parts checks it whole first.
  void checkPoints(const float* x, const float* y, const float* z, std::size_t count) const;
  /// Address space for at least `voxels` voxels and `points` points, so that insertPoints() grows
  /// in place (a stream's growth by copying would touch every page again).
  void reserve(std::size_t voxels, std::size_t points);
  /// Empties the grid, keeping its buffers and its hash table's memory: a rebuild or a replayed
  /// stream grows into pages already mapped instead of first-touching them.
  void reset();
  /// Frees the sort buffers build() keeps for the next build (16 bytes per point): a one-shot
  /// pipeline does not rebuild.
  void releaseBuildScratch() noexcept;
  /// Subtracts an earlier-inserted point's contribution from its voxel (exact).
  void removePoint(std::size_t pointIndex, const Eigen::Vector3f& position);

  const VoxelKey& key(std::size_t voxel) const noexcept { return m_keys[voxel]; }
  const std::vector<VoxelKey>& keys() const noexcept { return m_keys; }
  const FixedMoments& fixedMoments(std::size_t voxel) const noexcept { return m_moments[voxel]; }
  const std::vector<FixedMoments>& allFixedMoments() const noexcept { return m_moments; }
  /// Points in the voxel (moments needed).
  std::uint64_t count(std::size_t voxel) const noexcept { return m_moments[voxel].n; }
  /// Points in every voxel: the moments' counts, or after a Numbering build counted over
  /// pointVoxel().
  std::vector<std::uint32_t> pointsPerVoxel() const;
  /// Points in one voxel, with or without moments (without: a pass over pointVoxel()).
  std::uint64_t pointsIn(std::size_t voxel) const;
  /// Voxel index of every inserted point.
  const std::vector<std::uint32_t>& pointVoxel() const noexcept { return m_pointVoxel; }

  /// Voxel holding key, if occupied. The first call after build() creates the hash index.
  std::optional<std::uint32_t> find(const VoxelKey& key) const;
  /// Quantised grid-frame coordinates of a local-frame position; throws ParameterError for NaN
  /// or outside the key range (+-2^20 voxels).
  std::array<std::int64_t, 3> quantize(const Eigen::Vector3f& position) const;
  VoxelKey keyOf(const Eigen::Vector3f& position) const { return keyOfQuanta(quantize(position)); }
  static VoxelKey keyOfQuanta(const std::array<std::int64_t, 3>& q) noexcept {
    return {static_cast<std::int32_t>(q[0] >> FixedMoments::kQuantaBits),
            static_cast<std::int32_t>(q[1] >> FixedMoments::kQuantaBits),
            static_cast<std::int32_t>(q[2] >> FixedMoments::kQuantaBits)};
  }
  /// The voxel centre in quanta: the reference that makes a voxel's or a support's sums small.
  static std::array<std::int64_t, 3> centreQuanta(const VoxelKey& key) noexcept {
    constexpr std::int64_t half = FixedMoments::kQuantaPerVoxel / 2;
    return {key.i * FixedMoments::kQuantaPerVoxel + half,
            key.j * FixedMoments::kQuantaPerVoxel + half,
            key.k * FixedMoments::kQuantaPerVoxel + half};
  }
  Eigen::Vector3d centre(const VoxelKey& key) const {
    return (Eigen::Vector3d(key.i, key.j, key.k).array() + 0.5).matrix() * m_voxelSize;
  }
  /// Moments of fixed (any sum of voxels) relative to the centre of `around`, in metres.
  Moments decode(const FixedMoments& fixed, const VoxelKey& around) const {
    return fixed.decode(centreQuanta(around), m_quantum);
  }
  /// The voxel's own moments relative to its centre, in metres.
  Moments moments(std::size_t voxel) const { return decode(m_moments[voxel], m_keys[voxel]); }
  /// Mean (local frame) and unbiased covariance of the voxel's points.
  Eigen::Vector3d mean(std::size_t voxel) const;
  Eigen::Matrix3d covariance(std::size_t voxel) const { return moments(voxel).covariance(); }

  /// Bytes held per occupied voxel (records plus hash map), for the benchmarks.
  double bytesPerVoxel() const;

 private:
  std::uint32_t voxelFor(const VoxelKey& key);
  /// quantize() without the checks, for coordinates already known to be in range.
  std::array<std::int64_t, 3> quantizeUnchecked(float x, float y, float z) const noexcept {
    return {roundToStep(x), roundToStep(y), roundToStep(z)};
  }
  /// floor(value * quanta per metre + 0.5) without a libm call (the hot loop of build()).
  std::int64_t roundToStep(float value) const noexcept {
    const double scaled = static_cast<double>(value) * m_quantaPerMetre + 0.5;
    const auto truncated = static_cast<std::int64_t>(scaled);
    return truncated - (scaled < static_cast<double>(truncated) ? 1 : 0);
  }
  /// Builds the key -> voxel hash map on first use (build() does not need it).
  void ensureIndex() const;

  double m_voxelSize;
  double m_quantum;
  double m_quantaPerMetre;
  std::vector<VoxelKey> m_keys;
  std::vector<FixedMoments> m_moments;
  bool m_keysSorted = true;
  std::vector<std::uint32_t> m_pointVoxel;
  // Built lazily and at most once per build (std::call_once keeps concurrent const find() safe).
  using Index =
      absl::flat_hash_map<std::uint64_t, std::uint32_t, absl::Hash<std::uint64_t>,
                          std::equal_to<std::uint64_t>,
                          HugePageAllocator<std::pair<const std::uint64_t, std::uint32_t>>>;
  mutable Index m_index;
  // Lazy index: built once by the first find(); `ready` spares later finds the call_once, which
  // a playback calls per voxel. Behind a pointer so that the grid stays movable.
  struct IndexState {
    std::once_flag once;
    std::atomic<bool> ready{false};
  };
  mutable std::unique_ptr<IndexState> m_indexState = std::make_unique<IndexState>();
  /// build()'s last pass over the points sorted by voxel: keyAt(s) and pointAt(s) are the
  /// linear key and the point of sorted item s.
  template <typename KeyAt, typename PointAt>
  void assignSortedPoints(const float* x, const float* y, const float* z, std::size_t count,
                          int threads, bool withMoments, TaskContext& task, KeyAt keyAt,
                          PointAt pointAt);
  // Reused by build() so repeated builds do not touch fresh pages: packed items, or (key, point)
  // pairs when the key and the point index do not share 64 bits.
  std::vector<std::uint64_t> m_sortItems;
  std::vector<std::uint64_t> m_sortScratch;
  std::vector<KeyedIndex> m_wideSortItems;
  std::vector<KeyedIndex> m_wideSortScratch;
};

}  // namespace lidarscope::core
