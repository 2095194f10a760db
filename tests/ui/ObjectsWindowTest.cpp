// The objects and the obstacle map in the window, as a user drives them on a street (two poles,
// a wire, a tree, a facade): Find objects lists what core::findObjects finds on the window's own
// classes, draws each model, frames and highlights a selected row, colours by object_kind; the
// map is drawn in its own colours and follows the vehicle's height; a threshold moved finds them
// again; a cancelled search finds nothing; a new cloud drops them.

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QDoubleSpinBox>
#include <QSlider>
#include <QTableWidget>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "core/io/CloudIo.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"
#include "tests/ui/WindowTestSupport.h"
#include "ui/CloudView.h"
#include "ui/MainWindow.h"
#include "ui/ObjectsPanel.h"
#include "ui/ParametersPanel.h"
#include "ui/TaskRunner.h"

namespace lidarscope::ui {
namespace {

using windowtest::computeWithThresholds;
using windowtest::waitIdle;
using windowtest::waitUntil;

bool openStreet(MainWindow& window) {
  const std::string path = test::makeTempDir() + "/street.ply";
  core::io::writeCloud(path, test::street::withTree().cloud);
  return window.openFile(QString::fromStdString(path)) && waitIdle(window);
}

TEST(ObjectsWindow, FindObjectsListsDrawsFramesAndHighlightsWhatTheCoreFinds) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openStreet(window));
  EXPECT_FALSE(window.findObjects()) << "no classes before Compute";
  ASSERT_TRUE(computeWithThresholds(window));
  ASSERT_TRUE(window.findObjects());
  ASSERT_TRUE(waitIdle(window));
  ASSERT_NE(window.objects(), nullptr);
  const core::ObjectExtraction& found = *window.objects();

  // The same objects as the core finds on the window's own classes with the dock's rules.
  const Analysis& analysis = *window.analysis();
  const core::ObjectExtraction expected =
      core::findObjects(*analysis.cloud, analysis.run->grid(), analysis.run->features(),
                        analysis.classes(), window.objectsPanel().rules());
  ASSERT_EQ(found.objects.size(), expected.objects.size());
  std::map<core::ObjectKind, std::size_t> kinds;
  for (std::size_t i = 0; i < found.objects.size(); ++i) {
    EXPECT_EQ(found.objects[i].kind, expected.objects[i].kind);
    EXPECT_EQ(found.objects[i].points, expected.objects[i].points);
    ++kinds[found.objects[i].kind];
  }
  EXPECT_EQ(found.pointObject, expected.pointObject);
  // The street's truth, from the thresholds' classes: its wire, two poles, the trunk, the facade
  // (not the facade's roofline nor the ground's border, which are linear too).
  ASSERT_EQ(kinds[core::ObjectKind::Wire], 1U);
  EXPECT_EQ(kinds[core::ObjectKind::Pole], 2U);
  EXPECT_EQ(kinds[core::ObjectKind::Trunk], 1U);
  EXPECT_EQ(kinds[core::ObjectKind::Facade], 1U);

  // One row an object; one model each: cylinders, curves (wires and spans), outlines.
  QTableWidget& table = window.objectsPanel().table();
  ASSERT_EQ(table.rowCount(), static_cast<int>(found.objects.size()));
  const ObjectLayer& layer = window.view().scene().objects();
  std::size_t cylinders = 0;
  std::size_t curves = 0;
  for (const core::MeasuredObject& object : found.objects) {
    curves += object.curve.size() >= 2 ? 1 : 0;
    const bool axis = (object.axisTop - object.base).norm() > 0.0;
    cylinders += object.curve.size() < 2 && core::measuredByCylinder(object.kind) && axis ? 1 : 0;
  }
  EXPECT_EQ(layer.cylinderCount(), cylinders);
  EXPECT_EQ(layer.curveCount(), curves);
  EXPECT_EQ(layer.outlineCount(), kinds[core::ObjectKind::Facade]);
  EXPECT_TRUE(layer.visible());

