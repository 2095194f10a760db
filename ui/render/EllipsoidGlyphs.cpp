#include "ui/render/EllipsoidGlyphs.h"

#include <vtkActor.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>
#include <cmath>

namespace lidarscope::ui {

std::array<std::uint8_t, 3> ndtClassColour(core::NdtCellClass cellClass) noexcept {
  switch (cellClass) {
    case core::NdtCellClass::Horizontal: return {60, 200, 60};
    case core::NdtCellClass::Vertical: return {40, 210, 220};
    case core::NdtCellClass::Inclined: return {50, 90, 230};
    case core::NdtCellClass::Rough: return {225, 50, 40};
  }
  return {200, 200, 200};
}

std::vector<Ellipsoid> ndtEllipsoids(const std::vector<core::NdtCell>& cells, double sigma) {
  std::vector<Ellipsoid> out;
  out.reserve(cells.size());
  for (const core::NdtCell& cell : cells) {
    Ellipsoid e;
    e.centre = cell.mean;
    e.axes = cell.axes;
    e.radii = sigma * cell.eigenvalues.cwiseMax(0.0).cwiseSqrt();
    e.rgb = ndtClassColour(cell.cellClass);
    out.push_back(e);
  }
  return out;
}

EllipsoidLayer::EllipsoidLayer() {
  vtkNew<vtkSphereSource> sphere;  // radius 1: the per-axis scale is the semi-axis
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(10);
  sphere->SetPhiResolution(6);
  vtkNew<vtkGlyph3DMapper> mapper;
  mapper->SetInputData(m_instances);
  mapper->SetSourceConnection(sphere->GetOutputPort());
  mapper->SetScaleArray("radii");
  mapper->SetScaleModeToScaleByVectorComponents();
  mapper->SetOrientationArray("orientation");
  mapper->SetOrientationModeToQuaternion();
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUsePointData();
  m_actor->SetMapper(mapper);
  m_actor->GetProperty()->SetInterpolationToFlat();
  m_actor->SetVisibility(false);
}

EllipsoidLayer::~EllipsoidLayer() = default;

vtkActor* EllipsoidLayer::actor() const { return m_actor; }

void EllipsoidLayer::set(const std::vector<Ellipsoid>& ellipsoids) {
  m_count = ellipsoids.size();
  const auto n = static_cast<vtkIdType>(ellipsoids.size());
  vtkNew<vtkPoints> centres;
  centres->SetDataTypeToDouble();
  centres->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> radii;
  radii->SetName("radii");
  radii->SetNumberOfComponents(3);
  radii->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> orientation;
  orientation->SetName("orientation");
  orientation->SetNumberOfComponents(4);
  orientation->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("colours");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    const Ellipsoid& e = ellipsoids[static_cast<std::size_t>(i)];
    centres->SetPoint(i, e.centre.data());
    radii->SetTuple3(i, e.radii.x(), e.radii.y(), e.radii.z());
    // A proper rotation (eigenvector matrices may be reflections): flip the third axis if needed.
    Eigen::Matrix3d rotation = e.axes;
    if (rotation.determinant() < 0.0) {
      rotation.col(2) = -rotation.col(2);
    }
    const Eigen::Quaterniond q(rotation);
    orientation->SetTuple4(i, q.w(), q.x(), q.y(), q.z());  // VTK's order: w, x, y, z
    colours->SetTypedTuple(i, e.rgb.data());
  }
  m_instances->SetPoints(centres);
  m_instances->GetPointData()->AddArray(radii);
  m_instances->GetPointData()->AddArray(orientation);
  m_instances->GetPointData()->SetScalars(colours);
  m_instances->Modified();
  m_actor->SetVisibility(n > 0);
}

}  // namespace lidarscope::ui
