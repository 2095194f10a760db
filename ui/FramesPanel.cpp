#include "ui/FramesPanel.h"

#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/FramePlayback.h"

namespace lidarscope::ui {

FramesPanel::FramesPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  m_folder = new QLabel;
  m_folder->setWordWrap(true);
  layout->addWidget(m_folder);
  m_rate = new QDoubleSpinBox;
  m_rate->setRange(0.1, 100.0);
  m_rate->setValue(10.0);  // a spinning lidar's sweep rate (KITTI's HDL-64E)
  m_rate->setSuffix(tr(" Hz"));
  m_rate->setToolTip(
      tr("Frames per second the sensor delivers: a frame classified slower than "
         "this is counted late"));
  // One row: the file list above has the width.
  auto* buttons = new QHBoxLayout;
  m_previous = new QPushButton(QStringLiteral("◀"));
  m_previous->setToolTip(tr("The previous file or frame (Page Up)"));
  m_play = new QPushButton(tr("Play frames"));
  m_play->setObjectName("playFrames");
  m_play->setToolTip(
      tr("Play the folder's files from this one as a sequence of frames, each "
         "classified as the sensor delivers it"));
  m_next = new QPushButton(QStringLiteral("▶"));
  m_next->setToolTip(tr("The next file or frame (Page Down)"));
  for (QPushButton* step : {m_previous, m_next}) {
    step->setMaximumWidth(step->sizeHint().height() * 2);
  }
  buttons->addWidget(m_previous);
  buttons->addWidget(m_play, 1);
  buttons->addWidget(m_next);
  buttons->addWidget(m_rate);
  layout->addLayout(buttons);
  m_status = new QLabel;
  m_status->setWordWrap(true);
  m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(m_status);
  connect(m_play, &QPushButton::clicked, this, [this]() {
    if (m_playback != nullptr && m_playback->playing()) {
      emit pauseRequested();
    } else {
      emit playRequested();
    }
  });
  connect(m_previous, &QPushButton::clicked, this, [this]() { emit stepRequested(-1); });
  connect(m_next, &QPushButton::clicked, this, [this]() { emit stepRequested(1); });
  setFolder(0, QString());
}

void FramesPanel::setFolder(std::size_t frames, const QString& extension) {
  m_frames = frames;
  m_folder->setText(frames > 1 ? tr("Frames: the folder's %1 .%2 files").arg(frames).arg(extension)
                               : tr("Frames: one file of its kind in the folder"));
  const bool playable = frames > 1;
  setVisible(playable);  // a lone file needs no sequence controls: the file list keeps the room
  m_play->setEnabled(playable);
  m_previous->setEnabled(playable);
  m_next->setEnabled(playable);
}

void FramesPanel::attach(const FramePlayback* playback) {
  m_playback = playback;
  showFrame();
}

void FramesPanel::showFrame() {
  const bool playing = m_playback != nullptr && m_playback->playing();
  m_play->setText(playing ? tr("Pause frames") : tr("Play frames"));
  if (m_playback == nullptr || !m_playback->frame()) {
    m_status->clear();
    return;
  }
  const PlayedFrame& frame = *m_playback->frame();
  const QLocale locale;
  m_status->setText(
      tr("Frame %1 of %2: %3, %4 points, %5 voxels classified in %6 ms (read %7 ms); %8 of %9 "
         "frames played took longer than the %10 ms between frames")
          .arg(frame.index + 1)
          .arg(m_playback->frameCount())
          .arg(QFileInfo(QString::fromStdString(frame.loaded.path)).fileName())
          .arg(locale.toString(static_cast<qulonglong>(frame.timing.points)))
          .arg(locale.toString(static_cast<qulonglong>(frame.timing.voxels)))
          .arg(1000.0 * frame.timing.seconds, 0, 'f', 1)
          .arg(1000.0 * frame.readSeconds, 0, 'f', 1)
          .arg(m_playback->lateFrames())
          .arg(m_playback->playedFrames())
          .arg(1000.0 / m_playback->frameRate(), 0, 'f', 0));
}

double FramesPanel::frameRate() const { return m_rate->value(); }

QString FramesPanel::statusText() const { return m_status->text(); }

}  // namespace lidarscope::ui
