#include "ui/PlaybackController.h"

#include <QtConcurrent/QtConcurrent>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/common/Error.h"
#include "ui/plots/PlotBuilders.h"

namespace lidarscope::ui {

namespace {
constexpr int kTickMs = 40;
// As fast as possible: one step streams for this long, then the window draws.
constexpr auto kTimeSlice = std::chrono::milliseconds(60);

void buildFrame(const core::PlaybackSession& session, PlaybackFrame& frame) {
  const core::StreamingClassifier& engine = session.engine();
  frame.position = session.position();
  frame.total = session.cloud().size();
  frame.voxels = engine.grid().voxelCount();
  frame.computeSeconds = session.computeSeconds();
  frame.largestChunk = session.largestChunk();
  std::vector<double> latencies;
  latencies.reserve(session.times().size());
  double lastClassified = 0.0;
  for (const core::VoxelTimes& t : session.times()) {
    if (t.firstClassified >= 0.0) {
      latencies.push_back(1000.0 * (t.firstClassified - t.created));
      lastClassified = std::max(lastClassified, t.lastClassified);
    }
  }
  frame.classifiedVoxels = latencies.size();
  frame.simulatedSeconds = lastClassified;
  frame.t50 = core::latencyQuantile(session.times(), 0.5);
  frame.t90 = core::latencyQuantile(session.times(), 0.9);
  frame.latency = latencyPlot(std::move(latencies), frame.voxels);
  char title[96];
  std::snprintf(title, sizeof title, "Playback latency (t50 %.1f ms, t90 %.1f ms)",
                1000.0 * frame.t50, 1000.0 * frame.t90);
  frame.latency.title = title;
  // Classes of every arrived point from its voxel; the buffer is reused from two frames ago.
  frame.colors.legend = classLegend();
  frame.colors.rgb.resize(3 * frame.total);
  const auto& labels = engine.classes().label;
  const auto& pointVoxel = engine.grid().pointVoxel();
  for (std::size_t p = 0; p < frame.position; ++p) {
    const std::uint32_t v = pointVoxel[p];
    const Rgb c = classColor(v < labels.size() ? labels[v] : core::kUnknownClass);
    std::copy(c.begin(), c.end(), frame.colors.rgb.begin() + static_cast<std::ptrdiff_t>(3 * p));
  }
}
}  // namespace

PlaybackController::PlaybackController(std::shared_ptr<const core::PointCloud> cloud,
                                       const core::PlaybackOptions& options,
                                       core::MixtureModel model, QObject* parent)
    : QObject(parent), m_cloud(std::move(cloud)), m_options(options), m_model(std::move(model)) {
  m_session = std::make_unique<core::PlaybackSession>(*m_cloud, m_options, m_model);
  buildFrame(*m_session, m_frame);
  m_timer.setInterval(kTickMs);
  connect(&m_timer, &QTimer::timeout, this, &PlaybackController::tick);
  connect(&m_watcher, &QFutureWatcher<QString>::finished, this, &PlaybackController::onWorkDone);
}

PlaybackController::~PlaybackController() {
  m_stop.requestCancel();
  m_watcher.waitForFinished();
}

void PlaybackController::play() {
  if (m_session->finished()) {
    seek(0);  // play again from the start
  }
  m_playing = true;
  m_owed = 0.0;
  m_sinceTick.start();
  m_timer.start();
}

void PlaybackController::pause() {
  m_playing = false;
  m_timer.stop();
}

void PlaybackController::seek(std::size_t points) {
  points = std::min(points, m_cloud->size());
  if (busy()) {
    m_pendingSeek = points;
    return;
  }
  startWork(points, points < m_session->position(), false);
}

void PlaybackController::tick() {
  const double elapsed = static_cast<double>(m_sinceTick.restart()) / 1000.0;
  if (busy()) {
    // Falling behind the sensor: what is owed is streamed as fast as possible, at most 1 s of it.
    m_owed = std::min(m_owed + m_speed * m_options.rate * elapsed, m_speed * m_options.rate);
    return;
  }
  if (m_speed <= 0.0 || m_options.rate <= 0.0) {
    startWork(m_cloud->size(), false, true);
    return;
  }
  m_owed += m_speed * m_options.rate * elapsed;
  // Owed may be negative: the last step's whole chunks ran ahead of the rate.
  const std::size_t due = m_owed >= 1.0 ? static_cast<std::size_t>(m_owed) : 0;
  if (due > 0) {
    m_owed -= static_cast<double>(due);
    m_target = m_session->position() + due;
    startWork(m_target, false, false);
  }
}

void PlaybackController::startWork(std::size_t target, bool restart, bool timed) {
  core::PlaybackSession* session = m_session.get();
  if (restart) {
    // The session is idle (no worker runs): replayed in place, its buffers' pages already mapped.
    session->restart(m_options.rate);
  }
  m_working = true;
  m_watcher.setFuture(QtConcurrent::run([this, session, target, timed]() -> QString {
    try {
      core::TaskContext task({}, &m_stop);
      if (timed) {
        const auto start = std::chrono::steady_clock::now();
        while (!session->finished() && std::chrono::steady_clock::now() - start < kTimeSlice) {
          task.checkCancelled();
          session->step();
        }
      } else {
        session->advanceTo(target, task);
      }
      buildFrame(*session, m_next);
      return {};
    } catch (const core::CancelledError&) {
      return QStringLiteral("cancelled");
    } catch (const std::exception& error) {
      return QString::fromUtf8(error.what());
    }
  }));
}

void PlaybackController::onWorkDone() {
  m_working = false;
  const QString error = m_watcher.result();
  if (m_stop.isCancelled()) {
    return;
  }
  if (!error.isEmpty()) {
    pause();
    emit failed(error);
    return;
  }
  std::swap(m_frame, m_next);
  if (m_playing && m_speed > 0.0 && m_frame.position > m_target) {
    // Whole chunks overshoot the points due: take them off what is owed next.
    m_owed -= static_cast<double>(m_frame.position - m_target);
  }
  m_target = 0;
  emit frameReady();
  if (m_pendingSeek) {
    const std::size_t target = *m_pendingSeek;
    m_pendingSeek.reset();
    seek(target);
    return;
  }
  if (m_session->finished() && m_playing) {
    pause();
    emit finished();
  }
}

}  // namespace lidarscope::ui
