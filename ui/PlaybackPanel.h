#pragma once
// The playback dock's controls: play / pause, speed, seek, and where the stream is (points,
// sensor time, voxels classified, latency t50 / t90). Drives a PlaybackController.

#include <QWidget>

#include "core/playback/StreamingClassifier.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QSpinBox;
class QPushButton;
class QSlider;

namespace lidarscope::ui {

class PlaybackController;

class PlaybackPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PlaybackPanel(QWidget* parent = nullptr);

  /// Controls this controller (null: nothing to play; the controls are disabled).
  void attach(PlaybackController* controller);
  /// Shows the controller's latest frame (position, slider, figures).
  void showFrame();
  QString statusText() const;
  /// The sensor rate (points/s) and support update the next playback starts with.
  double rate() const;
  core::SupportMethod method() const;
  /// Whether each update takes the whole backlog (core PlaybackOptions::adaptiveChunks).
  bool adaptiveChunks() const;
  /// The speeds offered (multiples of the sensor rate; 0 = as fast as possible).
  static const std::vector<double>& speeds();

 signals:
  void stopRequested();
  /// Start pressed: a new playback at rate() with method() and adaptiveChunks().
  void startRequested();

 private:
  PlaybackController* m_controller = nullptr;
  QPushButton* m_start;
  QSpinBox* m_rate;
  QComboBox* m_method;
  QCheckBox* m_adaptive;
  QPushButton* m_play;
  QPushButton* m_stop;
  QComboBox* m_speed;
  QSlider* m_seek;
  QLabel* m_status;
};

}  // namespace lidarscope::ui
