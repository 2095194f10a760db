#include "core/objects/WireCurve.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace lidarscope::core {

Eigen::Vector3d WireCurve::pointAt(double s) const {
  return {origin.x() + s * direction.x(), origin.y() + s * direction.y(), heightAt(s)};
}

Eigen::Vector3d WireCurve::lowestPoint() const {
  double s = sMin;
  if (a > 0.0) {
    s = std::clamp(-b / (2.0 * a), sMin, sMax);
  } else if (heightAt(sMax) < heightAt(sMin)) {
    s = sMax;
  }
  return pointAt(s);
}

std::optional<WireCurve> fitWireCurve(const std::vector<Eigen::Vector3f>& points) {
  if (points.size() < 3) {
    return std::nullopt;
  }
  // The horizontal direction: the principal axis of the points' x, y.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3f& p : points) {
    mean += p.head<2>().cast<double>();
  }
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector2d d = p.head<2>().cast<double>() - mean;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  if (!(solver.eigenvalues()(1) > 0.0)) {
    return std::nullopt;
  }
  WireCurve curve;
  curve.direction = solver.eigenvectors().col(1).normalized();
  curve.origin = {mean.x(), mean.y(), 0.0};
  // Least squares of z = a s^2 + b s + c.
  Eigen::MatrixXd design(static_cast<Eigen::Index>(points.size()), 3);
  Eigen::VectorXd heights(static_cast<Eigen::Index>(points.size()));
  curve.sMin = std::numeric_limits<double>::infinity();
  curve.sMax = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double s = (points[i].head<2>().cast<double>() - mean).dot(curve.direction);
    const auto row = static_cast<Eigen::Index>(i);
    design(row, 0) = s * s;
    design(row, 1) = s;
    design(row, 2) = 1.0;
    heights(row) = points[i].z();
    curve.sMin = std::min(curve.sMin, s);
    curve.sMax = std::max(curve.sMax, s);
  }
  const Eigen::Vector3d abc = design.colPivHouseholderQr().solve(heights);
  curve.a = abc(0);
  curve.b = abc(1);
  curve.c = abc(2);
  curve.rmsResidual =
      std::sqrt((design * abc - heights).squaredNorm() / static_cast<double>(points.size()));
  return curve;
}

}  // namespace lidarscope::core
