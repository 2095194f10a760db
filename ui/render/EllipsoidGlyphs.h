#pragma once
// Ellipsoids (NDT cells, voxel covariances) drawn by one instanced glyph mapper: a low-resolution
// sphere scaled per axis and rotated by a quaternion per instance, so 100k+ stay interactive.
// VTK only, no Qt.

#include <vtkNew.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/ndt/NdtCell.h"

class vtkActor;
class vtkPolyData;

namespace lidarscope::ui {

struct Ellipsoid {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();             ///< local frame
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();           ///< unit columns
  Eigen::Vector3d radii = Eigen::Vector3d::Ones();              ///< along each column (m)
  std::array<std::uint8_t, 3> rgb = {200, 200, 200};
};

/// The paper's cell colours: horizontal green, vertical cyan, inclined blue, rough red.
std::array<std::uint8_t, 3> ndtClassColour(core::NdtCellClass cellClass) noexcept;

/// One ellipsoid per cell: radii sigma * sqrt(eigenvalue), coloured by class.
std::vector<Ellipsoid> ndtEllipsoids(const std::vector<core::NdtCell>& cells, double sigma = 1.0);

class EllipsoidLayer {
 public:
  EllipsoidLayer();
  ~EllipsoidLayer();
  EllipsoidLayer(const EllipsoidLayer&) = delete;
  EllipsoidLayer& operator=(const EllipsoidLayer&) = delete;

  /// Replaces the ellipsoids; empty hides the layer.
  void set(const std::vector<Ellipsoid>& ellipsoids);
  vtkActor* actor() const;
  std::size_t count() const noexcept { return m_count; }

 private:
  vtkNew<vtkPolyData> m_instances;
  vtkNew<vtkActor> m_actor;
  std::size_t m_count = 0;
};

}  // namespace lidarscope::ui
