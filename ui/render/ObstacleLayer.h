#pragma once
// The obstacle map (core/objects/ObstacleMap) as a layer over the cloud: one translucent square a
// known cell, at the ground's height, in the map's own colours (the PNG's: free grey by height,
// vegetation green, obstacles red; the free cells the fainter); unknown cells are not drawn.
// The scene draws it over everything (CloudScene's upper layer). VTK only, no Qt.

#include <vtkNew.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/objects/ObstacleMap.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace lidarscope::ui {

class ObstacleLayer {
 public:
  ObstacleLayer();
  ~ObstacleLayer();
  ObstacleLayer(const ObstacleLayer&) = delete;
  ObstacleLayer& operator=(const ObstacleLayer&) = delete;

  void addTo(vtkRenderer* renderer);
  /// Replaces the drawn map; an empty map hides the layer.
  void set(const core::ObstacleMap& map);
  void clear();
  /// The squares drawn (the map's known cells).
  std::size_t cellCount() const { return m_cells; }
  /// The colour the square of the map's cell `cell` is drawn in (tests); nullopt when not drawn.
  std::optional<std::array<std::uint8_t, 3>> drawnColour(std::size_t cell) const;

 private:
  vtkNew<vtkPolyData> m_squares;
  vtkNew<vtkActor> m_actor;
  std::vector<std::int64_t> m_squareOfCell;  ///< per map cell: its square, -1 when not drawn
  std::size_t m_cells = 0;
};

}  // namespace lidarscope::ui
