// The window's layout holds (issue 26): whatever a user opens, the docks share the space beside
// the view without overlapping, and the window keeps the size the user gave it.

#include <gtest/gtest.h>

#include <QAction>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QMenuBar>
#include <QWindow>
#include <ostream>
#include <string>
#include <vector>

#include "core/common/Resources.h"
#include "tests/ui/WindowTestSupport.h"
#include "ui/CloudView.h"
#include "ui/MainWindow.h"
#include "ui/PlaybackController.h"

// gtest names sizes as W x H instead of their bytes.
inline void PrintTo(const QSize& size, std::ostream* out) {
  *out << size.width() << " x " << size.height();
}

namespace lidarscope::ui {
namespace {

using windowtest::computeWithThresholds;
using windowtest::waitIdle;
using windowtest::waitUntil;

/// The docks a user sees (a tab behind another is not), and the view.
std::vector<std::pair<std::string, QRect>> shownAreas(MainWindow& window) {
  std::vector<std::pair<std::string, QRect>> areas;
  for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
    if (dock->isVisible() && !dock->visibleRegion().isEmpty()) {
      areas.emplace_back(dock->objectName().toStdString(), dock->geometry());
    }
  }
  areas.emplace_back("view", window.view().geometry());
  return areas;
}

/// Fails naming the first two areas that overlap, or an area outside the window.
void expectNoOverlap(MainWindow& window, const std::string& after) {
  const auto areas = shownAreas(window);
  for (std::size_t a = 0; a < areas.size(); ++a) {
    EXPECT_TRUE(window.rect().contains(areas[a].second))
        << areas[a].first << " leaves the window after " << after;
    for (std::size_t b = a + 1; b < areas.size(); ++b) {
      EXPECT_FALSE(areas[a].second.intersects(areas[b].second))
          << areas[a].first << " and " << areas[b].first << " overlap after " << after;
    }
  }
}

/// Lets the event loop lay the window out.
void settle(int milliseconds) {
  QElapsedTimer clock;
  clock.start();
  waitUntil([&clock, milliseconds]() { return clock.elapsed() >= milliseconds; });
}

QAction* viewMenuAction(MainWindow& window, const QString& text) {
  for (QAction* menu : window.menuBar()->actions()) {
    if (menu->menu() == nullptr || menu->text() != QStringLiteral("&View")) {
      continue;
    }
    for (QAction* action : menu->menu()->actions()) {
      if (action->text() == text) {
        return action;
      }
    }
  }
  return nullptr;
}

TEST(WindowLayout, DocksNeverOverlapNorResizeTheWindow) {
  const std::string sample = core::samplePath("oakland_part3_am_excerpt.xyz_label_conf");
  for (const QSize size : {QSize(1280, 800), QSize(1600, 1000)}) {
    SCOPED_TRACE(std::to_string(size.width()) + " x " + std::to_string(size.height()));
    MainWindow window;
    window.resize(size);
    window.show();
    ASSERT_TRUE(waitUntil([&]() { return window.windowHandle()->isExposed(); }));
    const QSize given = window.size();
    ASSERT_TRUE(window.openFile(QString::fromStdString(sample)));
    ASSERT_TRUE(waitIdle(window));
    expectNoOverlap(window, "opening");
    EXPECT_EQ(window.size(), given);

    // Playback shows its dock and the plots: the parameters keep their room, the window its size.
    ASSERT_TRUE(window.startPlayback());
    settle(300);
    expectNoOverlap(window, "Play back");
    EXPECT_EQ(window.size(), given) << "the window grew when playback started";
    window.stopPlayback();
    ASSERT_TRUE(waitIdle(window));
    ASSERT_TRUE(window.benchmarkSupport({0.2, 0.4}));
    ASSERT_TRUE(waitIdle(window));
    settle(100);
    expectNoOverlap(window, "the support timing plots");
    EXPECT_EQ(window.size(), given);
    // Find objects shows its dock below the view beside the plots.
    ASSERT_TRUE(computeWithThresholds(window));
    ASSERT_TRUE(window.findObjects());
    ASSERT_TRUE(waitIdle(window));
    settle(100);
    expectNoOverlap(window, "Find objects");
    EXPECT_EQ(window.size(), given) << "the window grew when the objects' dock opened";

    // A user drags the window smaller than the docks' contents: they scroll, nothing overlaps.
    window.resize(900, 600);
    settle(100);
    expectNoOverlap(window, "shrinking to 900 x 600");
    EXPECT_EQ(window.size(), QSize(900, 600));

    // View > Reset layout: the docks as on a first start, the plots, playback and objects hidden.
    QAction* reset = viewMenuAction(window, QStringLiteral("&Reset layout"));
    ASSERT_NE(reset, nullptr);
    reset->trigger();
    settle(100);
    expectNoOverlap(window, "Reset layout");
    for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
      const bool shownAtFirst = dock->objectName() != "plots" && dock->objectName() != "playback" &&
                                dock->objectName() != "objects";
      EXPECT_EQ(dock->isVisible(), shownAtFirst) << dock->objectName().toStdString();
    }
  }
}

}  // namespace
}  // namespace lidarscope::ui
