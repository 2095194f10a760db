#pragma once
// Angle between estimated and true normals, unoriented (0..90 degrees): PCA normals have no sign.

#include <cstddef>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/features/EigenFeatures.h"

namespace lidarscope::core {

struct NormalErrorSummary {
  double meanDegrees = 0.0;
  double medianDegrees = 0.0;
  double p90Degrees = 0.0;
  std::size_t points = 0;
  /// Points without an estimate; they count as 90 degrees in the statistics (a method does not
  /// look better by giving up).
  std::size_t missing = 0;
};

/// True normals from the cloud's normal_x/y/z fields (ParameterError names what is absent), one
/// estimate per point (features[i].e2).
NormalErrorSummary normalError(const PointCloud& truth, const std::vector<EigenFeature>& estimated);

/// The per-point angles (degrees) the summary is made of.
std::vector<double> normalAngles(const PointCloud& truth,
                                 const std::vector<EigenFeature>& estimated);

}  // namespace lidarscope::core
