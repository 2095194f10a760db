#pragma once
// The VTK side of a cloud view: points (coloured by PointColors), the legend, point size, eye-dome
// lighting, camera presets and the inspector's support box. The interactive view and the offscreen
// renderer share one CloudScene, so a screenshot and a test image are what the window shows.
// GUI thread only (VTK objects).

#include <Eigen/Core>
#include <optional>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "core/cloud/PointCloud.h"
#include "ui/render/EllipsoidGlyphs.h"
#include "ui/render/PointColoring.h"

class vtkActor;
class vtkCubeSource;
class vtkPolyData;
class vtkRenderer;
class vtkScalarBarActor;
class vtkUnsignedCharArray;

namespace lidarscope::ui {

enum class CameraPreset { Reset, Top, Side, Iso };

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
  /// Ellipsoids drawn with the points (NDT cells, covariances); empty hides them. Without points
  /// the camera frames them.
  void setEllipsoids(const std::vector<Ellipsoid>& ellipsoids);
  std::size_t ellipsoidCount() const { return m_ellipsoids.count(); }
  /// A wire box (local frame) such as a picked voxel's support cube; nullopt hides it.
  void setBox(const std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& box);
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
  vtkNew<vtkCubeSource> m_boxSource;
  vtkNew<vtkActor> m_boxActor;
  vtkSmartPointer<vtkUnsignedCharArray> m_colors;
  EllipsoidLayer m_ellipsoids;
  std::size_t m_points = 0;
  std::size_t m_maxDrawn = 500000;
  std::size_t m_stride = 1;
  double m_focus[6] = {-1, 1, -1, 1, -1, 1};  // the camera frames the 1..99 % percentile box
  bool m_eyeDome = false;
};

}  // namespace lidarscope::ui
