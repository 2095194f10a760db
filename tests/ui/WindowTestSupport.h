#pragma once
// What the window tests share: running the event loop until something happens, a scene with
// every class, opening it and computing with the thresholds.

#include <QElapsedTimer>
#include <QTimer>
#include <cstddef>
#include <functional>
#include <string>

#include "core/cloud/PointCloud.h"

namespace lidarscope::ui {
class MainWindow;

namespace windowtest {

/// Runs the event loop until `done` or the timeout; returns done().
bool waitUntil(const std::function<bool()>& done, int timeoutMs = 30000);
/// Waits until the window's task runner is idle.
bool waitIdle(MainWindow& window);
/// Ground, a wire and a bush (30,000 x scale points): every class present. Returns the PLY path.
std::string writeScene(const std::string& dir, std::size_t scale = 1);
/// Opens a fresh scene and waits for it (false if either fails).
bool openScene(MainWindow& window);
/// Computes with the threshold classifier (no model needed) and waits.
bool computeWithThresholds(MainWindow& window);
/// The longest stall of the event loop: a 5 ms timer records the largest gap between its ticks
/// from start() on (worstGapSoFar() counts the current, unfinished gap too).
class EventLoopGapMeter {
 public:
  EventLoopGapMeter();
  void start();
  void stop() { m_ticker.stop(); }
  qint64 elapsed() const { return m_clock.elapsed(); }
  qint64 worstGap() const { return m_worst; }
  /// When the worst gap ended (ms since start()).
  qint64 worstGapEnd() const { return m_worstEnd; }
  qint64 worstGapSoFar() const;

 private:
  QElapsedTimer m_clock;
  QTimer m_ticker;
  qint64 m_last = 0;
  qint64 m_worst = 0;
  qint64 m_worstEnd = 0;
};

/// Points of `cloud` whose "class" field is `label`.
std::size_t countClass(const core::PointCloud& cloud, std::uint8_t label);

}  // namespace windowtest
}  // namespace lidarscope::ui
