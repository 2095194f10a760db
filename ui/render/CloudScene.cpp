#include "ui/render/CloudScene.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkEDLShading.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLineSource.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLRenderer.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <vector>

#include "core/index/DetailSelection.h"
#include "ui/render/LegendBar.h"

namespace lidarscope::ui {

const char* detailModeName(DetailMode mode) {
  switch (mode) {
    case DetailMode::All:
      return "all";
    case DetailMode::EveryNth:
      return "every-nth";
    case DetailMode::Hierarchy:
      return "hierarchy";
  }
  return "all";
}

CloudScene::CloudScene() {
  m_renderer->SetBackground(0.11, 0.12, 0.14);
  // A near plane at 1/5000 of the far one: zoomed in on a pole of a kilometre-wide cloud, the
  // pole is in front of it (VTK's 1/100 before the window knows its depth bits would cut it).
  m_renderer->SetNearClippingPlaneTolerance(0.0002);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(m_polyData);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUsePointData();
  m_actor->SetMapper(mapper);
  m_actor->GetProperty()->SetPointSize(2.0F);
  m_renderer->AddActor(m_actor);

  m_legend->SetNumberOfLabels(5);
  m_legend->SetPosition(kLegendHome[0], kLegendHome[1]);
  m_legend->SetPosition2(0.11, 0.8);
  m_legend->SetVisibility(false);
  m_overlay->SetLayer(2);
  m_overlay->InteractiveOff();
  // Eye-dome lighting's last step leaves blending off; the legends' text and its shadow are
  // blended, or their edges come out as solid dark outlines.
  vtkNew<vtkCallbackCommand> blend;
  blend->SetCallback([](vtkObject* caller, unsigned long, void*, void*) {
    auto* window =
        vtkOpenGLRenderWindow::SafeDownCast(static_cast<vtkRenderer*>(caller)->GetRenderWindow());
    if (window != nullptr) {
      vtkOpenGLState* state = window->GetState();
      state->vtkglEnable(GL_BLEND);
      state->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                    GL_ONE_MINUS_SRC_ALPHA);
    }
  });
  m_overlay->AddObserver(vtkCommand::StartEvent, blend);
  m_overlay->AddActor2D(m_legend);
  // The ellipsoids' colours are explained on the left, the points' on the right.
  m_ellipsoidLegend->SetNumberOfLabels(5);
  m_ellipsoidLegend->SetPosition(0.01, 0.1);
  m_ellipsoidLegend->SetPosition2(0.11, 0.8);
  // Category names are drawn opposite the tick labels: put them right of the bar, inside the view.
  m_ellipsoidLegend->SetTextPositionToPrecedeScalarBar();
  m_ellipsoidLegend->SetVisibility(false);
  m_overlay->AddActor2D(m_ellipsoidLegend);
  setLegendScale(1.0);

  vtkNew<vtkPolyDataMapper> boxMapper;
  boxMapper->SetInputConnection(m_boxSource->GetOutputPort());
  m_boxActor->SetMapper(boxMapper);
  m_boxActor->GetProperty()->SetRepresentationToWireframe();
  m_boxActor->GetProperty()->SetColor(1.0, 0.85, 0.2);
  m_boxActor->GetProperty()->SetLineWidth(2.0F);
  m_boxActor->GetProperty()->LightingOff();
  m_boxActor->SetVisibility(false);
  m_renderer->AddActor(m_boxActor);
  m_renderer->AddActor(m_ellipsoids.actor());
  m_objects.addTo(m_renderer);
  // The obstacle map on a layer of its own above the points, seen through the same camera: the
  // cells it marks are those with something standing in them, which would hide a square drawn
  // at the ground. The legends stay above it.
  m_mapLayer->SetLayer(1);
  m_mapLayer->InteractiveOff();
  m_mapLayer->SetActiveCamera(m_renderer->GetActiveCamera());
  m_obstacles.addTo(m_mapLayer);

