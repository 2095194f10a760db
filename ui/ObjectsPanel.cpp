#include "ui/ObjectsPanel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPixmap>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <map>

#include "ui/render/ObjectLayer.h"

namespace lidarscope::ui {

namespace {
enum Column {
  kId,
  kKind,
  kPoints,
  kHeight,
  kDiameter,
  kLean,
  kSpan,
  kSag,
  kClearance,
  kWidth,
  kFit,
  kColumns
};

QDoubleSpinBox* metres(double low, double high, double step, double value, const QString& tip) {
  auto* spin = new QDoubleSpinBox;
  spin->setRange(low, high);
  spin->setSingleStep(step);
  spin->setDecimals(2);
  spin->setValue(value);
  spin->setSuffix(QStringLiteral(" m"));
  spin->setToolTip(tip);
  spin->setKeyboardTracking(false);  // a typed value applies once, not digit by digit
  return spin;
}

/// A number cell that sorts by value; empty where the measurement does not apply.
QTableWidgetItem* numberItem(double value, int decimals) {
  auto* item = new QTableWidgetItem;
  if (std::isfinite(value)) {
    item->setData(Qt::DisplayRole,
                  std::round(value * std::pow(10.0, decimals)) / std::pow(10.0, decimals));
  }
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

QString text(std::string_view name) {
  return QString::fromUtf8(name.data(), static_cast<int>(name.size()));
}

QString swatch(const std::array<std::uint8_t, 3>& rgb) {
  return QStringLiteral("<span style=\"color:#%1%2%3\">&#9632;</span>")
      .arg(rgb[0], 2, 16, QChar('0'))
      .arg(rgb[1], 2, 16, QChar('0'))
      .arg(rgb[2], 2, 16, QChar('0'));
}
}  // namespace

ObjectsPanel::ObjectsPanel(QWidget* parent) : QWidget(parent) {
  // The table on the left, as wide as the dock below the view; its controls and the map's in
  // two columns on the right, short enough for the dock's height.
  auto* columns = new QHBoxLayout(this);
  auto* listing = new QVBoxLayout;
  auto* layout = new QVBoxLayout;
  columns->addLayout(listing, 1);
  columns->addLayout(layout);
  const core::ObjectRules defaults;
  auto* findRow = new QHBoxLayout;
  m_find = new QPushButton(tr("Find objects"));
  m_find->setObjectName("findObjects");
  m_find->setToolTip(
      tr("Poles, trunks, branches, wires and facades from the computed classes, each measured "
         "by a fitted model (docs/algorithms.md, \"Objects\")"));
  findRow->addWidget(m_find, 1);
  layout->addLayout(findRow);
  auto* rules = new QFormLayout;
  m_minPoints = new QSpinBox;
  m_minPoints->setRange(3, 1000000);
  m_minPoints->setValue(static_cast<int>(defaults.minPoints));
  m_minPoints->setToolTip(tr("Components with fewer points are no object"));
  rules->addRow(tr("Fewest points"), m_minPoints);
  m_wireHeight = metres(0.0, 50.0, 0.5, defaults.minWireHeight,
                        tr("A wire's lowest point is at least this high above the ground"));
  rules->addRow(tr("Wire height"), m_wireHeight);
  layout->addLayout(rules);
  m_summary = new QLabel;
  m_summary->setWordWrap(true);
  listing->addWidget(m_summary);

  m_table = new QTableWidget(0, kColumns);
  m_table->setObjectName("objectsTable");
  m_table->setHorizontalHeaderLabels({tr("Id"), tr("Kind"), tr("Points"), tr("Height"),
                                      tr("Diameter"), tr("Lean °"), tr("Span"), tr("Sag"),
                                      tr("Clearance"), tr("Width"), tr("Fit rms")});
  m_table->horizontalHeaderItem(kHeight)->setToolTip(
      tr("Top above the ground (m); a facade's height"));
  m_table->horizontalHeaderItem(kClearance)
      ->setToolTip(tr("A wire's lowest point above the ground below it (m)"));
  m_table->horizontalHeaderItem(kFit)->setToolTip(tr("RMS distance to the fitted model (m)"));
  m_table->verticalHeader()->hide();
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::SingleSelection);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->setSortingEnabled(true);
  m_table->sortByColumn(kId, Qt::AscendingOrder);
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->setMinimumHeight(m_table->fontMetrics().height() * 6);
  listing->addWidget(m_table, 1);
  m_exportObjects = new QPushButton(tr("Export objects..."));
  m_exportObjects->setToolTip(tr("The table as CSV, or GeoJSON (.geojson) for GIS tools"));
  m_exportObjects->setEnabled(false);
  layout->addWidget(m_exportObjects);
  layout->addStretch(1);

