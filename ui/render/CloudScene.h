#pragma once
// The VTK side of a cloud view: points (coloured by PointColors), the legend, point size, eye-dome
// lighting, camera presets and the inspector's support box. The interactive view and the offscreen
// renderer share one CloudScene, so a screenshot and a test image are what the window shows.
// GUI thread only (VTK objects).
//
// Level of detail: a cloud within the point budget is drawn whole. A bigger one is drawn every
// n-th point until its PointHierarchy arrives (built off the GUI thread), then by view: each
// updateDetail selects, for the camera, the points to draw (core::selectDetail) and uploads only
// those, so the GPU (or Mesa) holds at most the budget whatever the cloud's size.

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>

#include "core/cloud/PointCloud.h"
#include "core/index/PointHierarchy.h"
#include "ui/render/EllipsoidGlyphs.h"
#include "ui/render/ObjectLayer.h"
#include "ui/render/ObstacleLayer.h"
#include "ui/render/PointColoring.h"

class vtkActor;
class vtkCubeSource;
class vtkIdTypeArray;
class vtkLineSource;
class vtkSphereSource;
class vtkPolyData;
class vtkRenderer;
class vtkScalarBarActor;
namespace lidarscope::ui {
class LegendBar;
}
class vtkRenderWindow;
class vtkUnsignedCharArray;

namespace lidarscope::ui {

enum class CameraPreset { Reset, Top, Side, Iso };

/// How the drawn points are chosen: all of them, every n-th (a big cloud before its hierarchy),
/// or by the view through the hierarchy.
enum class DetailMode { All, EveryNth, Hierarchy };
/// "all", "every-nth", "hierarchy".
const char* detailModeName(DetailMode mode);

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
  /// Puts the scene in `window`: the 3-D renderer, the obstacle map's above it, and in the layer
  /// above those the legends, which eye-dome lighting (a pass of the 3-D renderer) leaves as they
  /// are. removeFrom takes them out.
  void addTo(vtkRenderWindow* window);
  void removeFrom(vtkRenderWindow* window);

  /// Replaces the points (local frame floats, no copy of the fields) and resets the camera (kept
  /// as it is with `keepCamera`: the next frame of a sequence, seen from where the last was).
  /// The scene reads the positions again whenever the level of detail changes: the cloud must
  /// stay alive, unchanged, until the next setCloud. A hierarchy of another cloud is dropped.
  void setCloud(const core::PointCloud& cloud,
                std::shared_ptr<const core::PointHierarchy> hierarchy = nullptr,
                bool keepCamera = false);
  /// The same, keeping the cloud alive for as long as it is shown (the window, whose clouds are
  /// replaced while shown).
  void setCloud(std::shared_ptr<const core::PointCloud> cloud,
                std::shared_ptr<const core::PointHierarchy> hierarchy = nullptr,
                bool keepCamera = false);
  /// The current cloud's hierarchy (ignored when it indexes another number of points); the next
  /// updateDetail draws by view.
  void setHierarchy(std::shared_ptr<const core::PointHierarchy> hierarchy);
  const std::shared_ptr<const core::PointHierarchy>& hierarchy() const { return m_hierarchy; }
  /// Selects the points to draw for the current camera and a width x height viewport, through
  /// the hierarchy; true when what is drawn changed (render again). Cheap when nothing moved.
  bool updateDetail(int width, int height);
  /// At most this many points are drawn; 0 draws all. Takes effect at the next setCloud or
  /// updateDetail.
  void setPointBudget(std::size_t points);
  std::size_t pointBudget() const { return m_budget; }
  DetailMode detailMode() const { return m_mode; }
  std::size_t drawnPointCount() const { return m_drawnCount; }
  /// Every point in view is drawn (always so without a budget or within it).
  bool detailComplete() const { return m_complete; }
  /// New colours for the current points (same count) and the legend that explains them. Kept
  /// (3 bytes a point), so that the points a new view draws get theirs.
  void setColors(PointColors colors);
  void setPointSize(float pixels);
  float pointSize() const;
  /// Shows or hides the points' legend, now and for every colouring after (View > Legend).
  void setLegendVisible(bool visible);
  bool legendVisible() const { return m_legendShown; }
  /// What the points' legend explains (the last setColors).
  const ColorLegend& legend() const { return m_legendContent; }
  /// Draws the categorical legend's entries whose `hidden` entry is true dimmed and marked
  /// "hidden" (the categories a filter hides); empty marks none.
  void setLegendHidden(std::vector<bool> hidden);
  const std::vector<bool>& legendHidden() const { return m_legendHidden; }
  /// The categorical legend's entry drawn at viewport pixel (x, y) (origin bottom left), if any.
  std::optional<std::size_t> legendEntryAt(int x, int y) const;
  /// Where the legend drew entry `entry`'s swatch (left, bottom, width, height in viewport
  /// pixels), once drawn.
  std::optional<std::array<int, 4>> legendEntryBox(std::size_t entry) const;
  /// The points' legend, as drawn last, covers viewport pixel (x, y).
  bool legendCovers(int x, int y) const;
  /// Moves the points' legend by (dx, dy) viewport pixels, kept inside the view.
  void moveLegend(int dx, int dy);
  /// Where the points' legend sits (normalised viewport coordinates of its lower left corner).
  std::array<double, 2> legendPosition() const;
  /// Puts the points' legend there (a remembered position), kept inside the view.
  void setLegendPosition(double x, double y);
  /// Where the points' legend starts: at the right edge, a tenth above the bottom.
  static constexpr std::array<double, 2> kLegendHome = {0.88, 0.1};
  /// Legend text and width in proportion: 1 on screen, the image's width over the view's in a
  /// screenshot, so that a large image's legend stays readable.
  void setLegendScale(double factor);
  /// Eye-dome lighting: depth cues for uncoloured or flat-coloured clouds.
  void setEyeDomeLighting(bool enabled);
  void setCamera(CameraPreset preset);
  /// The whole cloud in view from the direction the camera looks now (View > Zoom to fit).
  void zoomToFit();
  /// Keeps the camera's direction and points it at `focus` (local frame) from `distance` metres:
  /// a view of one place (a pole, a wire) to reproduce.
  void lookAt(const Eigen::Vector3d& focus, double distance);
  /// Ellipsoids drawn with the points (NDT cells, covariances), with the legend of their colours
  /// (drawn on the left) when given; empty hides them. Without points the camera frames them.
  void setEllipsoids(const std::vector<Ellipsoid>& ellipsoids,
                     const std::optional<ColorLegend>& legend = std::nullopt);
  std::size_t ellipsoidCount() const { return m_ellipsoids.count(); }
  /// Drawn after the level of detail (every n-th above EllipsoidLayer::maxDrawn()).
  std::size_t drawnEllipsoidCount() const { return m_ellipsoids.drawnCount(); }
  const EllipsoidLayer& ellipsoids() const { return m_ellipsoids; }
  EllipsoidLayer& ellipsoids() { return m_ellipsoids; }
  /// The objects' fitted models (cylinders, wire curves, facade outlines) and the selected one.
  ObjectLayer& objects() { return m_objects; }
  const ObjectLayer& objects() const { return m_objects; }
  /// The obstacle map's cells at the ground's height.
  ObstacleLayer& obstacles() { return m_obstacles; }
  const ObstacleLayer& obstacles() const { return m_obstacles; }
  /// A wire box (local frame) such as a picked voxel's support cube; nullopt hides it.
  void setBox(const std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& box);
  /// Draws only the first `points` points of the cloud (playback: the points that have arrived);
  /// the cloud's size draws all. No copy when every point or every n-th is drawn: the vertex list
  /// is shortened; through the hierarchy the view's selection leaves the later points out.
  void setVisiblePoints(std::size_t points);
  std::size_t visiblePoints() const { return m_visible; }
  /// Hides the points whose `visible` entry is 0 (one byte a point; null shows every point): a
  /// class filter. The level of detail then selects among the visible points only.
  void setPointMask(std::shared_ptr<const std::vector<std::uint8_t>> visible);
  bool hasPointMask() const { return m_mask != nullptr; }
  /// The picked point's support sphere (wireframe) and normal; nullopt hides them.
  void setSupportSphere(const std::optional<SupportSphere>& sphere);
  bool supportSphereVisible() const;
  std::size_t pointCount() const { return m_points; }
  /// The default budget: what software OpenGL (Mesa, no GPU) still orbits smoothly enough; a GPU
  /// takes ten times more (docs/benchmarks.md).
  static constexpr std::size_t kDefaultPointBudget = 1000000;
  /// The cloud index of a drawn point (what a picker returns): the real point, whatever is drawn.
  std::size_t cloudIndex(std::size_t drawn) const;