  // Selecting the wire's row frames it, boxes and highlights its curve, describes it.
  const auto wire = std::find_if(found.objects.begin(), found.objects.end(),
                                 [](const auto& o) { return o.kind == core::ObjectKind::Wire; });
  int wireRow = -1;
  for (int row = 0; row < table.rowCount(); ++row) {
    if (table.item(row, 0)->data(Qt::DisplayRole).toUInt() == wire->id) wireRow = row;
  }
  ASSERT_GE(wireRow, 0);
  table.selectRow(wireRow);
  EXPECT_EQ(layer.highlighted(), std::optional<std::uint32_t>(wire->id));
  EXPECT_EQ(layer.highlightCellCount(), 1U) << "the wire's curve, once";
  EXPECT_EQ(window.objectsPanel().selectedObject(), std::optional<std::uint32_t>(wire->id));
  double focus[3];
  window.view().scene().renderer()->GetActiveCamera()->GetFocalPoint(focus);
  const Eigen::Vector3d centre = 0.5 * (wire->min + wire->max);
  EXPECT_NEAR((Eigen::Vector3d(focus[0], focus[1], focus[2]) - centre).norm(), 0.0, 1e-6);
  EXPECT_TRUE(window.inspectorText().contains(QStringLiteral("wire")))
      << window.inspectorText().toStdString();
  EXPECT_TRUE(window.inspectorText().contains(QStringLiteral("sag")));

  // The points carry the objects: object_kind colours them by kind, named in the legend.
  window.setColorBy(QStringLiteral("object_kind"));
  const std::vector<std::string> legend = window.legendEntries();
  const auto named = [&legend](const std::string& kind) {
    return std::any_of(legend.begin(), legend.end(),
                       [&kind](const std::string& entry) { return entry.rfind(kind, 0) == 0; });
  };
  EXPECT_TRUE(named("wire"));
  EXPECT_TRUE(named("pole"));
  // A click on a point of the wire selects its row.
  window.selectObject(std::nullopt);
  EXPECT_FALSE(layer.highlighted());
  const auto wirePoint = static_cast<std::size_t>(
      std::find(found.pointObject.begin(), found.pointObject.end(), wire->id) -
      found.pointObject.begin());
  window.inspectPoint(wirePoint);
  EXPECT_EQ(window.objectsPanel().selectedObject(), std::optional<std::uint32_t>(wire->id));

  // A threshold moved: other classes, the objects found again in them.
  const auto* classesBefore = window.analysis()->classified.get();
  QSlider* linear = window.parameters().linearSlider();
  linear->setValue(linear->value() - 5);
  ASSERT_TRUE(waitUntil([&]() {
    return window.analysis()->classified.get() != classesBefore && window.objects() != nullptr &&
           !window.tasks().busy();
  }));
  const core::ObjectExtraction again =
      core::findObjects(*analysis.cloud, analysis.run->grid(), analysis.run->features(),
                        window.analysis()->classes(), window.objectsPanel().rules());
  EXPECT_EQ(window.objects()->pointObject, again.pointObject);
}

