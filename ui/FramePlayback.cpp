#include "ui/FramePlayback.h"

#include <QtConcurrent/QtConcurrent>
#include <algorithm>
#include <chrono>
#include <filesystem>

#include "core/classify/VoxelClasses.h"
#include "core/common/Error.h"
#include "core/io/CloudIo.h"

namespace lidarscope::ui {

FrameFiles framesBeside(const std::string& path) {
  namespace fs = std::filesystem;
  FrameFiles files;
  const fs::path file(path);
  std::error_code error;
  for (fs::directory_iterator entry(file.parent_path().empty() ? "." : file.parent_path(), error),
       end;
       !error && entry != end; entry.increment(error)) {
    if (entry->is_regular_file(error) && entry->path().extension() == file.extension()) {
      files.paths.push_back(entry->path().string());
    }
  }
  std::sort(files.paths.begin(), files.paths.end());
  const auto found = std::find_if(files.paths.begin(), files.paths.end(),
                                  [&](const auto& p) { return fs::equivalent(p, file, error); });
  files.current =
      found == files.paths.end() ? 0 : static_cast<std::size_t>(found - files.paths.begin());
  return files;
}

FramePlayback::FramePlayback(std::vector<std::string> frames, std::size_t first, double frameRate,
                             const core::AnalysisSettings& settings, core::MixtureModel model,
                             QObject* parent)
    : QObject(parent),
      m_frames(std::move(frames)),
      m_first(first),
      m_frameRate(frameRate),
      m_settings(settings),
      m_model(std::move(model)) {
  if (m_frames.empty()) {
    throw core::ParameterError("no frames to play");
  }
  if (!(m_frameRate > 0.0)) {
    throw core::ParameterError("the frame rate must be above 0 Hz");
  }
  m_player = std::make_unique<core::FramePlayer>(m_settings, m_model);
  m_timer.setInterval(10);
  connect(&m_timer, &QTimer::timeout, this, &FramePlayback::tick);
  connect(&m_watcher, &QFutureWatcher<QString>::finished, this, &FramePlayback::onDone);
}

FramePlayback::~FramePlayback() { m_watcher.waitForFinished(); }

void FramePlayback::play() {
  m_playing = true;
  m_late = 0;
  m_played = 0;
  const std::size_t next = !m_frame ? std::min(m_first, m_frames.size() - 1)
                           : m_frame->index + 1 < m_frames.size() ? m_frame->index + 1
                                                                  : 0;
  start(next);
  m_timer.start();
}

void FramePlayback::pause() {
  m_playing = false;
  m_timer.stop();
}

void FramePlayback::showFrame(std::size_t index) {
  pause();
  start(std::min(index, m_frames.size() - 1));
}

void FramePlayback::step(int delta) {
  const auto shown = static_cast<long long>(m_frame ? m_frame->index : 0);
  const long long last = static_cast<long long>(m_frames.size()) - 1;
  showFrame(static_cast<std::size_t>(std::clamp(shown + delta, 0LL, last)));
}

void FramePlayback::tick() {
  // The next frame is due one period after the last was shown (and no earlier than it is done).
  if (!m_playing || busy() || !m_frame || m_wanted) {
    return;
  }
  if (static_cast<double>(m_sinceFrame.elapsed()) * m_frameRate < 1000.0) {
    return;
  }
  if (m_frame->index + 1 >= m_frames.size()) {
    pause();
    emit finished();
    return;
  }
  start(m_frame->index + 1);
}

void FramePlayback::start(std::size_t index) {
  if (busy()) {
    m_wanted = index;  // after the running frame
    return;
  }
  m_next = PlayedFrame{};
  m_next.index = index;
  m_next.loaded.path = m_frames[index];
  m_sinceFrame.start();
  m_watcher.setFuture(QtConcurrent::run([this]() -> QString {
    try {
      const auto started = std::chrono::steady_clock::now();
      core::io::ReadResult read = core::io::readCloud(m_next.loaded.path);
      m_next.readSeconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      m_next.timing = m_player->play(read.cloud);
      core::attachClassesToPoints(m_player->run().grid(), m_player->classes(), read.cloud);
      m_next.loaded.droppedNonFinite = read.report.droppedNonFinite;
      m_next.loaded.cloud = std::make_shared<const core::PointCloud>(std::move(read.cloud));
      return {};
    } catch (const std::exception& error) {
      return QString::fromUtf8(error.what());
    }
  }));
}

void FramePlayback::onDone() {
  const QString error = m_watcher.result();
  if (!error.isEmpty()) {
    pause();
    m_wanted.reset();
    emit failed(error);
    return;
  }
  m_frame = std::move(m_next);
  ++m_played;
  m_late += m_frame->timing.seconds * m_frameRate > 1.0 ? 1 : 0;
  emit frameReady();
  if (const std::optional<std::size_t> wanted = std::exchange(m_wanted, std::nullopt)) {
    start(*wanted);
  }
}

}  // namespace lidarscope::ui
