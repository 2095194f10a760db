#pragma once
// Ellipsoids (NDT cells, voxel covariances) drawn by one instanced glyph mapper: a low-resolution
// sphere scaled per axis and rotated by a quaternion per instance, so 100k+ stay interactive.
// VTK only, no Qt.

#include <vtkNew.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/features/EigenFeatures.h"
#include "core/ndt/NdtCell.h"
#include "ui/render/PointColoring.h"

class vtkActor;
class vtkPolyData;
class vtkSphereSource;

namespace lidarscope::ui {

struct Ellipsoid {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();    ///< local frame
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< unit columns
  Eigen::Vector3d radii = Eigen::Vector3d::Ones();     ///< along each column (m)
  std::array<std::uint8_t, 3> rgb = {200, 200, 200};
  std::uint32_t points = 0;  ///< points the covariance was estimated from
  std::uint32_t source = 0;  ///< the voxel (voxel covariances) or cell (NDT) it was built from
};

/// What an ellipsoid can be coloured by besides its orientation class.
enum class EllipsoidValue {
  OrientationClass,
  Points,
  Linearity,
  Planarity,
  Scattering,
  Verticality,
  PointColours,  ///< the mean colour of its points as they are coloured (any field); voxels only
};
std::string_view ellipsoidValueName(EllipsoidValue value) noexcept;
const std::vector<EllipsoidValue>& ellipsoidValues();
/// Parses the names above (orientation-class, points, ...). Throws ParameterError.
EllipsoidValue parseEllipsoidValue(std::string_view name);
/// The value of one ellipsoid (shape ratios from its radii, so independent of sigma).
double ellipsoidValue(const Ellipsoid& e, EllipsoidValue value) noexcept;

/// The paper's cell colours: horizontal green, vertical cyan, inclined blue, rough red.
std::array<std::uint8_t, 3> ndtClassColour(core::NdtCellClass cellClass) noexcept;

/// One ellipsoid per cell: radii sigma * sqrt(eigenvalue), coloured by class.
std::vector<Ellipsoid> ndtEllipsoids(const std::vector<core::NdtCell>& cells, double sigma = 1.0);
/// One ellipsoid per valid voxel: its support covariance (centre the support mean, axes e0,
/// e0 x e2, e2, radii sigma * sqrt(lambda)), coloured by the same orientation classes.
std::vector<Ellipsoid> featureEllipsoids(const std::vector<core::EigenFeature>& features,
                                         double sigma = 1.0, double roughness = 0.1);
/// Recolours by `value` (the colour map over the 2nd..98th percentile, or the class colours) and
/// returns the legend that explains the colours. PointColours is colourEllipsoidsByPoints'.
ColorLegend colourEllipsoids(std::vector<Ellipsoid>& ellipsoids, EllipsoidValue value);
/// Each ellipsoid the mean colour of its points: pointSource[p] is the Ellipsoid::source (voxel)
/// point p belongs to, `colours` the points' colours (the view's legend explains them).
void colourEllipsoidsByPoints(std::vector<Ellipsoid>& ellipsoids,
                              const std::vector<std::uint32_t>& pointSource,
                              const PointColors& colours);

class EllipsoidLayer {
 public:
  EllipsoidLayer();
  ~EllipsoidLayer();
  EllipsoidLayer(const EllipsoidLayer&) = delete;
  EllipsoidLayer& operator=(const EllipsoidLayer&) = delete;

  /// Replaces the ellipsoids; empty hides the layer. Level of detail: the finest sphere (100, 36
  /// or 16 triangles) whose total fits the triangle budget; beyond the coarsest, and above
  /// maxDrawn(), every n-th ellipsoid is drawn.
  void set(const std::vector<Ellipsoid>& ellipsoids);
  vtkActor* actor() const;
  std::size_t count() const noexcept { return m_count; }
  std::size_t drawnCount() const noexcept { return m_drawn; }
  void setMaxDrawn(std::size_t maxDrawn) { m_maxDrawn = maxDrawn; }
  /// Triangles drawn at most (the default keeps software OpenGL interactive); 0: no limit.
  void setTriangleBudget(std::size_t triangles) { m_triangleBudget = triangles; }
  std::size_t trianglesPerGlyph() const noexcept { return m_trianglesPerGlyph; }
  /// The semi-axes and colour of the i-th drawn ellipsoid (what the glyphs read; tests).
  Eigen::Vector3d drawnRadii(std::size_t i) const;
  std::array<std::uint8_t, 3> drawnColour(std::size_t i) const;
  std::size_t maxDrawn() const noexcept { return m_maxDrawn; }

 private:
  vtkNew<vtkSphereSource> m_sphere;
  vtkNew<vtkPolyData> m_instances;
  vtkNew<vtkActor> m_actor;
  std::size_t m_count = 0;
  std::size_t m_drawn = 0;
  std::size_t m_maxDrawn = 200000;
  std::size_t m_triangleBudget = 1500000;
  std::size_t m_trianglesPerGlyph = 0;
};

}  // namespace lidarscope::ui
