#pragma once
// The frame sequence's controls under the data browser: the loaded cloud's folder played as frames
// (one file each, KITTI sweeps) at a frame rate, paused, stepped with previous / next (Page Up /
// Page Down anywhere in the window), and where the sequence is (frame, points, time per frame,
// late frames).

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace lidarscope::ui {

class FramePlayback;

class FramesPanel : public QWidget {
  Q_OBJECT
 public:
  explicit FramesPanel(QWidget* parent = nullptr);

  /// What the folder holds: `frames` files like the loaded one (0 or 1: nothing to play).
  void setFolder(std::size_t frames, const QString& extension);
  /// Follows this playback (null: none running).
  void attach(const FramePlayback* playback);
  /// Shows the playback's latest frame.
  void showFrame();
  double frameRate() const;
  QString statusText() const;
  QPushButton* playButton() { return m_play; }

 signals:
  /// Play pressed: the folder's frames from the loaded one at frameRate().
  void playRequested();
  void pauseRequested();
  void stepRequested(int delta);

 private:
  const FramePlayback* m_playback = nullptr;
  std::size_t m_frames = 0;
  QLabel* m_folder;
  QDoubleSpinBox* m_rate;
  QPushButton* m_play;
  QPushButton* m_previous;
  QPushButton* m_next;
  QLabel* m_status;
};

}  // namespace lidarscope::ui
