#pragma once
// Refines a scale by the PCA normal's predicted error at every k (LidarScope's, beside Mitra et
// al.).
//
// Mitra's bound charges a neighbourhood of radius r a curvature bias of kappa r: the worst case,
// a one-sided neighbourhood. A plane fitted to a curved surface tilts by the curvature times the
// neighbourhood's lopsidedness, which for the actual samples can be computed: fit a quadric
// h = a + g.(u, v) + (A u^2 + 2 B uv + C v^2) / 2 in the tangent frame, then for every k the tilt
// of a least-squares plane through the k nearest of that quadric is C_k^-1 cov_k((u, v), q) (q the
// quadratic part, C_k the tangential covariance) and the noise adds sigma_n^2 tr(C_k^-1) / k.
// The refinement picks the k with the least sum. The quadric is trusted only as far as it fits:
// up to the largest k (from the start k up, in 25 % steps) whose residual variance stays within
// the sensor noise; beyond it (a crease, a tube wrapping round) no k is considered.

#include <Eigen/Core>
#include <vector>

namespace lidarscope::core {

struct RefinementFrame {
  Eigen::Vector3d tangent1;
  Eigen::Vector3d tangent2;
  Eigen::Vector3d normal;
};

/// One per thread: keeps its buffers from point to point.
class PredictedErrorRefinement {
 public:
  /// `offsets`: the neighbours relative to the query point, nearest first. Returns the chosen k
  /// in [kLow, min(kTop, offsets.size())], or kStart when the quadric does not fit even at kStart.
  int refine(const std::vector<Eigen::Vector3f>& offsets, int kStart, int kLow, int kTop,
             const RefinementFrame& frame, double sensorNoise);

 private:
  std::vector<double> m_u, m_v, m_h;  // tangent-frame coordinates of the neighbours
};

}  // namespace lidarscope::core
