#pragma once
// One 3D-NDT cell (algorithms.md §5): the Gaussian of the points in it, regularised so that flat
// and linear cells stay invertible, its unnormalised score, orientation class and ellipsoid axes.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/grid/Moments.h"

namespace lidarscope::core {

/// The paper's colours: horizontal green, vertical cyan, inclined blue, rough red.
enum class NdtCellClass : std::uint8_t { Horizontal, Vertical, Inclined, Rough };
std::string_view ndtCellClassName(NdtCellClass cellClass) noexcept;
/// The class of a covariance with smallest-eigenvalue share l2 / (l0 + l1 + l2) and normal
/// z-component normalZ (|e2 . z|): rough above `roughness`, else by the normal's tilt.
NdtCellClass orientationClass(double smallestShare, double normalZ, double roughness) noexcept;

struct NdtOptions {
  double cellSize = 1.0;  ///< metres (the octree's smallest cell)
  /// Fewer points: no Gaussian (score 0). The paper needs 3 (PCL 6); 5 keeps the unbiased
  /// covariance of a cell from being mostly noise.
  int minPoints = 5;
  /// Eigenvalues below this fraction of the largest are raised to it (PCL, Magnusson eq. 6.11).
  double eigenvalueFloor = 0.01;
  /// Rough: l2 / (l0 + l1 + l2) of the raw eigenvalues above this (no dominant plane).
  double roughness = 0.1;
  /// NDT-Octree: root cells and the split rule (perception_oru defaults).
  double octreeRootSize = 4.0;
  int octreeMaxPoints = 10;

  /// Throws ParameterError naming the first invalid value.
  void validate() const;
};

struct NdtCell {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  ///< local frame
  Eigen::Matrix3d inverse = Eigen::Matrix3d::Zero();
  Eigen::Vector3d eigenvalues =
      Eigen::Vector3d::Zero();  ///< of the regularised covariance, descending
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< columns e0, e1, e2 (e2 the normal)
  std::uint32_t points = 0;
  NdtCellClass cellClass = NdtCellClass::Rough;

  /// The regularised covariance axes diag(eigenvalues) axes^T.
  Eigen::Matrix3d covariance() const { return axes * eigenvalues.asDiagonal() * axes.transpose(); }

  /// exp(-(x - mu)^T Sigma^-1 (x - mu) / 2), in [0, 1], 1 at the mean.
  double score(const Eigen::Vector3d& x) const {
    const Eigen::Vector3d d = x - mean;
    return std::exp(-0.5 * d.dot(inverse * d));
  }
};

/// The cell of `moments` (relative to `reference`), or nothing when it holds fewer than
/// options.minPoints points or all of them coincide.
std::optional<NdtCell> makeNdtCell(const Moments& moments, const Eigen::Vector3d& reference,
                                   const NdtOptions& options);

}  // namespace lidarscope::core
