#pragma once
// A wire's curve: the parabola z = a s^2 + b s + c fitted by least squares in the wire's vertical
// plane (s along its horizontal direction), the small-sag form of the catenary a hanging cable
// takes. Its span, sag and lowest point are the measurements a line inspector reads.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace lidarscope::core {

struct WireCurve {
  Eigen::Vector3d origin =
      Eigen::Vector3d::Zero();  ///< s = 0 (z = 0 there; curve heights absolute)
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  ///< horizontal, unit
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  double sMin = 0.0;  ///< the span's ends along `direction`
  double sMax = 0.0;
  double rmsResidual = 0.0;  ///< of z about the curve (m)

  double span() const { return sMax - sMin; }
  /// Height of the curve at s.
  double heightAt(double s) const { return (a * s + b) * s + c; }
  /// The chord between the span's ends minus the curve, at mid-span: a L^2 / 4.
  double sag() const { return a * span() * span() / 4.0; }
  /// The curve's lowest point within the span (world frame of the fitted points).
  Eigen::Vector3d lowestPoint() const;
  Eigen::Vector3d pointAt(double s) const;
};

/// The curve of `points`; none for fewer than 3 points or points without a horizontal extent.
std::optional<WireCurve> fitWireCurve(const std::vector<Eigen::Vector3f>& points);

}  // namespace lidarscope::core