TEST(ObjectsWindow, TheObstacleMapIsDrawnInItsColoursAndFollowsTheVehicle) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openStreet(window));
  ASSERT_TRUE(computeWithThresholds(window));
  ObjectsPanel& panel = window.objectsPanel();
  panel.setMapShown(true);  // the dock's checkbox builds the map
  ASSERT_TRUE(waitIdle(window));
  ASSERT_NE(window.obstacleMap(), nullptr);
  const core::ObstacleMap low = *window.obstacleMap();
  const core::ObstacleMap expected = core::buildObstacleMap(
      window.analysis()->run->grid(), window.analysis()->classes(), panel.vehicle());
  EXPECT_EQ(low.state, expected.state);
  const ObstacleLayer& layer = window.view().scene().obstacles();
  EXPECT_EQ(layer.cellCount(), low.state.size() - low.count(core::CellState::Unknown));
  const std::vector<std::array<std::uint8_t, 3>> colours = core::obstacleCellColours(low);
  for (std::size_t cell = 0; cell < low.state.size(); ++cell) {
    if (low.state[cell] == core::CellState::Unknown) {
      EXPECT_FALSE(layer.drawnColour(cell));
    } else {
      EXPECT_EQ(layer.drawnColour(cell), colours[cell]) << cell;
    }
  }
  EXPECT_TRUE(panel.mapText().contains(QStringLiteral("obstacle")));
  // The cell under the wire's middle (20, 6; 6.5 m up): free for a 2 m vehicle, blocked for 7 m.
  const core::PointCloud& cloud = *window.analysis()->cloud;
  const Eigen::Vector3d local = Eigen::Vector3d(20.0, 6.0, 0.0) - cloud.origin();
  const auto cellUnderWire = [&](const core::ObstacleMap& map) {
    return map.cell(static_cast<int>((local.x() - map.origin.x()) / map.cellSize),
                    static_cast<int>((local.y() - map.origin.y()) / map.cellSize));
  };
  EXPECT_EQ(low.state[cellUnderWire(low)], core::CellState::Free);
  panel.vehicleHeight().setValue(7.0);
  ASSERT_TRUE(waitUntil([&]() {
    return !window.tasks().busy() && window.obstacleMap() != nullptr &&
           window.obstacleMap()->state != low.state;
  }));
  const core::ObstacleMap& tall = *window.obstacleMap();
  EXPECT_EQ(tall.state[cellUnderWire(tall)], core::CellState::Obstacle);
  EXPECT_GT(tall.count(core::CellState::Obstacle), low.count(core::CellState::Obstacle));

  // Exported as the CLI writes it; a name of no map format is refused and nothing written.
  const std::string dir = test::makeTempDir();
  EXPECT_TRUE(window.exportObstacleMap(QString::fromStdString(dir + "/map.png")));
  EXPECT_TRUE(window.exportObstacleMap(QString::fromStdString(dir + "/map.asc")));
  EXPECT_TRUE(std::filesystem::exists(dir + "/map_states.asc"));
  ASSERT_TRUE(window.exportObstacleMap(QString::fromStdString(dir + "/voxels.las")));
  const core::PointCloud voxels = core::io::readCloud(dir + "/voxels.las").cloud;
  EXPECT_EQ(voxels.size(), tall.occupied.size()) << "the 3-D map's voxels";
  EXPECT_NE(voxels.findField("classification"), nullptr);
  EXPECT_FALSE(window.exportObstacleMap(QString::fromStdString(dir + "/map.tif")));
  EXPECT_FALSE(std::filesystem::exists(dir + "/map.tif"));

  panel.setMapShown(false);
  EXPECT_EQ(window.obstacleMap(), nullptr);
  EXPECT_EQ(layer.cellCount(), 0U);
}

TEST(ObjectsWindow, ObjectsExportAndGoWithTheirCloud) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openStreet(window));
  ASSERT_TRUE(computeWithThresholds(window));
  // Cancelled: nothing found, the dock says so.
  ASSERT_TRUE(window.findObjects());
  window.tasks().cancel();
  ASSERT_TRUE(waitIdle(window));
  EXPECT_EQ(window.objects(), nullptr);
  EXPECT_TRUE(window.objectsPanel().summaryText().startsWith(QStringLiteral("Cancelled")));
  ASSERT_TRUE(window.findObjects());
  ASSERT_TRUE(waitIdle(window));
  ASSERT_NE(window.objects(), nullptr);
  const std::string dir = test::makeTempDir();
  ASSERT_TRUE(window.exportObjects(QString::fromStdString(dir + "/objects.csv")));
  std::ifstream csv(dir + "/objects.csv");
  const auto lines = std::count(std::istreambuf_iterator<char>(csv), {}, '\n');
  EXPECT_EQ(static_cast<std::size_t>(lines), window.objects()->objects.size() + 1) << "a header";
  ASSERT_TRUE(window.exportObjects(QString::fromStdString(dir + "/objects.geojson")));
  EXPECT_GT(std::filesystem::file_size(dir + "/objects.geojson"), 100U);

  ASSERT_TRUE(window.openFile(QString::fromStdString(windowtest::writeScene(test::makeTempDir()))));
  ASSERT_TRUE(waitIdle(window));
  EXPECT_EQ(window.objects(), nullptr) << "the objects were the street's";
  EXPECT_EQ(window.view().scene().objects().cylinderCount(), 0U);
  EXPECT_EQ(window.objectsPanel().table().rowCount(), 0);
  EXPECT_FALSE(window.exportObjects(QString::fromStdString(dir + "/none.csv")));
  EXPECT_FALSE(std::filesystem::exists(dir + "/none.csv"));
}

}  // namespace
}  // namespace lidarscope::ui
