#include "core/ndt/NdtCell.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "core/common/Error.h"

namespace lidarscope::core {

std::string_view ndtCellClassName(NdtCellClass cellClass) noexcept {
  switch (cellClass) {
    case NdtCellClass::Horizontal:
      return "horizontal";
    case NdtCellClass::Vertical:
      return "vertical";
    case NdtCellClass::Inclined:
      return "inclined";
    case NdtCellClass::Rough:
      return "rough";
  }
  return "?";
}

void NdtOptions::validate() const {
  const auto fail = [](const std::string& what) { throw ParameterError("NDT: " + what); };
  if (!(cellSize > 0.0) || !std::isfinite(cellSize))
    fail("cell size must be a positive number of metres");
  if (minPoints < 3) fail("cells need at least 3 points for a covariance");
  if (!(eigenvalueFloor > 0.0 && eigenvalueFloor < 1.0))
    fail("the eigenvalue floor must be in (0, 1)");
  if (!(roughness > 0.0)) fail("the roughness threshold must be > 0");
  if (!(octreeRootSize >= cellSize)) fail("the octree's root cells must be at least the cell size");
  if (octreeMaxPoints < 1) fail("the octree's split size must be >= 1");
}

std::optional<NdtCell> makeNdtCell(const Moments& moments, const Eigen::Vector3d& reference,
                                   const NdtOptions& options) {
  if (moments.n < options.minPoints) {
    return std::nullopt;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(moments.covariance());
  const Eigen::Vector3d ascending = solver.eigenvalues().cwiseMax(0.0);
  const double largest = ascending[2];
  if (!(largest > 0.0)) {
    return std::nullopt;  // every point the same: no shape to model
  }
  NdtCell cell;
  cell.points = static_cast<std::uint32_t>(moments.n);
  cell.mean = reference + moments.mean();
  const double floor = options.eigenvalueFloor * largest;
  for (int i = 0; i < 3; ++i) {
    cell.eigenvalues[i] = std::max(ascending[2 - i], floor);
    cell.axes.col(i) = solver.eigenvectors().col(2 - i);
  }
  const Eigen::Matrix3d& v = cell.axes;
  cell.inverse = v * cell.eigenvalues.cwiseInverse().asDiagonal() * v.transpose();
  cell.cellClass =
      orientationClass(ascending[0] / ascending.sum(), std::fabs(v(2, 2)), options.roughness);
  return cell;
}

NdtCellClass orientationClass(double smallestShare, double normalZ, double roughness) noexcept {
  if (smallestShare > roughness) {
    return NdtCellClass::Rough;
  }
  if (normalZ > 0.826) {  // within ~34 degrees of vertical normal: floor, road
    return NdtCellClass::Horizontal;
  }
  if (normalZ < 0.174) {  // within ~10 degrees of horizontal normal: wall
    return NdtCellClass::Vertical;
  }
  return NdtCellClass::Inclined;
}

}  // namespace lidarscope::core
