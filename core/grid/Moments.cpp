#include "core/grid/Moments.h"

namespace lidarscope::core {

Moments Moments::shiftedBy(const Eigen::Vector3d& offset) const {
  // sum (d + o)(d + o)^T = S2 + S1 o^T + o S1^T + n o o^T
  Moments shifted = *this;
  const Eigen::Vector3d& o = offset;
  shifted.s1 = s1 + n * o;
  shifted.s2[0] += 2.0 * s1.x() * o.x() + n * o.x() * o.x();
  shifted.s2[1] += s1.x() * o.y() + o.x() * s1.y() + n * o.x() * o.y();
  shifted.s2[2] += s1.x() * o.z() + o.x() * s1.z() + n * o.x() * o.z();
  shifted.s2[3] += 2.0 * s1.y() * o.y() + n * o.y() * o.y();
  shifted.s2[4] += s1.y() * o.z() + o.y() * s1.z() + n * o.y() * o.z();
  shifted.s2[5] += 2.0 * s1.z() * o.z() + n * o.z() * o.z();
  return shifted;
}

Eigen::Matrix3d Moments::secondMoment() const {
  Eigen::Matrix3d m;
  m << s2[0], s2[1], s2[2], s2[1], s2[3], s2[4], s2[2], s2[4], s2[5];
  return m;
}

Eigen::Matrix3d Moments::covariance() const {
  if (n < 2.0) {
    return Eigen::Matrix3d::Zero();
  }
  return (secondMoment() - s1 * s1.transpose() / n) / (n - 1.0);
}

Eigen::Matrix3d Moments::scatterPerPoint() const {
  if (n < 1.0) {
    return Eigen::Matrix3d::Zero();
  }
  return (secondMoment() - s1 * s1.transpose() / n) / n;
}

}  // namespace lidarscope::core
