#pragma once
// A sequence of frames played in the window: one cloud file per frame (a folder of KITTI sweeps),
// each read, voxelized, featured and classified on a worker while the last one is shown, at the
// sensor's frame rate (or stepped by hand). What the CLI's `playback FRAME... --frame-rate HZ`
// measures, watched: the frame's classes, how long it took, how many frames were late.

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QTimer>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/classify/MixtureClassifier.h"
#include "core/cloud/PointCloud.h"
#include "core/playback/Playback.h"
#include "ui/Analysis.h"

namespace lidarscope::ui {

/// The cloud files beside `path` with its extension, in name order (the frames of a sequence),
/// and the index of `path` among them; empty when the folder cannot be read.
struct FrameFiles {
  std::vector<std::string> paths;
  std::size_t current = 0;
};
FrameFiles framesBeside(const std::string& path);

/// One played frame, built by the worker and read on the GUI thread.
struct PlayedFrame {
  std::size_t index = 0;
  LoadedCloud loaded;        ///< the file's points, with the classifier's class field added
  core::FrameTiming timing;  ///< voxelize + support + features + classes
  double readSeconds = 0.0;
};

class FramePlayback : public QObject {
  Q_OBJECT
 public:
  /// Plays from frame `first`. Throws ParameterError for no frames, a rate not above 0 or bad
  /// settings.
  FramePlayback(std::vector<std::string> frames, std::size_t first, double frameRate,
                const core::AnalysisSettings& settings, core::MixtureModel model,
                QObject* parent = nullptr);
  /// Stops the worker and waits for it.
  ~FramePlayback() override;

  /// Plays from the frame after the one shown (the first frame before any is shown; from the
  /// start after the last).
  void play();
  void pause();
  bool playing() const { return m_playing; }
  /// Shows frame `index` (clamped), pausing; the next frame() is that one.
  void showFrame(std::size_t index);
  /// One frame forward (delta 1) or back (-1) from the one shown, pausing.
  void step(int delta);
  std::size_t frameCount() const { return m_frames.size(); }
  double frameRate() const { return m_frameRate; }
  /// The last frame shown; nullopt before the first is ready.
  const std::optional<PlayedFrame>& frame() const { return m_frame; }
  /// Frames whose classification took longer than the time between frames.
  std::size_t lateFrames() const { return m_late; }
  std::size_t playedFrames() const { return m_played; }
  /// A frame is being read or classified.
  bool busy() const { return m_watcher.isRunning(); }

 signals:
  void frameReady();
  /// The last frame of a play() was shown.
  void finished();
  void failed(const QString& message);

 private:
  void tick();
  void start(std::size_t index);
  void onDone();

  std::vector<std::string> m_frames;
  std::size_t m_first;
  double m_frameRate;
  core::AnalysisSettings m_settings;
  core::MixtureModel m_model;
  std::unique_ptr<core::FramePlayer> m_player;  // used by one worker job at a time
  QFutureWatcher<QString> m_watcher;            // the worker's error, empty on success
  PlayedFrame m_next;                           // written by the worker
  std::optional<PlayedFrame> m_frame;
  std::optional<std::size_t> m_wanted;  // a frame asked for while the worker ran
  QTimer m_timer;
  QElapsedTimer m_sinceFrame;
  bool m_playing = false;
  std::size_t m_late = 0;
  std::size_t m_played = 0;
};

}  // namespace lidarscope::ui
