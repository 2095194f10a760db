#include "core/settings/AnalysisSettings.h"

#include <cmath>

#include "core/common/Error.h"
#include "core/support/SupportSums.h"

namespace lidarscope::core {

void AnalysisSettings::validate() const {
  if (!(voxelSize > 0.0) || !std::isfinite(voxelSize)) {
    throw ParameterError("voxel size must be a positive number of metres (got " +
                         std::to_string(voxelSize) + ")");
  }
  supportHalfWidth(supportRadius, voxelSize);  // throws for bad radii
  if (sphericalDirect && method != SupportMethod::Direct) {
    throw ParameterError("a spherical support is available with the direct method only");
  }
  if (minSupportPoints < 3) {
    throw ParameterError(
        "minimum support points must be at least 3 (a covariance needs them), got " +
        std::to_string(minSupportPoints));
  }
  if (threads < 0) {
    throw ParameterError("threads must be 0 (all cores) or more");
  }
}

}  // namespace lidarscope::core
