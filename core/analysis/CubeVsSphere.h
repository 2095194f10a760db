#pragma once
// How far the voxel-cube support (what the fast methods sum) is from the exact per-point ball of
// the same radius (what Open3D, PCL and CloudCompare compute): eigenvalues, normals and the
// dominant saliency, on a sample of the points.

#include <cstddef>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/common/Quantiles.h"
#include "core/common/TaskContext.h"
#include "core/pipeline/FeaturePipeline.h"

namespace lidarscope::core {

struct CubeVsSphereReport {
  std::size_t sampled = 0;        ///< points compared (both supports with >= min points)
  double cubeToBallPoints = 0.0;  ///< median ratio of support sizes (the cube is larger)
  /// Shape: |e_i(cube) - e_i(ball)| with e_i = l_i / (l0 + l1 + l2), per eigenvalue (0..1).
  Quantiles eigenvalueDifference[3];
  /// Size: median of (l0 + l1 + l2)(cube) / (l0 + l1 + l2)(ball); the cube reaches further.
  double spreadRatio = 0.0;
  Quantiles normalAngleDegrees;    ///< angle between e2 (cube) and e2 (ball), 0..90
  double saliencyAgreement = 0.0;  ///< fraction with the same argmax of (l2, l0-l1, l1-l2)
};

/// Compares the voxel features of `run` (computed on `cloud`) with exact balls of the run's
/// radius around every `stride`-th point. Deterministic for any thread count.
CubeVsSphereReport compareCubeWithSphere(const PointCloud& cloud, const FeatureRun& run,
                                         std::size_t stride,
                                         TaskContext& task = TaskContext::none());

/// The dominant saliency of descending eigenvalues: 0 scatter (l2), 1 linear (l0-l1), 2 surface
/// (l1-l2).
int dominantSaliency(const float lambda[3]) noexcept;

}  // namespace lidarscope::core
