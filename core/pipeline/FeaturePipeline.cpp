#include "core/pipeline/FeaturePipeline.h"

#include <chrono>
#include <cmath>
#include <cstring>

#include "core/common/Error.h"
#include "core/common/Parallel.h"
#include "core/features/FeatureFields.h"
#include "core/pipeline/detail/TiledRun.h"

namespace lidarscope::core {

namespace {
double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// A point's voxel index, or its voxel's support point count, as a computed field.
class VoxelGather : public FieldSource {
 public:
  enum What { VoxelIndex, SupportPoints };
  VoxelGather(std::shared_ptr<const std::vector<std::uint32_t>> voxelOfPoint,
              std::shared_ptr<const std::vector<EigenFeature>> features, What what)
      : m_voxelOfPoint(std::move(voxelOfPoint)), m_features(std::move(features)), m_what(what) {}
  void fill(std::size_t first, std::size_t count, std::byte* out) const override {
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint32_t voxel = (*m_voxelOfPoint)[first + k];
      const std::uint32_t value = m_what == VoxelIndex ? voxel : (*m_features)[voxel].supportPoints;
      std::memcpy(out + k * sizeof(value), &value, sizeof(value));
    }
  }

 private:
  std::shared_ptr<const std::vector<std::uint32_t>> m_voxelOfPoint;
  std::shared_ptr<const std::vector<EigenFeature>> m_features;
  What m_what;
};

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
  if (m_pointsPerTile > 0 && cloud.size() > 2 * m_pointsPerTile) {
    if (m_features.use_count() > 1) {  // computed fields read the old ones
      m_features = std::make_shared<std::vector<EigenFeature>>();
    }
    std::vector<FixedMoments>().swap(m_support.sums);
    std::vector<std::shared_ptr<std::vector<EigenFeature>>> further;
    for (std::size_t k = 0; k < m_furtherRadii.size(); ++k) {
      further.push_back(std::make_shared<std::vector<EigenFeature>>());
    }
    detail::runInTiles(cloud, settings, m_furtherRadii, m_pointsPerTile, *m_grid, *m_features,
                       further, m_support.stats, m_timings, task);
    m_further.assign(further.begin(), further.end());
    m_settings = settings;
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  m_grid->build(cloud, task, settings.threads);
  if (m_bufferPolicy == BufferPolicy::Release) {
    m_grid->releaseBuildScratch();
  }
  m_timings.voxelizeSeconds = secondsSince(start);
  rerunSupport(settings, task);
  const auto furtherStart = std::chrono::steady_clock::now();
  m_further = featuresAtRadii(*this, m_furtherRadii, task);
  m_timings.supportSeconds += secondsSince(furtherStart);
}

void FeatureRun::rerunSupport(const AnalysisSettings& settings, TaskContext& task) {
  settings.validate();
  if (settings.voxelSize != m_grid->voxelSize()) {
    throw ParameterError("a new voxel size needs a full run");
  }
  if (!m_grid->hasMoments()) {
    throw ParameterError("this run was computed in tiles: a new radius needs a full run");
  }
  m_further.clear();  // of the settings before
  SupportParameters parameters;
  parameters.radius = settings.supportRadius;
  parameters.method = settings.method;
  parameters.scanAxis = settings.scanAxis;
  parameters.spherical = settings.sphericalDirect;
  parameters.threads = settings.threads;
  auto start = std::chrono::steady_clock::now();
  computeSupportSums(*m_grid, parameters, m_support, task);
  if (m_bufferPolicy == BufferPolicy::Release) {
    m_support.workspace = SupportScratch{};  // the sweep's running sums and bands
  }
  m_timings.supportSeconds = secondsSince(start);
  start = std::chrono::steady_clock::now();
  task.reportProgress(0.0, "features");
  if (m_features.use_count() > 1) {  // computed fields read the old ones
    m_features = std::make_shared<std::vector<EigenFeature>>();
  }
  computeEigenFeatures(*m_grid, m_support, settings.minSupportPoints, settings.threads, *m_features,
                       task);
  if (m_bufferPolicy == BufferPolicy::Release) {
    std::vector<FixedMoments>().swap(m_support.sums);
  }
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

void FeatureRun::attachToPoints(PointCloud& cloud, FieldStorage storage,
                                const std::string& suffix) const {
  const auto& pointVoxel = m_grid->pointVoxel();
  if (pointVoxel.size() != cloud.size()) {
    throw ParameterError("the features were computed for another cloud");
  }
  if (storage == FieldStorage::Computed) {
    const std::shared_ptr<const std::vector<std::uint32_t>> voxelOfPoint = sharedPointVoxel();
    attachComputedFeatureFields(cloud, m_features, voxelOfPoint, suffix);
    cloud.putField(PointField::computed(
        cloud.resultName("support_points" + suffix), ScalarType::UInt32, cloud.size(),
        std::make_shared<VoxelGather>(voxelOfPoint, m_features, VoxelGather::SupportPoints)));
    cloud.putField(PointField::computed(
        cloud.resultName("voxel"), ScalarType::UInt32, cloud.size(),
        std::make_shared<VoxelGather>(voxelOfPoint, m_features, VoxelGather::VoxelIndex)));
    return;
  }
  const std::vector<EigenFeature>& features = *m_features;
  writeFeatureFields(cloud, features, &pointVoxel, m_settings.threads, suffix);
  auto* support =
      replaceOrAddField(cloud, "support_points" + suffix, ScalarType::UInt32).data<std::uint32_t>();
  auto* voxels = replaceOrAddField(cloud, "voxel", ScalarType::UInt32).data<std::uint32_t>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    support[p] = features[pointVoxel[p]].supportPoints;
    voxels[p] = pointVoxel[p];
  }
}

std::vector<std::shared_ptr<const std::vector<EigenFeature>>> featuresAtRadii(
    const FeatureRun& run, const std::vector<double>& radii, TaskContext& task) {
  std::vector<std::shared_ptr<const std::vector<EigenFeature>>> features;
  features.reserve(radii.size());
  for (const double radius : radii) {
    FeatureRun at = run.sharingGrid();
    at.setBufferPolicy(BufferPolicy::Release);
    AnalysisSettings settings = run.settings();
    settings.supportRadius = radius;
    at.rerunSupport(settings, task);
    features.push_back(at.sharedFeatures());
  }
  return features;
}

}  // namespace lidarscope::core
