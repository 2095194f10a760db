#pragma once
// Cloud -> voxel grid -> support sums -> eigen features, with timings: what `features`, the UI
// and playback run. Buffers persist in the run object, so a repeated run (new radius, new
// threshold) reuses them.

#include <memory>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/common/TaskContext.h"
#include "core/features/EigenFeatures.h"
#include "core/grid/VoxelGrid.h"
#include "core/settings/AnalysisSettings.h"
#include "core/support/SupportSums.h"

namespace lidarscope::core {

/// How attachToPoints stores the per-point fields.
enum class FieldStorage {
  Columns,  ///< a column per field (what the window colours by)
  Computed  ///< computed fields (PointField::computed): filled as a writer reads them, no column
};

/// What a run keeps between runs.
enum class BufferPolicy {
  Reuse,   ///< every buffer, so that a rerun touches no fresh pages (the window, --repeat)
  Release  ///< only the results: the grid's sort buffers and the support sums are freed as soon
           ///< as they are used (a one-shot command on a big cloud)
};

/// The tile size of one-shot commands (FeatureRun::setTiling): small enough that a tile's grid,
/// sums and features stay a small part of a big cloud's memory and in the caches, large enough
/// that the halo of a 0.8 m support adds a fraction of a tile.
inline constexpr std::size_t kOneShotPointsPerTile = 250000;

struct FeatureTimings {
  double voxelizeSeconds = 0.0;
  double supportSeconds = 0.0;
  double featuresSeconds = 0.0;
  double totalSeconds() const { return voxelizeSeconds + supportSeconds + featuresSeconds; }
};

class FeatureRun {
 public:
  /// Full run: voxelise, support sums, features. Throws ParameterError (bad settings or an empty
  /// cloud), CancelledError; on a throw the previous results are left as they were only if the
  /// failure happened in validation (callers that need the old result keep a copy).
  void run(const PointCloud& cloud, const AnalysisSettings& settings,
           TaskContext& task = TaskContext::none());
  /// Re-runs only support sums and features (the grid is kept): a new radius or method.
  void rerunSupport(const AnalysisSettings& settings, TaskContext& task = TaskContext::none());
  /// A run that shares this run's grid (read-only) and has no support or features yet: the UI
  /// builds a new radius on it while the current result stays intact. A later run() on either
  /// builds a fresh grid instead of touching the shared one.
  FeatureRun sharingGrid() const;
  const AnalysisSettings& lastSettings() const { return m_settings; }
  /// Reuse unless told otherwise. With Release, support().sums is empty after a run.
  void setBufferPolicy(BufferPolicy policy) noexcept { m_bufferPolicy = policy; }
  /// Runs on clouds of more than twice `pointsPerTile` points compute the grid a tile of about
  /// that many points at a time (squares of voxel columns with a halo of the support's reach),
  /// holding one tile's grid and sums at once: the same features for every voxel, the same voxel
  /// numbering. grid() then holds keys and point voxels only (VoxelGrid::hasMoments() false),
  /// support().sums stays empty and rerunSupport() refuses (it needs the moments). 0 (the
  /// default): never.
  void setTiling(std::size_t pointsPerTile) noexcept { m_pointsPerTile = pointsPerTile; }
  /// run() also computes the features at each of `radii` on the same grid (the support sums
  /// again at each, then freed): a forest's further radii. In tiles, every tile gives them too,
  /// its halo that of the largest radius, so they equal the whole grid's as the first radius's
  /// do. rerunSupport() drops them (they are of the settings of the run() that made them).
  /// Empty (the default): the one radius.
  void setFurtherRadii(std::vector<double> radii) {
    m_furtherRadii = std::move(radii);
    m_further.clear();  // until the next run()
  }
  const std::vector<double>& furtherRadii() const { return m_furtherRadii; }

  const VoxelGrid& grid() const { return *m_grid; }
  /// The grid's voxel of every point, shared with the grid (for computed per-point fields).
  std::shared_ptr<const std::vector<std::uint32_t>> sharedPointVoxel() const {
    return {m_grid, &m_grid->pointVoxel()};
  }
  const SupportResult& support() const { return m_support; }
  const std::vector<EigenFeature>& features() const { return *m_features; }
  /// features(), shared: a later run() builds new ones and leaves these as they are.
  std::shared_ptr<const std::vector<EigenFeature>> sharedFeatures() const { return m_features; }
  /// The features at furtherRadii()[k] of the last run() (null before one).
  std::shared_ptr<const std::vector<EigenFeature>> furtherFeatures(std::size_t k) const {
    return k < m_further.size() ? m_further[k] : nullptr;
  }
  const FeatureTimings& timings() const { return m_timings; }
  const AnalysisSettings& settings() const { return m_settings; }

  /// Adds (or overwrites) per-point fields: every Feature, plus support_points (u32) and
  /// voxel (u32, the voxel index). Points of voxels without features get NaN feature values.
  /// Computed fields share this run's grid and features, which a later run() then leaves alone
  /// (it builds new ones), so the fields stay valid for as long as the cloud keeps them.
  /// `suffix` ends the names of the features and support_points (not voxel, the grid's): the
  /// fields of one radius among several ("_r0.8").
  void attachToPoints(PointCloud& cloud, FieldStorage storage = FieldStorage::Columns,
                      const std::string& suffix = {}) const;

 private:
  AnalysisSettings m_settings;
  BufferPolicy m_bufferPolicy = BufferPolicy::Reuse;
  std::size_t m_pointsPerTile = 0;
  std::vector<double> m_furtherRadii;
  std::vector<std::shared_ptr<const std::vector<EigenFeature>>> m_further;  ///< per further radius
  std::shared_ptr<VoxelGrid> m_grid = std::make_shared<VoxelGrid>(0.1);
  SupportResult m_support;
  /// Shared with the computed fields attachToPoints made (a run then starts a new vector).
  std::shared_ptr<std::vector<EigenFeature>> m_features =
      std::make_shared<std::vector<EigenFeature>>();
  FeatureTimings m_timings;
};

/// The features of `run`'s grid at each of `radii` (support sums and features again on the shared
/// grid, the grid untouched, each radius's sums freed before the next): the further radii of a
/// model that sees several, when the run did not compute them (setFurtherRadii). Throws
/// ParameterError for a run computed in tiles (its grid keeps no moments).
std::vector<std::shared_ptr<const std::vector<EigenFeature>>> featuresAtRadii(
    const FeatureRun& run, const std::vector<double>& radii,
    TaskContext& task = TaskContext::none());

}  // namespace lidarscope::core