  auto* mapBox = new QGroupBox(tr("Obstacle map"));
  auto* map = new QFormLayout(mapBox);
  m_showMap = new QCheckBox(tr("Show over the cloud"));
  m_showMap->setObjectName("showObstacleMap");
  map->addRow(m_showMap);
  const core::VehicleOptions vehicle;
  m_vehicleHeight = metres(0.3, 20.0, 0.1, vehicle.height, tr("The height the vehicle needs free"));
  m_clearance = metres(0.0, 2.0, 0.05, vehicle.clearance,
                       tr("What the vehicle drives over: a curb, a branch on the road"));
  m_cell = metres(0.1, 5.0, 0.1, vehicle.cellSize, tr("The map's cell size"));
  map->addRow(tr("Vehicle height"), m_vehicleHeight);
  map->addRow(tr("Clearance"), m_clearance);
  map->addRow(tr("Cell"), m_cell);
  m_mapCounts = new QLabel;
  m_mapCounts->setWordWrap(true);
  map->addRow(m_mapCounts);
  m_exportMap = new QPushButton(tr("Export map..."));
  m_exportMap->setToolTip(
      tr("PNG (a pixel a cell), ESRI ASCII grids (.asc: the ground and the states), OctoMap "
         "(.bt: the occupied voxels) or the occupied voxels with their classes (.las, .ply)"));
  m_exportMap->setEnabled(false);
  map->addRow(m_exportMap);
  auto* mapColumn = new QVBoxLayout;
  mapColumn->addWidget(mapBox);
  mapColumn->addStretch(1);
  columns->addLayout(mapColumn);
  showMapCounts(nullptr);
  clearObjects(tr("Compute the classes, then Find objects."));

  connect(m_find, &QPushButton::clicked, this, &ObjectsPanel::findRequested);
  connect(m_exportObjects, &QPushButton::clicked, this, &ObjectsPanel::exportObjectsRequested);
  connect(m_exportMap, &QPushButton::clicked, this, &ObjectsPanel::exportMapRequested);
  connect(m_showMap, &QCheckBox::toggled, this, &ObjectsPanel::mapRequested);
  // The clearance stays below the vehicle's height (VehicleOptions::validate).
  connect(m_vehicleHeight, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double height) { m_clearance->setMaximum(std::min(2.0, height - 0.05)); });
  for (QDoubleSpinBox* spin : {m_vehicleHeight, m_clearance, m_cell}) {
    connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this]() {
      if (mapShown()) {
        emit mapRequested();
      }
    });
  }
  connect(m_table, &QTableWidget::itemSelectionChanged, this, [this]() {
    if (!m_selecting) {
      emit objectSelected(selectedObject());
    }
  });
}

core::ObjectRules ObjectsPanel::rules() const {
  core::ObjectRules rules;
  rules.minPoints = static_cast<std::size_t>(m_minPoints->value());
  rules.minWireHeight = m_wireHeight->value();
  return rules;
}

core::VehicleOptions ObjectsPanel::vehicle() const {
  core::VehicleOptions vehicle;
  vehicle.height = m_vehicleHeight->value();
  vehicle.clearance = m_clearance->value();
  vehicle.cellSize = m_cell->value();
  return vehicle;
}

bool ObjectsPanel::mapShown() const { return m_showMap->isChecked(); }

void ObjectsPanel::setMapShown(bool shown) { m_showMap->setChecked(shown); }

