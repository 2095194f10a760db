#include "core/analysis/NormalError.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/common/Error.h"
#include "core/common/Quantiles.h"

namespace lidarscope::core {

std::vector<double> normalAngles(const PointCloud& truth,
                                 const std::vector<EigenFeature>& estimated) {
  if (estimated.size() != truth.size()) {
    throw ParameterError("normal error: " + std::to_string(estimated.size()) + " estimates for " +
                         std::to_string(truth.size()) + " points");
  }
  const PointField* fields[3] = {truth.findField("normal_x"), truth.findField("normal_y"),
                                 truth.findField("normal_z")};
  if (fields[0] == nullptr || fields[1] == nullptr || fields[2] == nullptr) {
    throw ParameterError(
        "the cloud has no ground-truth normals (fields normal_x, normal_y, normal_z)");
  }
  std::vector<double> angles(truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Eigen::Vector3d t(fields[0]->valueAsDouble(i), fields[1]->valueAsDouble(i),
                            fields[2]->valueAsDouble(i));
    const EigenFeature& f = estimated[i];
    const double norm = t.norm();
    if (!f.valid || !(norm > 0.0)) {
      angles[i] = 90.0;
      continue;
    }
    const double cosine = std::min(1.0, std::fabs(t.dot(f.e2.cast<double>())) / norm);
    angles[i] = std::acos(cosine) * 180.0 / M_PI;
  }
  return angles;
}

NormalErrorSummary normalError(const PointCloud& truth,
                               const std::vector<EigenFeature>& estimated) {
  std::vector<double> angles = normalAngles(truth, estimated);
  NormalErrorSummary summary;
  summary.points = angles.size();
  summary.missing = static_cast<std::size_t>(std::count_if(
      estimated.begin(), estimated.end(), [](const EigenFeature& f) { return !f.valid; }));
  if (angles.empty()) {
    return summary;
  }
  summary.meanDegrees =
      std::accumulate(angles.begin(), angles.end(), 0.0) / static_cast<double>(angles.size());
  const Quantiles q = quantiles(angles);
  summary.medianDegrees = q.median;
  summary.p90Degrees = q.p90;
  return summary;
}

}  // namespace lidarscope::core