  m_sphereSource->SetThetaResolution(24);
  m_sphereSource->SetPhiResolution(12);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(m_sphereSource->GetOutputPort());
  m_sphereActor->SetMapper(sphereMapper);
  m_sphereActor->GetProperty()->SetRepresentationToWireframe();
  m_sphereActor->GetProperty()->SetColor(1.0, 0.85, 0.2);
  m_sphereActor->GetProperty()->LightingOff();
  m_sphereActor->SetVisibility(false);
  m_renderer->AddActor(m_sphereActor);
  vtkNew<vtkPolyDataMapper> normalMapper;
  normalMapper->SetInputConnection(m_normalSource->GetOutputPort());
  m_normalActor->SetMapper(normalMapper);
  m_normalActor->GetProperty()->SetColor(1.0, 0.3, 0.9);
  m_normalActor->GetProperty()->SetLineWidth(3.0F);
  m_normalActor->GetProperty()->LightingOff();
  m_normalActor->SetVisibility(false);
  m_renderer->AddActor(m_normalActor);
}

CloudScene::~CloudScene() = default;

vtkRenderer* CloudScene::renderer() const { return m_renderer; }

void CloudScene::setCloud(std::shared_ptr<const core::PointCloud> cloud,
                          std::shared_ptr<const core::PointHierarchy> hierarchy, bool keepCamera) {
  const core::PointCloud& shown = *cloud;
  setCloud(shown, std::move(hierarchy), keepCamera);
  m_cloudOwner = std::move(cloud);
}

void CloudScene::setCloud(const core::PointCloud& cloud,
                          std::shared_ptr<const core::PointHierarchy> hierarchy, bool keepCamera) {
  m_cloudOwner = nullptr;
  m_cloud = &cloud;
  m_points = cloud.size();
  m_visible = m_points;
  m_rgb.clear();
  m_mask = nullptr;
  m_hierarchy = nullptr;
  setHierarchy(std::move(hierarchy));
  // Within the budget every point; above it every n-th until a view selects through the
  // hierarchy.
  const bool withinBudget = m_budget == 0 || m_points <= m_budget;
  m_mode = withinBudget ? DetailMode::All : DetailMode::EveryNth;
  m_stride = withinBudget ? 1 : (m_points + m_budget - 1) / m_budget;
  m_polyData->Initialize();
  drawSelection();
  // Frame the bulk of the points, not a few far strays (a lidar's long-range returns).
  const float* axes[3] = {cloud.x().data(), cloud.y().data(), cloud.z().data()};
  const std::size_t sampleStride = std::max<std::size_t>(1, cloud.size() / 100000);
  for (int a = 0; a < 3; ++a) {
    std::vector<float> sample;
    for (std::size_t p = 0; p < cloud.size(); p += sampleStride) {
      sample.push_back(axes[a][p]);
    }
    if (sample.empty()) {
      continue;
    }
    const auto at = [&sample](double q) {
      const auto i = static_cast<std::size_t>(q * static_cast<double>(sample.size() - 1));
      std::nth_element(sample.begin(), sample.begin() + static_cast<std::ptrdiff_t>(i),
                       sample.end());
      return static_cast<double>(sample[i]);
    };
    m_focus[2 * a] = at(0.01);
    m_focus[2 * a + 1] = at(0.99);
  }
  if (keepCamera) {
    m_renderer->ResetCameraClippingRange();
  } else {
    setCamera(CameraPreset::Iso);
  }
}

void CloudScene::setHierarchy(std::shared_ptr<const core::PointHierarchy> hierarchy) {
  if (hierarchy && hierarchy->pointCount() == m_points) {
    m_hierarchy = std::move(hierarchy);
    m_detailView.fill(std::numeric_limits<double>::quiet_NaN());  // the next view selects
  }
}

void CloudScene::setPointBudget(std::size_t points) {
  m_budget = points;
  m_detailView.fill(std::numeric_limits<double>::quiet_NaN());
}

