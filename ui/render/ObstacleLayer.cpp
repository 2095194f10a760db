#include "ui/render/ObstacleLayer.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

namespace lidarscope::ui {

namespace {
/// Translucent, the free cells the most: the points show through, the obstacles stand out.
std::uint8_t alphaOf(core::CellState state) { return state == core::CellState::Free ? 70 : 160; }
}  // namespace

ObstacleLayer::ObstacleLayer() {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(m_squares);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUseCellData();
  m_actor->SetMapper(mapper);
  m_actor->GetProperty()->LightingOff();
  m_actor->SetVisibility(false);
}

ObstacleLayer::~ObstacleLayer() = default;

void ObstacleLayer::addTo(vtkRenderer* renderer) { renderer->AddActor(m_actor); }

void ObstacleLayer::set(const core::ObstacleMap& map) {
  const std::vector<std::array<std::uint8_t, 3>> colours = core::obstacleCellColours(map);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> squares;
  vtkNew<vtkUnsignedCharArray> squareColours;
  squareColours->SetNumberOfComponents(4);
  m_squareOfCell.assign(map.state.size(), -1);
  m_cells = 0;
  const double size = map.cellSize;
  for (int row = 0; row < map.rows; ++row) {
    for (int column = 0; column < map.columns; ++column) {
      const std::size_t cell = map.cell(column, row);
      if (map.state[cell] == core::CellState::Unknown || std::isnan(map.ground[cell])) {
        continue;
      }
      const double x = map.origin.x() + column * size;
      const double y = map.origin.y() + row * size;
      const double z = map.ground[cell];
      const vtkIdType first = points->GetNumberOfPoints();
      points->InsertNextPoint(x, y, z);
      points->InsertNextPoint(x + size, y, z);
      points->InsertNextPoint(x + size, y + size, z);
      points->InsertNextPoint(x, y + size, z);
      const vtkIdType corners[4] = {first, first + 1, first + 2, first + 3};
      squares->InsertNextCell(4, corners);
      const std::array<std::uint8_t, 4> rgba = {colours[cell][0], colours[cell][1],
                                                colours[cell][2], alphaOf(map.state[cell])};
      squareColours->InsertNextTypedTuple(rgba.data());
      m_squareOfCell[cell] = static_cast<std::int64_t>(m_cells++);
    }
  }
  m_squares->SetPoints(points);
  m_squares->SetPolys(squares);
  m_squares->GetCellData()->SetScalars(squareColours);
  m_squares->Modified();
  m_actor->SetVisibility(m_cells > 0);
}

void ObstacleLayer::clear() { set(core::ObstacleMap{}); }

std::optional<std::array<std::uint8_t, 3>> ObstacleLayer::drawnColour(std::size_t cell) const {
  if (cell >= m_squareOfCell.size() || m_squareOfCell[cell] < 0) {
    return std::nullopt;
  }
  auto* colours = vtkUnsignedCharArray::SafeDownCast(m_squares->GetCellData()->GetScalars());
  std::array<std::uint8_t, 4> rgba{};
  colours->GetTypedTuple(m_squareOfCell[cell], rgba.data());
  return std::array<std::uint8_t, 3>{rgba[0], rgba[1], rgba[2]};
}

}  // namespace lidarscope::ui
