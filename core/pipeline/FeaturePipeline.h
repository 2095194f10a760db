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

  const VoxelGrid& grid() const { return *m_grid; }
  const SupportResult& support() const { return m_support; }
  const std::vector<EigenFeature>& features() const { return m_features; }
  const FeatureTimings& timings() const { return m_timings; }
  const AnalysisSettings& settings() const { return m_settings; }

  /// Adds (or overwrites) per-point fields: every Feature, plus support_points (u32) and
  /// voxel (u32, the voxel index). Points of voxels without features get NaN feature values.
  void attachToPoints(PointCloud& cloud) const;

 private:
  AnalysisSettings m_settings;
  std::shared_ptr<VoxelGrid> m_grid = std::make_shared<VoxelGrid>(0.1);
  SupportResult m_support;
  std::vector<EigenFeature> m_features;
  FeatureTimings m_timings;
};

}  // namespace lidarscope::core
