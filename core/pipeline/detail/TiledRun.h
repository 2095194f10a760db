#pragma once
// FeatureRun's tiled mode (FeatureRun::setTiling): the cloud's voxels numbered once without their
// moments, then the grid, support sums and features built one tile of voxel columns at a time.

#include <cstddef>
#include <memory>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/common/TaskContext.h"
#include "core/features/EigenFeatures.h"
#include "core/grid/VoxelGrid.h"
#include "core/settings/AnalysisSettings.h"
#include "core/support/SupportSums.h"

namespace lidarscope::core {
struct FeatureTimings;
}

namespace lidarscope::core::detail {

/// Numbers the cloud's voxels into `numbering` (VoxelGrid::Contents::Numbering: the voxel indices
/// a whole-grid build gives) and computes every voxel's features into `features`, and at each of
/// `furtherRadii` into `further` (one vector each), a tile of about `pointsPerTile` points at a
/// time. Tiles are squares of T x T voxel columns aligned to the voxel grid's origin; a tile's
/// grid holds its points and those within the largest radius's support half-width h of it, so
/// each of its own voxels has its whole cube at every radius and exactly the whole-grid sums
/// (integer moments), hence exactly the whole-grid features. `stats` sums the tiles' support
/// work at the first radius.
void runInTiles(const PointCloud& cloud, const AnalysisSettings& settings,
                const std::vector<double>& furtherRadii, std::size_t pointsPerTile,
                VoxelGrid& numbering, std::vector<EigenFeature>& features,
                const std::vector<std::shared_ptr<std::vector<EigenFeature>>>& further,
                SupportStats& stats, FeatureTimings& timings, TaskContext& task);

}  // namespace lidarscope::core::detail