bool CloudScene::updateDetail(int width, int height) {
  if (m_cloud == nullptr || width <= 0 || height <= 0) {
    return false;
  }
  const bool withinBudget = m_budget == 0 || m_points <= m_budget;
  if (withinBudget || !m_hierarchy) {  // the budget changed: all points, or every n-th
    const DetailMode mode = withinBudget ? DetailMode::All : DetailMode::EveryNth;
    const std::size_t stride = withinBudget ? 1 : (m_points + m_budget - 1) / m_budget;
    if (mode == m_mode && stride == m_stride) {
      return false;
    }
    m_mode = mode;
    m_stride = stride;
    drawSelection();
    return true;
  }
  // The selection depends on the camera, the viewport, the points arrived and the budget only:
  // the clipping range VTK resets every frame is left out.
  vtkCamera* camera = m_renderer->GetActiveCamera();
  std::array<double, 16> key{};
  camera->GetPosition(key.data());
  camera->GetFocalPoint(key.data() + 3);
  camera->GetViewUp(key.data() + 6);
  key[9] = camera->GetViewAngle();
  key[10] = camera->GetParallelScale();
  key[11] = camera->GetParallelProjection();
  key[12] = width;
  key[13] = height;
  key[14] = static_cast<double>(m_visible);
  key[15] = static_cast<double>(m_budget);
  if (m_mode == DetailMode::Hierarchy && key == m_detailView) {
    return false;
  }
  // Clip against the whole cloud's depth range, not the drawn points' (VTK's own range).
  const core::HierarchyNode& root = m_hierarchy->nodes().front();
  double bounds[6];
  for (int a = 0; a < 3; ++a) {
    bounds[2 * a] = root.low[a];
    bounds[2 * a + 1] = root.low[a] + root.size;
  }
  double clipping[2];
  camera->GetClippingRange(clipping);
  m_renderer->ResetCameraClippingRange(bounds);
  vtkMatrix4x4* matrix = camera->GetCompositeProjectionTransformMatrix(
      static_cast<double>(width) / static_cast<double>(height), -1.0, 1.0);
  core::ViewFrustum view;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      view.worldToClip(r, c) = matrix->GetElement(r, c);
    }
  }
  camera->SetClippingRange(clipping);
  view.width = width;
  view.height = height;
  const core::DetailSelection selection = core::selectDetail(*m_hierarchy, view, m_budget);
  m_drawn.clear();
  m_drawn.reserve(selection.points);
  const std::vector<std::uint32_t>& order = m_hierarchy->order();
  const std::uint8_t* visible = m_mask ? m_mask->data() : nullptr;
  for (const core::LeafDraw& leaf : selection.leaves) {
    const std::uint32_t begin = m_hierarchy->nodes()[leaf.node].begin;
    for (std::uint32_t i = begin; i < begin + leaf.points; ++i) {
      if (order[i] < m_visible && (visible == nullptr || visible[order[i]] != 0)) {
        m_drawn.push_back(order[i]);
      }
    }
  }
  m_mode = DetailMode::Hierarchy;
  m_complete = selection.complete();
  drawSelection();
  m_renderer->ResetCameraClippingRange();  // to what is drawn now
  m_detailView = key;
  return true;
}

void CloudScene::setPointMask(std::shared_ptr<const std::vector<std::uint8_t>> visible) {
  if (visible && visible->size() != m_points) {
    return;  // a mask of another cloud
  }
  m_mask = std::move(visible);
  m_detailView.fill(std::numeric_limits<double>::quiet_NaN());
  if (m_mode != DetailMode::Hierarchy) {
    drawSelection();
  }  // else the next updateDetail selects among the visible points
}

std::size_t CloudScene::cloudIndex(std::size_t drawn) const {
  if (listed()) {
    return drawn < m_drawn.size() ? m_drawn[drawn] : m_points;
  }
  return drawn * m_stride;
}

