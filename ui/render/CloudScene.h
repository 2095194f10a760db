#pragma once
// The VTK side of a cloud view: points (coloured by PointColors), the legend, point size, eye-dome
// lighting, camera presets and the inspector's support box. The interactive view and the offscreen
// renderer share one CloudScene, so a screenshot and a test image are what the window shows.
// GUI thread only (VTK objects).

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <optional>

#include "core/cloud/PointCloud.h"
#include "ui/render/EllipsoidGlyphs.h"
#include "ui/render/PointColoring.h"

class vtkActor;
class vtkCubeSource;
class vtkIdTypeArray;
class vtkLineSource;
class vtkSphereSource;
class vtkPolyData;
class vtkRenderer;
class vtkScalarBarActor;
class vtkUnsignedCharArray;

namespace lidarscope::ui {

enum class CameraPreset { Reset, Top, Side, Iso };

/// A picked point's support sphere and normal (local frame), as the scale selection chose them.
struct SupportSphere {
  Eigen::Vector3d centre;
  double radius = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit; drawn as a line one radius long
};

class CloudScene {
 public:
  CloudScene();
  ~CloudScene();
  CloudScene(const CloudScene&) = delete;
  CloudScene& operator=(const CloudScene&) = delete;

  vtkRenderer* renderer() const;

  /// Replaces the points (local frame floats, no copy of the fields) and resets the camera.
  void setCloud(const core::PointCloud& cloud);
  /// New colours for the current points (same count) and the legend that explains them.
  void setColors(const PointColors& colors);
  void setPointSize(float pixels);
  void setLegendVisible(bool visible);
  /// Eye-dome lighting: depth cues for uncoloured or flat-coloured clouds.
  void setEyeDomeLighting(bool enabled);
  void setCamera(CameraPreset preset);
  /// Ellipsoids drawn with the points (NDT cells, covariances), with the legend of their colours
  /// (drawn on the left) when given; empty hides them. Without points the camera frames them.
  void setEllipsoids(const std::vector<Ellipsoid>& ellipsoids,
                     const std::optional<ColorLegend>& legend = std::nullopt);
  std::size_t ellipsoidCount() const { return m_ellipsoids.count(); }
  /// Drawn after the level of detail (every n-th above EllipsoidLayer::maxDrawn()).
  std::size_t drawnEllipsoidCount() const { return m_ellipsoids.drawnCount(); }
  const EllipsoidLayer& ellipsoids() const { return m_ellipsoids; }
  EllipsoidLayer& ellipsoids() { return m_ellipsoids; }
  /// A wire box (local frame) such as a picked voxel's support cube; nullopt hides it.
  void setBox(const std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& box);
  /// Draws only the first `points` points of the cloud (playback: the points that have arrived);
  /// the cloud's size draws all. No copy: the vertex list is shortened.
  void setVisiblePoints(std::size_t points);
  std::size_t visiblePoints() const { return m_visible; }
  /// The picked point's support sphere (wireframe) and normal; nullopt hides them.
  void setSupportSphere(const std::optional<SupportSphere>& sphere);
  bool supportSphereVisible() const;
  std::size_t pointCount() const { return m_points; }
  /// Level of detail: at most this many points are drawn (every stride-th); default 500,000, so
  /// that software OpenGL redraws stay interactive. 0 draws all.
  void setMaxDrawnPoints(std::size_t maxPoints) { m_maxDrawn = maxPoints; }
  std::size_t drawnStride() const { return m_stride; }
  /// The cloud index of a drawn point (what a picker returns).
  std::size_t cloudIndex(std::size_t drawn) const { return drawn * m_stride; }

 private:
  vtkNew<vtkRenderer> m_renderer;
  vtkNew<vtkPolyData> m_polyData;
  vtkNew<vtkActor> m_actor;
  vtkNew<vtkScalarBarActor> m_legend;
  vtkNew<vtkScalarBarActor> m_ellipsoidLegend;
  vtkNew<vtkCubeSource> m_boxSource;
  vtkNew<vtkActor> m_boxActor;
  vtkNew<vtkSphereSource> m_sphereSource;
  vtkNew<vtkActor> m_sphereActor;
  vtkNew<vtkLineSource> m_normalSource;
  vtkNew<vtkActor> m_normalActor;
  vtkSmartPointer<vtkUnsignedCharArray> m_colors;
  vtkSmartPointer<vtkIdTypeArray> m_offsets;  // of every drawn point; prefixes share them
  vtkSmartPointer<vtkIdTypeArray> m_connectivity;
  std::size_t m_visible = 0;
  EllipsoidLayer m_ellipsoids;
  std::size_t m_points = 0;
  std::size_t m_maxDrawn = 500000;
  std::size_t m_stride = 1;
  double m_focus[6] = {-1, 1, -1, 1, -1, 1};  // the camera frames the 1..99 % percentile box
  bool m_eyeDome = false;
};

}  // namespace lidarscope::ui
