// MainWindow: a folder of frames. The next or previous file of the loaded cloud's folder (Page
// Down / Page Up, seen from where the last one was), and the folder played as a sequence of
// frames, each classified on its own as the sensor delivers them.

#include <QFileInfo>

#include "ui/CloudView.h"
#include "ui/FramePlayback.h"
#include "ui/FramesPanel.h"
#include "ui/MainWindow.h"
#include "ui/TaskRunner.h"

namespace lidarscope::ui {

void MainWindow::stepFrame(int delta) {
  if (m_framePlayback) {
    m_framePlayback->step(delta);
    return;
  }
  if (!m_loaded) {
    return;
  }
  const FrameFiles files = framesBeside(m_loaded->path);
  const auto next = static_cast<long long>(files.current) + delta;
  if (files.paths.size() < 2 || next < 0 || next >= static_cast<long long>(files.paths.size())) {
    say(delta > 0 ? tr("The last file of the folder is shown")
                  : tr("The first file of the folder is shown"));
    return;
  }
  openFile(QString::fromStdString(files.paths[static_cast<std::size_t>(next)]), true);
}

bool MainWindow::startFramePlayback(double frameRate) {
  if (m_framePlayback) {
    m_framePlayback->play();
    m_framesPanel->showFrame();
    return true;
  }
  if (!m_loaded) {
    showError(tr("Frames"), tr("Open one frame of the sequence first."));
    return false;
  }
  if (m_tasks->busy()) {
    showError(tr("Frames"), tr("Wait for %1 to finish (or cancel it).").arg(m_tasks->label()));
    return false;
  }
  const core::MixtureModel* mixtures = streamingMixtures(tr("Frames"));
  if (mixtures == nullptr) {
    return false;
  }
  const FrameFiles files = framesBeside(m_loaded->path);
  if (files.paths.size() < 2) {
    showError(tr("Frames"), tr("%1 is the only file of its kind in its folder: nothing to play.")
                                .arg(QFileInfo(QString::fromStdString(m_loaded->path)).fileName()));
    return false;
  }
  stopPlayback();  // one playback at a time
  try {
    m_framePlayback = std::make_unique<FramePlayback>(files.paths, files.current, frameRate,
                                                      m_parameters->analysisSettings(), *mixtures);
  } catch (const std::exception& error) {
    showError(tr("Frames"), QString::fromUtf8(error.what()));
    return false;
  }
  connect(m_framePlayback.get(), &FramePlayback::frameReady, this, &MainWindow::showPlayedFrame);
  connect(m_framePlayback.get(), &FramePlayback::finished, this, [this]() {
    say(tr("Frames: the last of %1 frames shown, %2 late")
            .arg(m_framePlayback->frameCount())
            .arg(m_framePlayback->lateFrames()));
    m_framesPanel->showFrame();
  });
  connect(m_framePlayback.get(), &FramePlayback::failed, this, [this](const QString& message) {
    showError(tr("Frames"), message);
    m_framesPanel->showFrame();
  });
  m_framesPanel->attach(m_framePlayback.get());
  m_framePlayback->play();
  m_framesPanel->showFrame();
  say(tr("Frames: playing %1 frames at %2 Hz%3")
          .arg(files.paths.size())
          .arg(frameRate)
          .arg(streamingNote()));
  return true;
}

void MainWindow::pauseFramePlayback() {
  if (m_framePlayback) {
    m_framePlayback->pause();
    m_framesPanel->showFrame();
  }
}

void MainWindow::stopFramePlayback() {
  m_framesPanel->attach(nullptr);
  m_framePlayback.reset();
}

void MainWindow::showPlayedFrame() {
  // The frame becomes the loaded cloud, seen from the same camera (the file list follows the
  // sequence): pause on it, and Compute, inspect or export it.
  showLoaded(m_framePlayback->frame()->loaded, true);
  recolor(QString::fromStdString(m_loaded->cloud->resultName("class")));
  m_framesPanel->showFrame();
}

}  // namespace lidarscope::ui
