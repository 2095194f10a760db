#include "ui/render/ObjectLayer.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>
#include <cmath>

namespace lidarscope::ui {

namespace {
constexpr int kCircleSides = 24;
constexpr int kGeneratrices = 8;  ///< a cylinder's lines along its axis
const Rgb kHighlight = {255, 220, 50};

/// Empty points, lines and colours for `data`.
void resetLines(vtkPolyData* data) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetCellData()->SetScalars(colours);
}

/// One polyline through `path` (closed: back to its first point), coloured `colour`.
void addPolyline(vtkPolyData* data, const std::vector<Eigen::Vector3d>& path, bool closed,
                 const Rgb& colour) {
  vtkPoints* points = data->GetPoints();
  const vtkIdType first = points->GetNumberOfPoints();
  for (const Eigen::Vector3d& p : path) {
    points->InsertNextPoint(p.x(), p.y(), p.z());
  }
  const auto count = static_cast<vtkIdType>(path.size());
  data->GetLines()->InsertNextCell(static_cast<int>(path.size()) + (closed ? 1 : 0));
  for (vtkIdType i = 0; i < count; ++i) {
    data->GetLines()->InsertCellPoint(first + i);
  }
  if (closed) {
    data->GetLines()->InsertCellPoint(first);
  }
  auto* colours = vtkUnsignedCharArray::SafeDownCast(data->GetCellData()->GetScalars());
  colours->InsertNextTypedTuple(colour.data());
}

void configure(vtkActor* actor, vtkPolyData* data, float lineWidth) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUseCellData();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(lineWidth);
  actor->GetProperty()->LightingOff();
  actor->SetVisibility(false);
}
}  // namespace

Rgb objectKindColour(core::ObjectKind kind) {
  switch (kind) {
    case core::ObjectKind::Pole:
      return {40, 120, 255};
    case core::ObjectKind::Trunk:
      return {150, 90, 40};
    case core::ObjectKind::Branch:
      return {255, 150, 30};
    case core::ObjectKind::Wire:
      return {240, 60, 220};
    case core::ObjectKind::Facade:
      return {120, 200, 255};
    case core::ObjectKind::None:
      break;
  }
  return {150, 150, 150};
}

ObjectLayer::ObjectLayer() {
  resetLines(m_models);
  resetLines(m_highlight);
  configure(m_modelActor, m_models, 2.0F);
  configure(m_highlightActor, m_highlight, 4.0F);
}

ObjectLayer::~ObjectLayer() = default;

void ObjectLayer::addTo(vtkRenderer* renderer) {
  renderer->AddActor(m_modelActor);
  renderer->AddActor(m_highlightActor);
}

void ObjectLayer::appendModel(const core::MeasuredObject& object, const Rgb& colour,
                              vtkPolyData* data) {
  if (object.curve.size() >= 2) {  // a wire, or a span that failed a wire's rules
    addPolyline(data, object.curve, false, colour);
    return;
  }
  if (object.kind == core::ObjectKind::Facade) {
    const auto [a, b] = core::facadeFootprint(object);
    const auto at = [](Eigen::Vector3d p, double z) {
      p.z() = z;
      return p;
    };
    const double low = object.min.z();
    const double high = object.max.z();
    addPolyline(data, {at(a, low), at(b, low), at(b, high), at(a, high)}, true, colour);
    return;
  }
  if (!core::measuredByCylinder(object.kind)) {
    return;
  }
  const Eigen::Vector3d axis = object.axisTop - object.base;
  const double radius = std::isfinite(object.diameter) ? 0.5 * object.diameter : 0.0;
  if (!(axis.norm() > 0.0)) {
    return;
  }
  if (!(radius > 0.0)) {
    addPolyline(data, {object.base, object.axisTop}, false, colour);
    return;
  }
  // Rings at the foot, the middle and the top, and lines along the axis between them.
  const Eigen::Vector3d along = axis.normalized();
  const Eigen::Vector3d u = along.unitOrthogonal();
  const Eigen::Vector3d v = along.cross(u);
  const auto rim = [&](double angle) {
    return radius * (std::cos(angle) * u + std::sin(angle) * v);
  };
  for (const double t : {0.0, 0.5, 1.0}) {
    std::vector<Eigen::Vector3d> ring;
    for (int side = 0; side < kCircleSides; ++side) {
      ring.push_back(object.base + t * axis + rim(2.0 * M_PI * side / kCircleSides));
    }
    addPolyline(data, ring, true, colour);
  }
  for (int line = 0; line < kGeneratrices; ++line) {
    const Eigen::Vector3d offset = rim(2.0 * M_PI * line / kGeneratrices);
    addPolyline(data, {object.base + offset, object.axisTop + offset}, false, colour);
  }
}

void ObjectLayer::set(const std::vector<core::MeasuredObject>& objects) {
  m_objects = objects;
  m_cylinders = m_curves = m_outlines = 0;
  resetLines(m_models);
  for (const core::MeasuredObject& object : m_objects) {
    const vtkIdType before = m_models->GetNumberOfLines();
    appendModel(object, objectKindColour(object.kind), m_models);
    if (m_models->GetNumberOfLines() == before) {
      continue;
    }
    if (object.curve.size() >= 2) {
      ++m_curves;
    } else if (object.kind == core::ObjectKind::Facade) {
      ++m_outlines;
    } else {
      ++m_cylinders;
    }
  }
  m_models->Modified();
  m_modelActor->SetVisibility(m_visible && !m_objects.empty());
  highlight(m_highlighted);
}

void ObjectLayer::highlight(std::optional<std::uint32_t> id) {
  m_highlighted.reset();
  resetLines(m_highlight);
  for (const core::MeasuredObject& object : m_objects) {
    if (id && object.id == *id) {
      m_highlighted = id;
      appendModel(object, kHighlight, m_highlight);
    }
  }
  m_highlight->Modified();
  m_highlightActor->SetVisibility(m_visible && m_highlighted.has_value());
}

void ObjectLayer::setVisible(bool visible) {
  m_visible = visible;
  m_modelActor->SetVisibility(m_visible && !m_objects.empty());
  m_highlightActor->SetVisibility(m_visible && m_highlighted.has_value());
}

std::size_t ObjectLayer::highlightCellCount() const {
  return static_cast<std::size_t>(m_highlight->GetNumberOfLines());
}

}  // namespace lidarscope::ui
