#pragma once
// Live playback in the window: a core PlaybackSession stepped by a worker thread at the chosen
// speed (a multiple of the sensor rate, or as fast as possible), with pause and seek. Each step
// ends in a frame (the points that have arrived, their classes as colours, the latency curve so
// far) that the window draws; the GUI thread never waits for the engine.

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QTimer>
#include <memory>
#include <optional>

#include "core/playback/Playback.h"
#include "ui/plots/Plot.h"
#include "ui/render/PointColoring.h"

namespace lidarscope::ui {

/// What the window shows after a step: built by the worker, read on the GUI thread.
struct PlaybackFrame {
  std::size_t position = 0;  ///< points arrived
  std::size_t total = 0;
  double simulatedSeconds = 0.0;  ///< sensor time of the last classification
  std::size_t voxels = 0;
  std::size_t classifiedVoxels = 0;
  double t50 = 0.0;  ///< seconds
  double t90 = 0.0;
  double computeSeconds = 0.0;
  std::size_t largestChunk = 0;  ///< points
  PointColors colors;            ///< every point of the cloud; those not yet arrived are not drawn
  Plot latency;                  ///< cumulative % of voxels classified against latency
};

class PlaybackController : public QObject {
  Q_OBJECT
 public:
  /// `options.rate` is the sensor rate played at speed 1. Throws ParameterError for bad options.
  PlaybackController(std::shared_ptr<const core::PointCloud> cloud,
                     const core::PlaybackOptions& options, core::MixtureModel model,
                     QObject* parent = nullptr);
  /// Stops the worker and waits for it.
  ~PlaybackController() override;

  void play();
  void pause();
  bool playing() const { return m_playing; }
  /// Multiple of the sensor rate; 0 plays as fast as the engine goes.
  void setSpeed(double speed) { m_speed = speed; }
  double speed() const { return m_speed; }
  /// Jumps to `points` arrived: forward by streaming there as fast as possible, backward by
  /// replaying from the start (the classes depend on everything before).
  void seek(std::size_t points);
  /// A step or seek is running on the worker, or its frame has not been taken in yet.
  bool busy() const { return m_working; }
  const PlaybackFrame& frame() const { return m_frame; }
  const core::PointCloud& cloud() const { return *m_cloud; }

 signals:
  /// A new frame() is ready (GUI thread).
  void frameReady();
  /// Every point has arrived.
  void finished();
  void failed(const QString& message);

 private:
  void tick();
  /// Runs the session on the worker up to `target` points (or for one time slice when `timed`).
  void startWork(std::size_t target, bool restart, bool timed);
  void onWorkDone();

  std::shared_ptr<const core::PointCloud> m_cloud;
  core::PlaybackOptions m_options;
  core::MixtureModel m_model;
  std::unique_ptr<core::PlaybackSession> m_session;
  QTimer m_timer;
  QElapsedTimer m_sinceTick;
  QFutureWatcher<QString> m_watcher;  // the worker's error, empty on success
  core::CancelToken m_stop;
  std::optional<std::size_t> m_pendingSeek;  // asked for while the worker ran
  PlaybackFrame m_frame;
  PlaybackFrame m_next;  // written by the worker
  bool m_playing = false;
  // Set when a step starts, cleared when onWorkDone has taken its frame: a finished future whose
  // signal is still queued must not be replaced by the next step (its frame and overshoot would
  // be lost).
  bool m_working = false;
  double m_speed = 1.0;
  double m_owed = 0.0;       // points due at the current speed that have not been streamed yet
  std::size_t m_target = 0;  // what the running step was asked to reach (paced steps)
};

}  // namespace lidarscope::ui