void ObjectsPanel::showObjects(const std::vector<core::MeasuredObject>& objects) {
  m_selecting = true;
  m_table->setSortingEnabled(false);  // rows filled in order, sorted once after
  m_table->clearContents();
  m_table->setRowCount(static_cast<int>(objects.size()));
  std::map<core::ObjectKind, int> kinds;
  int row = 0;
  for (const core::MeasuredObject& object : objects) {
    ++kinds[object.kind];
    auto* id = new QTableWidgetItem;
    id->setData(Qt::DisplayRole, static_cast<qulonglong>(object.id));
    m_table->setItem(row, kId, id);
    auto* kind = new QTableWidgetItem(text(core::objectKindName(object.kind)));
    const Rgb colour = objectKindColour(object.kind);
    QPixmap square(10, 10);
    square.fill(QColor(colour[0], colour[1], colour[2]));
    kind->setIcon(QIcon(square));
    m_table->setItem(row, kKind, kind);
    auto* points = new QTableWidgetItem;
    points->setData(Qt::DisplayRole, static_cast<qulonglong>(object.points));
    m_table->setItem(row, kPoints, points);
    const core::ObjectMeasurements m = core::measurementsOf(object);
    m_table->setItem(row, kHeight, numberItem(m.height, 2));
    m_table->setItem(row, kDiameter, numberItem(m.diameter, 3));
    m_table->setItem(row, kLean, numberItem(m.leanDegrees, 1));
    m_table->setItem(row, kSpan, numberItem(m.span, 2));
    m_table->setItem(row, kSag, numberItem(m.sag, 2));
    m_table->setItem(row, kClearance, numberItem(m.clearance, 2));
    m_table->setItem(row, kWidth, numberItem(m.width, 2));
    m_table->setItem(row, kFit, numberItem(object.fitResidual, 3));
    ++row;
  }
  m_table->setSortingEnabled(true);  // by the column the user chose, the ids at first
  m_selecting = false;
  QStringList parts;
  for (const auto& [kind, count] : kinds) {
    parts << QStringLiteral("%1 %2").arg(count).arg(text(core::objectKindName(kind)));
  }
  m_summary->setText(objects.empty() ? tr("No objects: no component passes the rules.")
                                     : tr("%n object(s): %1. Select a row to frame it.", "",
                                          static_cast<int>(objects.size()))
                                           .arg(parts.join(QStringLiteral(", "))));
  m_exportObjects->setEnabled(!objects.empty());
}

void ObjectsPanel::clearObjects(const QString& note) {
  m_selecting = true;
  m_table->clearContents();
  m_table->setRowCount(0);
  m_selecting = false;
  m_summary->setText(note);
  m_exportObjects->setEnabled(false);
}

void ObjectsPanel::showMapCounts(const core::ObstacleMap* map) {
  m_exportMap->setEnabled(map != nullptr && !map->state.empty());
  if (map == nullptr) {
    m_mapCounts->setText(
        tr("Cells free for the vehicle, vegetation it pushes through, "
           "obstacles and unknown (no points)."));
    return;
  }
  const QLocale locale;
  QStringList parts;
  for (const core::CellState state : {core::CellState::Free, core::CellState::Vegetation,
                                      core::CellState::Obstacle, core::CellState::Unknown}) {
    parts << swatch(core::cellStateColour(state)) +
                 QStringLiteral(" %1 %2").arg(
                     text(core::cellStateName(state)),
                     locale.toString(static_cast<qulonglong>(map->count(state))));
  }
  m_mapCounts->setText(tr("%1 x %2 cells:<br>%3, %4<br>%5, %6")
                           .arg(map->columns)
                           .arg(map->rows)
                           .arg(parts[0], parts[1], parts[2], parts[3]));
}

void ObjectsPanel::selectObject(std::optional<std::uint32_t> id) {
  m_selecting = true;
  m_table->clearSelection();
  for (int row = 0; id && row < m_table->rowCount(); ++row) {
    if (m_table->item(row, kId)->data(Qt::DisplayRole).toULongLong() == *id) {
      m_table->selectRow(row);
      m_table->scrollToItem(m_table->item(row, kId), QAbstractItemView::PositionAtCenter);
      break;
    }
  }
  m_selecting = false;
}

std::optional<std::uint32_t> ObjectsPanel::selectedObject() const {
  const QList<QTableWidgetItem*> selected = m_table->selectedItems();
  if (selected.isEmpty()) {
    return std::nullopt;
  }
  const QTableWidgetItem* id = m_table->item(selected.front()->row(), kId);
  return id != nullptr ? std::optional<std::uint32_t>(
                             static_cast<std::uint32_t>(id->data(Qt::DisplayRole).toULongLong()))
                       : std::nullopt;
}

QString ObjectsPanel::summaryText() const { return m_summary->text(); }

QString ObjectsPanel::mapText() const { return m_mapCounts->text(); }

}  // namespace lidarscope::ui