 private:
  vtkNew<vtkRenderer> m_renderer;
  vtkNew<vtkRenderer> m_mapLayer;  // layer 1: the obstacle map, over the points
  vtkNew<vtkRenderer> m_overlay;   // layer 2: the legends
  bool m_legendShown = true;
  vtkNew<vtkPolyData> m_polyData;
  vtkNew<vtkActor> m_actor;
  vtkNew<LegendBar> m_legend;
  ColorLegend m_legendContent;
  std::vector<bool> m_legendHidden;
  vtkNew<vtkScalarBarActor> m_ellipsoidLegend;
  vtkNew<vtkCubeSource> m_boxSource;
  vtkNew<vtkActor> m_boxActor;
  vtkNew<vtkSphereSource> m_sphereSource;
  vtkNew<vtkActor> m_sphereActor;
  vtkNew<vtkLineSource> m_normalSource;
  vtkNew<vtkActor> m_normalActor;
  /// The drawn points are listed in m_drawn (by view, or filtered by the mask).
  bool listed() const { return m_mode == DetailMode::Hierarchy || m_mask != nullptr; }
  void drawSelection();
  void uploadColors();
  void showVertices(std::size_t drawn);

  vtkSmartPointer<vtkUnsignedCharArray> m_colors;
  vtkSmartPointer<vtkIdTypeArray> m_offsets;  // of every drawn point; prefixes share them
  vtkSmartPointer<vtkIdTypeArray> m_connectivity;
  std::size_t m_visible = 0;
  EllipsoidLayer m_ellipsoids;
  ObjectLayer m_objects;
  ObstacleLayer m_obstacles;
  const core::PointCloud* m_cloud = nullptr;
  std::shared_ptr<const core::PointCloud> m_cloudOwner;  // when the caller shares ownership
  std::size_t m_points = 0;
  std::shared_ptr<const core::PointHierarchy> m_hierarchy;
  std::vector<std::uint8_t> m_rgb;  // every point's colour, 3 bytes each
  std::size_t m_budget = kDefaultPointBudget;
  DetailMode m_mode = DetailMode::All;
  std::size_t m_stride = 1;            // every n-th: the n
  std::vector<std::uint32_t> m_drawn;  // by view or through a mask: the drawn points' indices
  std::shared_ptr<const std::vector<std::uint8_t>> m_mask;
  std::size_t m_drawnCount = 0;
  bool m_complete = true;
  std::array<double, 16> m_detailView{};      // the camera and viewport of the last selection
  double m_focus[6] = {-1, 1, -1, 1, -1, 1};  // the camera frames the 1..99 % percentile box
  bool m_eyeDome = false;
};

}  // namespace lidarscope::ui