void CloudScene::drawSelection() {
  const bool selected = listed();
  if (selected && m_mode != DetailMode::Hierarchy) {
    // Every (n-th) point the mask shows, of those that have arrived.
    m_drawn.clear();
    for (std::size_t p = 0; p < m_visible; p += m_stride) {
      if ((*m_mask)[p] != 0) {
        m_drawn.push_back(static_cast<std::uint32_t>(p));
      }
    }
  }
  const std::size_t count = selected ? m_drawn.size() : (m_points + m_stride - 1) / m_stride;
  m_drawnCount = count;
  if (m_mode != DetailMode::Hierarchy) {
    m_complete = m_stride == 1;
  }
  vtkNew<vtkFloatArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(static_cast<vtkIdType>(count));
  float* out = xyz->GetPointer(0);
  const core::PointCloud& cloud = *m_cloud;
  for (std::size_t d = 0; d < count; ++d) {
    const std::size_t p = selected ? m_drawn[d] : d * m_stride;
    out[3 * d] = cloud.x()[p];
    out[3 * d + 1] = cloud.y()[p];
    out[3 * d + 2] = cloud.z()[p];
  }
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  // One vertex cell per point, built directly as offsets + connectivity (fast for 10^7 points).
  m_offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  m_connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  m_offsets->SetNumberOfValues(static_cast<vtkIdType>(count + 1));
  m_connectivity->SetNumberOfValues(static_cast<vtkIdType>(count));
  vtkIdType* offsets = m_offsets->GetPointer(0);
  vtkIdType* connectivity = m_connectivity->GetPointer(0);
  for (std::size_t i = 0; i < count; ++i) {
    offsets[i] = static_cast<vtkIdType>(i);
    connectivity[i] = static_cast<vtkIdType>(i);
  }
  offsets[count] = static_cast<vtkIdType>(count);
  m_polyData->SetPoints(points);
  showVertices(selected ? count : (m_visible + m_stride - 1) / m_stride);
  m_colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  m_colors->SetNumberOfComponents(3);
  m_colors->SetName("colors");
  m_colors->SetNumberOfTuples(static_cast<vtkIdType>(count));
  m_polyData->GetPointData()->SetScalars(m_colors);
  uploadColors();
}

void CloudScene::uploadColors() {
  if (!m_colors) {
    return;
  }
  std::uint8_t* drawn = m_colors->GetPointer(0);
  const auto count = static_cast<std::size_t>(m_colors->GetNumberOfTuples());
  if (m_rgb.size() != 3 * m_points) {
    std::fill_n(drawn, 3 * count, std::uint8_t{200});
  } else {
    const bool selected = listed();
    for (std::size_t d = 0; d < count; ++d) {
      const std::size_t p = selected ? m_drawn[d] : d * m_stride;
      std::copy_n(m_rgb.begin() + static_cast<std::ptrdiff_t>(3 * p), 3, drawn + 3 * d);
    }
  }
  m_colors->Modified();
  m_polyData->Modified();
}

void CloudScene::showVertices(std::size_t drawn) {
  // Views of the first `drawn` vertices (save = 1: the full arrays keep ownership).
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetArray(m_offsets->GetPointer(0), static_cast<vtkIdType>(drawn) + 1, 1);
  connectivity->SetArray(m_connectivity->GetPointer(0), static_cast<vtkIdType>(drawn), 1);
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  m_polyData->SetVerts(verts);
  m_polyData->Modified();
}

