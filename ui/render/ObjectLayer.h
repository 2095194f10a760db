#pragma once
// The objects' fitted models drawn over the points (core/objects): a pole's, trunk's or branch's
// cylinder, a wire's hanging curve (and a horizontal branch's, which failed a wire's rules), a
// facade's outline, coloured by kind; the selected object's
// model drawn again in the highlight colour, thicker, above everything. VTK only, no Qt.

#include <vtkNew.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "core/objects/Objects.h"
#include "ui/render/PointColoring.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace lidarscope::ui {

/// A kind's colour, in the models and in the points coloured by object_kind: poles blue, trunks
/// brown, branches orange, wires magenta, facades light blue.
Rgb objectKindColour(core::ObjectKind kind);

class ObjectLayer {
 public:
  ObjectLayer();
  ~ObjectLayer();
  ObjectLayer(const ObjectLayer&) = delete;
  ObjectLayer& operator=(const ObjectLayer&) = delete;

  void addTo(vtkRenderer* renderer);
  /// Replaces the models (the objects are copied: the layer draws them until the next set);
  /// empty hides the layer and the highlight.
  void set(const std::vector<core::MeasuredObject>& objects);
  /// Draws object `id`'s model in the highlight colour (nullopt, or an id not set: none).
  void highlight(std::optional<std::uint32_t> id);
  std::optional<std::uint32_t> highlighted() const { return m_highlighted; }
  void setVisible(bool visible);
  bool visible() const { return m_visible; }

  /// What is drawn (tests): cylinders, curves and outlines, and the highlight's cells.
  std::size_t cylinderCount() const { return m_cylinders; }
  std::size_t curveCount() const { return m_curves; }
  std::size_t outlineCount() const { return m_outlines; }
  std::size_t highlightCellCount() const;

 private:
  /// Appends `object`'s model to `data` (its cells coloured `colour`).
  void appendModel(const core::MeasuredObject& object, const Rgb& colour, vtkPolyData* data);

  vtkNew<vtkPolyData> m_models;
  vtkNew<vtkActor> m_modelActor;
  vtkNew<vtkPolyData> m_highlight;
  vtkNew<vtkActor> m_highlightActor;
  std::vector<core::MeasuredObject> m_objects;
  std::optional<std::uint32_t> m_highlighted;
  bool m_visible = true;
  std::size_t m_cylinders = 0;
  std::size_t m_curves = 0;
  std::size_t m_outlines = 0;
};

}  // namespace lidarscope::ui
