#pragma once
// Sufficient statistics of a point set: count, sum and sum of outer products (algorithms.md §1).

#include <Eigen/Core>

namespace lidarscope::core {

/// {n, S1 = sum d, S2 = sum d d^T} of points d expressed relative to a reference point the owner
/// knows (a voxel's centre). Keeping the reference near the points avoids the cancellation that
/// raw sums of UTM coordinates suffer. Merge = add, remove = subtract, both exact in the sense of
/// IEEE addition; shiftedBy moves the reference.
struct Moments {
  double n = 0.0;
  Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
  /// Upper triangle of S2: xx, xy, xz, yy, yz, zz.
  Eigen::Matrix<double, 6, 1> s2 = Eigen::Matrix<double, 6, 1>::Zero();

  void add(const Eigen::Vector3d& d) {
    n += 1.0;
    s1 += d;
    s2 += Eigen::Matrix<double, 6, 1>(d.x() * d.x(), d.x() * d.y(), d.x() * d.z(), d.y() * d.y(),
                                      d.y() * d.z(), d.z() * d.z());
  }
  void remove(const Eigen::Vector3d& d) {
    n -= 1.0;
    s1 -= d;
    s2 -= Eigen::Matrix<double, 6, 1>(d.x() * d.x(), d.x() * d.y(), d.x() * d.z(), d.y() * d.y(),
                                      d.y() * d.z(), d.z() * d.z());
  }
  Moments& operator+=(const Moments& other) {
    n += other.n;
    s1 += other.s1;
    s2 += other.s2;
    return *this;
  }
  Moments& operator-=(const Moments& other) {
    n -= other.n;
    s1 -= other.s1;
    s2 -= other.s2;
    return *this;
  }

  /// The same statistics relative to a reference moved by -offset, i.e. each d becomes d + offset.
  Moments shiftedBy(const Eigen::Vector3d& offset) const;

  /// Mean relative to the reference. Requires n > 0.
  Eigen::Vector3d mean() const { return s1 / n; }
  /// Unbiased covariance (S2 - S1 S1^T / n) / (n - 1); zero when n < 2.
  Eigen::Matrix3d covariance() const;
  /// Second central moment / n (the biased, maximum-likelihood normalisation).
  Eigen::Matrix3d scatterPerPoint() const;
  Eigen::Matrix3d secondMoment() const;
};

}  // namespace lidarscope::core