namespace {
// What a hidden category's swatch is drawn in: its colour, dimmed to a fifth.
Rgb dimmed(const Rgb& color) {
  return {static_cast<std::uint8_t>(color[0] / 5), static_cast<std::uint8_t>(color[1] / 5),
          static_cast<std::uint8_t>(color[2] / 5)};
}

// A share as a percentage: one decimal from 1 % up, two significant digits below (a few far
// returns read "0.031 %", not "0.0 %").
std::string percent(double fraction) {
  char text[32];
  const double value = 100.0 * fraction;
  std::snprintf(text, sizeof text, value >= 1.0 ? "%.1f %%" : "%.2g %%", value);
  return text;
}

// A scalar bar explaining `legend`: categories as annotated swatches (the `hidden` ones dimmed),
// or the colour map's range with a swatch at each end that clips values, saying how many.
void showLegend(vtkScalarBarActor* bar, const ColorLegend& legend,
                const std::vector<bool>& hidden = {}) {
  vtkNew<vtkLookupTable> table;
  bar->SetDrawBelowRangeSwatch(false);
  bar->SetDrawAboveRangeSwatch(false);
  if (legend.categorical) {
    table->IndexedLookupOn();
    table->SetNumberOfTableValues(static_cast<vtkIdType>(legend.categories.size()));
    for (std::size_t i = 0; i < legend.categories.size(); ++i) {
      const bool isHidden = i < hidden.size() && hidden[i];
      const Rgb c = isHidden ? dimmed(legend.categories[i].second) : legend.categories[i].second;
      table->SetTableValue(static_cast<vtkIdType>(i), c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
      table->SetAnnotation(vtkVariant(static_cast<int>(i)),
                           legend.categories[i].first + (isHidden ? " (hidden)" : ""));
    }
  } else {
    constexpr int kSteps = 64;
    table->SetNumberOfTableValues(kSteps);
    for (int i = 0; i < kSteps; ++i) {
      const Rgb c = colorMap(static_cast<double>(i) / (kSteps - 1), legend.palette);
      table->SetTableValue(i, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
    }
    table->SetRange(legend.min, legend.max);
    // Clipped values are drawn in the ends' colours: the swatches say so and how many.
    const Rgb low = colorMap(0.0, legend.palette);
    const Rgb high = colorMap(1.0, legend.palette);
    table->SetBelowRangeColor(low[0] / 255.0, low[1] / 255.0, low[2] / 255.0, 1.0);
    table->SetAboveRangeColor(high[0] / 255.0, high[1] / 255.0, high[2] / 255.0, 1.0);
    table->SetUseBelowRangeColor(legend.belowFraction > 0.0);
    table->SetUseAboveRangeColor(legend.aboveFraction > 0.0);
    bar->SetDrawBelowRangeSwatch(legend.belowFraction > 0.0);
    bar->SetDrawAboveRangeSwatch(legend.aboveFraction > 0.0);
    bar->SetBelowRangeAnnotation(("below " + percent(legend.belowFraction)).c_str());
    bar->SetAboveRangeAnnotation(("above " + percent(legend.aboveFraction)).c_str());
  }
  table->Build();
  // As tall as its entries need, so a legend of four classes covers no more of the view than
  // they take; a colour bar at two fifths of the height.
  const double height =
      legend.categorical
          ? std::clamp(0.045 * static_cast<double>(legend.categories.size()) + 0.08, 0.15, 0.8)
          : 0.4;
  bar->SetPosition2(bar->GetPosition2()[0], height);
  bar->SetLookupTable(table);
  bar->SetTitle(legend.title.c_str());
  bar->SetVisibility(true);
}
}  // namespace

void CloudScene::setColors(PointColors colors) {
  if (colors.rgb.size() != 3 * m_points) {
    return;  // colours of another cloud (a late result): ignore rather than read past the end
  }
  m_rgb = std::move(colors.rgb);
  uploadColors();
  m_legendContent = std::move(colors.legend);
  m_legendHidden.clear();
  showLegend(m_legend, m_legendContent);
  m_legend->SetVisibility(m_legendShown);
}

void CloudScene::setLegendHidden(std::vector<bool> hidden) {
  m_legendHidden = std::move(hidden);
  if (m_legend->GetLookupTable() != nullptr) {
    showLegend(m_legend, m_legendContent, m_legendHidden);
    m_legend->SetVisibility(m_legendShown);
  }
}

std::optional<std::size_t> CloudScene::legendEntryAt(int x, int y) const {
  if (!m_legend->GetVisibility() || !m_legendContent.categorical) {
    return std::nullopt;
  }
  const std::optional<int> entry = m_legend->entryAt(x, y);
  if (!entry || static_cast<std::size_t>(*entry) >= m_legendContent.categories.size()) {
    return std::nullopt;
  }
  return static_cast<std::size_t>(*entry);
}

std::optional<std::array<int, 4>> CloudScene::legendEntryBox(std::size_t entry) const {
  if (!m_legend->GetVisibility() || entry >= m_legendContent.categories.size()) {
    return std::nullopt;
  }
  return m_legend->entryBox(static_cast<int>(entry));
}

bool CloudScene::legendCovers(int x, int y) const {
  return m_legend->GetVisibility() != 0 && m_legend->covers(x, y);
}

void CloudScene::moveLegend(int dx, int dy) {
  // In the viewport it was last drawn in (the window's, or an offscreen image's).
  const int* size = m_legend->lastViewportSize();
  if (size[0] <= 0 || size[1] <= 0) {
    return;
  }
  const double* position = m_legend->GetPosition();
  setLegendPosition(position[0] + dx / static_cast<double>(size[0]),
                    position[1] + dy / static_cast<double>(size[1]));
}

void CloudScene::setLegendPosition(double x, double y) {
  const double* extent = m_legend->GetPosition2();
  // Kept inside: all of its height (the title on top) and at least half its width in view.
  m_legend->SetPosition(std::clamp(x, 0.0, 1.0 - 0.5 * extent[0]),
                        std::clamp(y, 0.0, std::max(0.0, 1.0 - extent[1])));
}

std::array<double, 2> CloudScene::legendPosition() const {
  const double* position = m_legend->GetPosition();
  return {position[0], position[1]};
}

void CloudScene::setLegendScale(double factor) {
  for (vtkScalarBarActor* bar : {static_cast<vtkScalarBarActor*>(m_legend.Get()),
                                 static_cast<vtkScalarBarActor*>(m_ellipsoidLegend.Get())}) {
    bar->SetMaximumWidthInPixels(static_cast<int>(std::lround(90 * factor)));
    bar->GetTitleTextProperty()->SetFontSize(static_cast<int>(std::lround(12 * factor)));
    bar->GetLabelTextProperty()->SetFontSize(static_cast<int>(std::lround(11 * factor)));
    // Category names and the clipping notes: as the tick labels, not VTK's larger default.
    bar->GetAnnotationTextProperty()->SetFontSize(static_cast<int>(std::lround(11 * factor)));
  }
}

void CloudScene::setPointSize(float pixels) { m_actor->GetProperty()->SetPointSize(pixels); }

float CloudScene::pointSize() const { return m_actor->GetProperty()->GetPointSize(); }

void CloudScene::setLegendVisible(bool visible) {
  m_legendShown = visible;
  m_legend->SetVisibility(visible && m_legend->GetLookupTable() != nullptr);
}

void CloudScene::setEyeDomeLighting(bool enabled) {
  if (enabled == m_eyeDome) {
    return;
  }
  m_eyeDome = enabled;
  auto* gl = vtkOpenGLRenderer::SafeDownCast(m_renderer);
  if (gl == nullptr) {
    return;
  }
  if (enabled) {
    vtkNew<vtkRenderStepsPass> basic;
    vtkNew<vtkEDLShading> edl;
    edl->SetDelegatePass(basic);
    gl->SetPass(edl);
  } else {
    gl->SetPass(nullptr);
  }
}

void CloudScene::addTo(vtkRenderWindow* window) {
  window->SetNumberOfLayers(std::max(window->GetNumberOfLayers(), 3));
  window->AddRenderer(m_renderer);
  window->AddRenderer(m_mapLayer);
  window->AddRenderer(m_overlay);
}

void CloudScene::removeFrom(vtkRenderWindow* window) {
  window->RemoveRenderer(m_overlay);
  window->RemoveRenderer(m_mapLayer);
  window->RemoveRenderer(m_renderer);
}

void CloudScene::setCamera(CameraPreset preset) {
  vtkCamera* camera = m_renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  switch (preset) {
    case CameraPreset::Top:
      camera->SetPosition(0, 0, 1);
      camera->SetViewUp(0, 1, 0);
      break;
    case CameraPreset::Side:
      camera->SetPosition(0, -1, 0);
      camera->SetViewUp(0, 0, 1);
      break;
    case CameraPreset::Iso:
    case CameraPreset::Reset:
      camera->SetPosition(-1, -1.5, 1);
      camera->SetViewUp(0, 0, 1);
      break;
  }
  m_renderer->ResetCamera(m_focus);
  m_renderer->ResetCameraClippingRange();
}

void CloudScene::zoomToFit() {
  m_renderer->ResetCamera(m_focus);
  m_renderer->ResetCameraClippingRange();
}

void CloudScene::lookAt(const Eigen::Vector3d& focus, double distance) {
  vtkCamera* camera = m_renderer->GetActiveCamera();
  double direction[3];
  camera->GetDirectionOfProjection(direction);
  camera->SetFocalPoint(focus.data());
  camera->SetPosition(focus.x() - distance * direction[0], focus.y() - distance * direction[1],
                      focus.z() - distance * direction[2]);
  m_renderer->ResetCameraClippingRange();
}

void CloudScene::setEllipsoids(const std::vector<Ellipsoid>& ellipsoids,
                               const std::optional<ColorLegend>& legend) {
  m_ellipsoids.set(ellipsoids);
  m_ellipsoidLegend->SetVisibility(false);
  if (legend && !ellipsoids.empty()) {
    showLegend(m_ellipsoidLegend, *legend);
  }
  if (m_points == 0 && !ellipsoids.empty()) {
    Eigen::Vector3d low = ellipsoids.front().centre;
    Eigen::Vector3d high = low;
    for (const Ellipsoid& e : ellipsoids) {
      low = low.cwiseMin(e.centre);
      high = high.cwiseMax(e.centre);
    }
    for (int a = 0; a < 3; ++a) {
      m_focus[2 * a] = low[a];
      m_focus[2 * a + 1] = high[a];
    }
  }
}

void CloudScene::setVisiblePoints(std::size_t points) {
  if (!m_offsets) {
    return;
  }
  m_visible = std::min(points, m_points);
  if (m_mode == DetailMode::Hierarchy) {
    return;  // the next updateDetail selects among the arrived points
  }
  if (m_mask) {
    drawSelection();
  } else {
    showVertices((m_visible + m_stride - 1) / m_stride);
  }
}

void CloudScene::setSupportSphere(const std::optional<SupportSphere>& sphere) {
  m_sphereActor->SetVisibility(sphere.has_value());
  m_normalActor->SetVisibility(sphere.has_value());
  if (!sphere) {
    return;
  }
  m_sphereSource->SetCenter(sphere->centre.data());
  m_sphereSource->SetRadius(sphere->radius);
  const Eigen::Vector3d tip = sphere->centre + sphere->radius * sphere->normal;
  m_normalSource->SetPoint1(sphere->centre.data());
  m_normalSource->SetPoint2(tip.data());
}

bool CloudScene::supportSphereVisible() const { return m_sphereActor->GetVisibility() != 0; }

void CloudScene::setBox(const std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& box) {
  if (!box) {
    m_boxActor->SetVisibility(false);
    return;
  }
  m_boxSource->SetBounds(box->first.x(), box->second.x(), box->first.y(), box->second.y(),
                         box->first.z(), box->second.z());
  m_boxActor->SetVisibility(true);
}

}  // namespace lidarscope::ui
