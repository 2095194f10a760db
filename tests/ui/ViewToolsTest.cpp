// The view's tools as a user drives them with the mouse: a click on a legend entry hides that
// label or class (Edit > Undo brings it back), a drag moves the legend, a drag of the view draws
// at the pace frames take, the Colour scale panel sets the range and palette, and a screenshot
// can leave the background out.

#include <gtest/gtest.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QMouseEvent>
#include <QPushButton>
#include <QSettings>
#include <QUndoStack>
#include <QWindow>
#include <string>

#include "core/cloud/FieldChunks.h"
#include "core/common/Resources.h"
#include "tests/support/TestData.h"
#include "tests/ui/WindowTestSupport.h"
#include "ui/CloudView.h"
#include "ui/ColorScalePanel.h"
#include "ui/MainWindow.h"
#include "ui/ValueHistogram.h"
#include "ui/render/OffscreenRender.h"

namespace lidarscope::ui {
namespace {

using windowtest::computeWithThresholds;
using windowtest::countClass;
using windowtest::openScene;
using windowtest::waitIdle;
using windowtest::waitUntil;

/// Opens the bundled Oakland excerpt (its `label` field names Oakland's classes) and shows it.
bool openOakland(MainWindow& window) {
  window.resize(1280, 800);
  window.show();
  return waitUntil([&]() { return window.windowHandle()->isExposed(); }) &&
         window.openFile(
             QString::fromStdString(core::samplePath("oakland_part3_am_excerpt.xyz_label_conf"))) &&
         waitIdle(window);
}

/// Draws the view now, so that the legend's layout is the one on screen.
void drawNow(CloudView& view) {
  view.refresh();
  view.renderWindow()->Render();
  QCoreApplication::processEvents();
}

/// The widget position of the middle of the legend entry's swatch.
QPoint entryPosition(CloudView& view, std::size_t entry) {
  const auto box = view.scene().legendEntryBox(entry);
  if (!box) {
    return {-1, -1};
  }
  const qreal ratio = view.devicePixelRatioF();
  return {static_cast<int>(((*box)[0] + (*box)[2] / 2) / ratio),
          view.height() - static_cast<int>(((*box)[1] + (*box)[3] / 2) / ratio)};
}

void mouse(QWidget* widget, QEvent::Type type, const QPoint& at, Qt::MouseButtons buttons,
           bool post = false) {
  const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
  auto* event = new QMouseEvent(type, at, widget->mapToGlobal(at), button, buttons, Qt::NoModifier);
  if (post) {
    QCoreApplication::postEvent(widget, event);
  } else {
    QApplication::sendEvent(widget, event);
    delete event;
  }
}

void click(QWidget* widget, const QPoint& at) {
  mouse(widget, QEvent::MouseButtonPress, at, Qt::LeftButton);
  mouse(widget, QEvent::MouseButtonRelease, at, Qt::NoButton);
}

std::size_t pointsWithLabel(const core::PointCloud& cloud, std::int64_t code) {
  std::size_t count = 0;
  core::forEachValue(*cloud.findField("label"), [&](std::size_t, double value) {
    count += static_cast<std::int64_t>(value) == code ? 1 : 0;
  });
  return count;
}

TEST(ViewTools, AClickOnALegendEntryHidesThatLabelAndUndoShowsItAgain) {
  MainWindow window;
  ASSERT_TRUE(openOakland(window));
  window.setColorBy("label");
  CloudView& view = window.view();
  drawNow(view);
  const ColorLegend& legend = view.scene().legend();
  ASSERT_TRUE(legend.categorical);
  // The paved road (Oakland's 1203, most of the ground): a user inspecting wires hides it.
  const auto ground = std::find(legend.values.begin(), legend.values.end(), 1203);
  ASSERT_NE(ground, legend.values.end());
  const auto entry = static_cast<std::size_t>(ground - legend.values.begin());
  const std::size_t all = view.scene().drawnPointCount();
  const std::size_t groundPoints = pointsWithLabel(*window.loaded()->cloud, 1203);
  ASSERT_GT(groundPoints, 1000U);
  click(&view, entryPosition(view, entry));
  EXPECT_FALSE(window.categoryShown("label", 1203));
  EXPECT_EQ(view.scene().drawnPointCount(), all - groundPoints);
  ASSERT_EQ(view.scene().legendHidden().size(), legend.categories.size());
  EXPECT_TRUE(view.scene().legendHidden()[entry]) << "the legend says so";
  // A hidden label draws no pixels: none of the view's pixels has its colour any more.
  const Rgb roadColour = legend.categories[entry].second;
  const auto pixelsOf = [&](const Rgb& colour) {
    const std::string path = test::makeTempDir() + "/view.png";
    window.saveScreenshot(QString::fromStdString(path), 640, 400);
    const RgbImage image = readPng(path);
    std::size_t count = 0;
    for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
      count += image.rgb[i] == colour[0] && image.rgb[i + 1] == colour[1] &&
                       image.rgb[i + 2] == colour[2]
                   ? 1
                   : 0;
    }
    return count;
  };
  EXPECT_EQ(pixelsOf(roadColour), 0U);
  // Still hidden under another colouring, and gone with another cloud.
  window.setColorBy("elevation");
  EXPECT_EQ(view.scene().drawnPointCount(), all - groundPoints);
  window.setColorBy("label");
  drawNow(view);
  // Edit > Undo shows it again, Redo hides it again.
  window.undoStack().undo();
  EXPECT_TRUE(window.categoryShown("label", 1203));
  EXPECT_EQ(view.scene().drawnPointCount(), all);
  EXPECT_GT(pixelsOf(roadColour), 1000U) << "shown again, the road's pixels come back";
  window.undoStack().redo();
  EXPECT_EQ(view.scene().drawnPointCount(), all - groundPoints);
  // A second click shows it.
  drawNow(view);
  click(&view, entryPosition(view, entry));
  EXPECT_EQ(view.scene().drawnPointCount(), all);
}

TEST(ViewTools, AClickOnAClassEntryIsTheClassFilterWithItsUndo) {
  MainWindow window;
  window.resize(1280, 800);
  window.show();
  ASSERT_TRUE(waitUntil([&]() { return window.windowHandle()->isExposed(); }));
  ASSERT_TRUE(openScene(window));
  ASSERT_TRUE(computeWithThresholds(window));
  window.setColorBy("class");
  CloudView& view = window.view();
  drawNow(view);
  const std::size_t all = view.scene().drawnPointCount();
  const std::size_t surface = countClass(*window.analysis()->cloud, 2);
  click(&view, entryPosition(view, 2));  // scatter, linear, surface, unknown
  EXPECT_EQ(view.scene().drawnPointCount(), all - surface);
  for (QAction* action : window.findChildren<QAction*>(QStringLiteral("showClass"))) {
    EXPECT_EQ(action->isChecked(), action->data().toUInt() != 2U) << action->text().toStdString();
  }
  // The class buttons' changes are undone the same way, one step each.
  QAction* linear = nullptr;
  for (QAction* action : window.findChildren<QAction*>(QStringLiteral("showClass"))) {
    linear = action->data().toUInt() == 1U ? action : linear;
  }
  ASSERT_NE(linear, nullptr);
  linear->trigger();
  EXPECT_EQ(view.scene().drawnPointCount(),
            all - surface - countClass(*window.analysis()->cloud, 1));
  window.undoStack().undo();
  EXPECT_TRUE(linear->isChecked());
  window.undoStack().undo();
  EXPECT_EQ(view.scene().drawnPointCount(), all);
}

TEST(ViewTools, ADragMovesTheLegendWithoutTurningTheCamera) {
  QSettings().remove("view/legendPosition");
  MainWindow window;
  ASSERT_TRUE(openOakland(window));
  window.setColorBy("label");
  CloudView& view = window.view();
  drawNow(view);
  double before[3];
  view.scene().renderer()->GetActiveCamera()->GetPosition(before);
  const std::array<double, 2> start = view.scene().legendPosition();
  const std::size_t drawn = view.scene().drawnPointCount();
  const QPoint from = entryPosition(view, 0);
  mouse(&view, QEvent::MouseButtonPress, from, Qt::LeftButton);
  for (int step = 1; step <= 10; ++step) {
    mouse(&view, QEvent::MouseMove, from - QPoint(20 * step, 10 * step), Qt::LeftButton);
  }
  mouse(&view, QEvent::MouseButtonRelease, from - QPoint(200, 100), Qt::NoButton);
  const std::array<double, 2> end = view.scene().legendPosition();
  EXPECT_NEAR(end[0] - start[0], -200.0 * view.devicePixelRatioF() / view.width(), 0.01);
  EXPECT_NEAR(end[1] - start[1], 100.0 * view.devicePixelRatioF() / view.height(), 0.01);
  EXPECT_EQ(view.scene().drawnPointCount(), drawn) << "a drag is no click: nothing hidden";
  double after[3];
  view.scene().renderer()->GetActiveCamera()->GetPosition(after);
  EXPECT_EQ(std::vector<double>(before, before + 3), std::vector<double>(after, after + 3));
  // Remembered for the next session; View > Reset layout puts it back.
  window.close();
  const QVariantList remembered = QSettings().value("view/legendPosition").toList();
  ASSERT_EQ(remembered.size(), 2);
  EXPECT_DOUBLE_EQ(remembered[0].toDouble(), end[0]);
  window.resetLayout();
  EXPECT_EQ(view.scene().legendPosition(), CloudScene::kLegendHome);
}

TEST(ViewTools, MovesQueuedWhileAFrameDrawsBecomeOneFrame) {
  MainWindow window;
  ASSERT_TRUE(openOakland(window));
  CloudView& view = window.view();
  drawNow(view);
  int frames = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&frames);
  counter->SetCallback(
      [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  const unsigned long observer = view.renderWindow()->AddObserver(vtkCommand::EndEvent, counter);
  double before[3];
  view.scene().renderer()->GetActiveCamera()->GetPosition(before);
  // A drag over empty space, its 30 moves queued as they are while a slow frame draws.
  const QPoint from(view.width() / 4, view.height() / 2);
  mouse(&view, QEvent::MouseButtonPress, from, Qt::LeftButton, true);
  for (int step = 1; step <= 30; ++step) {
    mouse(&view, QEvent::MouseMove, from + QPoint(4 * step, 0), Qt::LeftButton, true);
  }
  mouse(&view, QEvent::MouseButtonRelease, from + QPoint(120, 0), Qt::NoButton, true);
  for (int i = 0; i < 5; ++i) {
    QCoreApplication::processEvents();
  }
  view.renderWindow()->RemoveObserver(observer);
  double after[3];
  view.scene().renderer()->GetActiveCamera()->GetPosition(after);
  EXPECT_NE(std::vector<double>(before, before + 3), std::vector<double>(after, after + 3))
      << "the drag turned the camera";
  EXPECT_LE(frames, 4) << "one frame for the merged moves (and the press and release), not 30";
}

TEST(ViewTools, TheColourScaleSetsTheRangeAndPaletteAndSaysWhatItClips) {
  QSettings().remove("view/palette");
  MainWindow window;
  ASSERT_TRUE(openOakland(window));
  window.setColorBy("elevation");
  ColorScalePanel& panel = window.colorScale();
  const CloudScene& scene = window.view().scene();
  // The default range clips the 2 % at each end; the panel and the legend say so.
  EXPECT_GT(scene.legend().belowFraction, 0.0);
  EXPECT_TRUE(panel.clippingText().startsWith("Clipped")) << panel.clippingText().toStdString();
  const auto [low, high] = panel.histogram().extent();
  EXPECT_LT(low, scene.legend().min);
  EXPECT_GT(high, scene.legend().max);
  std::size_t binned = 0;
  for (const std::size_t count : panel.histogram().bins()) {
    binned += count;
  }
  EXPECT_EQ(binned, window.loaded()->cloud->size()) << "a 30,000-point cloud: every value";
  // Typed limits.
  panel.minimumBox()->setValue(2.0);
  panel.maximumBox()->setValue(10.0);
  EXPECT_DOUBLE_EQ(scene.legend().min, 2.0);
  EXPECT_DOUBLE_EQ(scene.legend().max, 10.0);
  // Full range: nothing clipped; kept for the field when the colouring comes back to it.
  panel.fullButton()->click();
  EXPECT_DOUBLE_EQ(scene.legend().min, low);
  EXPECT_DOUBLE_EQ(scene.legend().belowFraction + scene.legend().aboveFraction, 0.0);
  EXPECT_TRUE(panel.clippingText().startsWith("Nothing clipped"));
  window.setColorBy("confidence");
  window.setColorBy("elevation");
  EXPECT_DOUBLE_EQ(scene.legend().min, low);
  // A drag of the histogram's upper edge to the middle.
  ValueHistogram& histogram = panel.histogram();
  const double middle = (low + high) / 2;
  const int y = histogram.height() / 2;
  mouse(&histogram, QEvent::MouseButtonPress, QPoint(static_cast<int>(histogram.xOf(high)), y),
        Qt::LeftButton);
  mouse(&histogram, QEvent::MouseMove, QPoint(static_cast<int>(histogram.xOf(middle)), y),
        Qt::LeftButton);
  mouse(&histogram, QEvent::MouseButtonRelease, QPoint(static_cast<int>(histogram.xOf(middle)), y),
        Qt::NoButton);
  EXPECT_NEAR(scene.legend().max, middle, (high - low) / 50);
  EXPECT_GT(scene.legend().aboveFraction, 0.0);
  // Back to the default.
  panel.robustButton()->click();
  EXPECT_GT(scene.legend().belowFraction, 0.0);
  EXPECT_LT(scene.legend().max, high);
  // The palette: greys paint grey points, and the next window starts with it.
  QComboBox* palette = panel.paletteBox();
  palette->setCurrentIndex(palette->findText("greys"));
  emit palette->activated(palette->currentIndex());
  EXPECT_EQ(scene.legend().palette, Palette::Greys);
  EXPECT_EQ(QSettings().value("view/palette").toString(), "greys");
  // A categorical colouring has no range to set.
  window.setColorBy("label");
  EXPECT_FALSE(panel.minimumBox()->isEnabled());
  QSettings().remove("view/palette");
}

TEST(ViewTools, AScreenshotCanLeaveTheBackgroundOut) {
  MainWindow window;
  ASSERT_TRUE(openOakland(window));
  const std::string path = test::makeTempDir() + "/clear.png";
  window.saveScreenshot(QString::fromStdString(path), 400, 300, true);
  const RgbImage image = readPng(path);
  ASSERT_EQ(image.alpha.size(), static_cast<std::size_t>(400 * 300));
  EXPECT_EQ(image.alpha[0], 0);
  EXPECT_GT(std::count(image.alpha.begin(), image.alpha.end(), 255), 1000);
}

}  // namespace
}  // namespace lidarscope::ui
