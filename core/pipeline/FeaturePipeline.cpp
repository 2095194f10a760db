#include "core/pipeline/FeaturePipeline.h"

#include <chrono>
#include <cmath>

#include "core/common/Error.h"
#include "core/common/Parallel.h"
#include "core/features/FeatureFields.h"

namespace lidarscope::core {

namespace {
double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

void FeatureRun::run(const PointCloud& cloud, const AnalysisSettings& settings, TaskContext& task) {
  settings.validate();
  if (cloud.empty()) {
    throw ParameterError("the cloud has no points");
  }
  // Reuse the grid's buffers when this run owns it alone; a shared grid is never modified.
  if (m_grid.use_count() > 1 || m_grid->voxelSize() != settings.voxelSize) {
    m_grid = std::make_shared<VoxelGrid>(settings.voxelSize);
  }
  const auto start = std::chrono::steady_clock::now();
  m_grid->build(cloud, task, settings.threads);
  m_timings.voxelizeSeconds = secondsSince(start);
  rerunSupport(settings, task);
}

void FeatureRun::rerunSupport(const AnalysisSettings& settings, TaskContext& task) {
  settings.validate();
  if (settings.voxelSize != m_grid->voxelSize()) {
    throw ParameterError("a new voxel size needs a full run");
  }
  SupportParameters parameters;
  parameters.radius = settings.supportRadius;
  parameters.method = settings.method;
  parameters.scanAxis = settings.scanAxis;
  parameters.spherical = settings.sphericalDirect;
  parameters.threads = settings.threads;
  auto start = std::chrono::steady_clock::now();
  computeSupportSums(*m_grid, parameters, m_support, task);
  m_timings.supportSeconds = secondsSince(start);
  start = std::chrono::steady_clock::now();
  task.reportProgress(0.0, "features");
  computeEigenFeatures(*m_grid, m_support, settings.minSupportPoints, settings.threads, m_features,
                       task);
  task.reportProgress(1.0, "features");
  m_timings.featuresSeconds = secondsSince(start);
  m_settings = settings;
}

FeatureRun FeatureRun::sharingGrid() const {
  FeatureRun run;
  run.m_grid = m_grid;
  run.m_settings = m_settings;
  run.m_timings.voxelizeSeconds = 0.0;
  return run;
}

void FeatureRun::attachToPoints(PointCloud& cloud) const {
  const auto& pointVoxel = m_grid->pointVoxel();
  if (pointVoxel.size() != cloud.size()) {
    throw ParameterError("the features were computed for another cloud");
  }
  writeFeatureFields(cloud, m_features, &pointVoxel, m_settings.threads);
  auto* support =
      replaceOrAddField(cloud, "support_points", ScalarType::UInt32).data<std::uint32_t>();
  auto* voxels = replaceOrAddField(cloud, "voxel", ScalarType::UInt32).data<std::uint32_t>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    support[p] = m_features[pointVoxel[p]].supportPoints;
    voxels[p] = pointVoxel[p];
  }
}

}  // namespace lidarscope::core
