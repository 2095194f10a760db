#pragma once
// The Objects dock: Find objects (poles, trunks, branches, wires, facades from the classes, with
// the rules' two thresholds users tune first), the objects in a sortable table (kind, size, what
// was measured of each; selecting a row frames and highlights it), and the obstacle map: shown or
// not, for a vehicle's height and clearance and a cell size, with its cells counted by state.

#include <QWidget>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/objects/Objects.h"
#include "core/objects/ObstacleMap.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace lidarscope::ui {

class ObjectsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ObjectsPanel(QWidget* parent = nullptr);

  /// The rules with the panel's fewest points and wire height (the others their defaults).
  core::ObjectRules rules() const;
  core::VehicleOptions vehicle() const;
  bool mapShown() const;
  void setMapShown(bool shown);

  /// Lists `objects` (none: empty table, `note` saying why).
  void showObjects(const std::vector<core::MeasuredObject>& objects);
  void clearObjects(const QString& note);
  /// The map's cells by state under its controls (null: no map).
  void showMapCounts(const core::ObstacleMap* map);
  /// Selects object `id`'s row (nullopt: none) without emitting objectSelected.
  void selectObject(std::optional<std::uint32_t> id);
  std::optional<std::uint32_t> selectedObject() const;

  QTableWidget& table() { return *m_table; }
  QPushButton& findButton() { return *m_find; }
  QDoubleSpinBox& vehicleHeight() { return *m_vehicleHeight; }
  QString summaryText() const;
  QString mapText() const;

 signals:
  void findRequested();
  /// A row was selected by the user (nullopt: the selection was cleared).
  void objectSelected(std::optional<std::uint32_t> id);
  /// Show the map toggled, or a vehicle value edited while it is shown.
  void mapRequested();
  void exportObjectsRequested();
  void exportMapRequested();

 private:
  QPushButton* m_find;
  QSpinBox* m_minPoints;
  QDoubleSpinBox* m_wireHeight;
  QLabel* m_summary;
  QTableWidget* m_table;
  QPushButton* m_exportObjects;
  QCheckBox* m_showMap;
  QDoubleSpinBox* m_vehicleHeight;
  QDoubleSpinBox* m_clearance;
  QDoubleSpinBox* m_cell;
  QLabel* m_mapCounts;
  QPushButton* m_exportMap;
  bool m_selecting = false;  ///< selectObject's own change, not the user's
};

}  // namespace lidarscope::ui
