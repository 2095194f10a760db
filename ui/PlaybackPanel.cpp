#include "ui/PlaybackPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include "ui/PlaybackController.h"

namespace lidarscope::ui {

const std::vector<double>& PlaybackPanel::speeds() {
  static const std::vector<double> values = {0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 0.0};
  return values;
}

PlaybackPanel::PlaybackPanel(QWidget* parent)
    : QWidget(parent),
      m_start(new QPushButton(tr("Start"))),
      m_rate(new QSpinBox),
      m_method(new QComboBox),
      m_adaptive(new QCheckBox(tr("adaptive chunks"))),
      m_play(new QPushButton(tr("Play"))),
      m_stop(new QPushButton(tr("Stop"))),
      m_speed(new QComboBox),
      m_seek(new QSlider(Qt::Horizontal)),
      m_status(new QLabel(tr("Analysis > Play back streams the cloud in acquisition order"))) {
  for (const double speed : speeds()) {
    m_speed->addItem(speed > 0.0 ? tr("%1x sensor rate").arg(speed) : tr("as fast as possible"));
  }
  m_speed->setCurrentIndex(2);
  m_rate->setRange(1000, 10000000);
  m_rate->setSingleStep(10000);
  m_rate->setValue(100000);
  m_rate->setSuffix(tr(" points/s"));
  m_rate->setToolTip(tr("The sensor rate played at 1x (Lalonde et al.'s ladar: 100,000 points/s)"));
  // The names the CLI and the Parameters panel use; what each does in its tool tip.
  for (const auto method : core::supportMethods(true)) {
    m_method->addItem(QString::fromStdString(std::string(core::methodName(method))),
                      static_cast<int>(method));
    m_method->setItemData(m_method->count() - 1,
                          QString::fromStdString(std::string(core::methodSummary(method))),
                          Qt::ToolTipRole);
  }
  m_method->setToolTip(tr("How the dirty voxels' support sums are brought up to date"));
  m_adaptive->setToolTip(
      tr("Each update takes every point that arrived while the previous one ran (at least 1,000), "
         "as a live system drains its backlog; off: fixed chunks of 1,000 points queue up"));
  m_start->setToolTip(tr("Stream the loaded cloud in acquisition order (F8)"));
  m_play->setToolTip(tr("Play or pause the stream (Space in the panel)"));
  m_stop->setToolTip(tr("End the playback and show the whole cloud again"));
  m_seek->setToolTip(tr(
      "Drag to jump: forward streams there as fast as possible, backward replays from the start"));
  m_status->setWordWrap(true);
  // Room for the four lines of figures, so that the dock never clips the last one.
  m_status->setMinimumHeight(4 * m_status->fontMetrics().lineSpacing() + 4);
  auto* setup = new QHBoxLayout;
  setup->addWidget(m_start);
  setup->addWidget(m_rate);
  setup->addWidget(m_method);
  setup->addWidget(m_adaptive);
  auto* controls = new QHBoxLayout;
  controls->addWidget(m_play);
  controls->addWidget(m_stop);
  controls->addWidget(m_speed);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(setup);
  layout->addLayout(controls);
  layout->addWidget(m_seek);
  layout->addWidget(m_status);
  layout->addStretch(1);
  connect(m_play, &QPushButton::clicked, this, [this]() {
    if (m_controller == nullptr) return;
    if (m_controller->playing()) {
      m_controller->pause();
    } else {
      m_controller->play();
    }
    showFrame();
  });
  connect(m_stop, &QPushButton::clicked, this, &PlaybackPanel::stopRequested);
  connect(m_start, &QPushButton::clicked, this, &PlaybackPanel::startRequested);
  connect(m_speed, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int index) {
    if (m_controller != nullptr && index >= 0)
      m_controller->setSpeed(speeds()[static_cast<std::size_t>(index)]);
  });
  // Seek when the slider is let go (or moved by keys), not on every pixel of a drag.
  connect(m_seek, &QSlider::sliderReleased, this, [this]() {
    if (m_controller != nullptr) m_controller->seek(static_cast<std::size_t>(m_seek->value()));
  });
  connect(m_seek, &QSlider::actionTriggered, this, [this](int action) {
    if (m_controller != nullptr && action != QAbstractSlider::SliderMove) {
      m_controller->seek(static_cast<std::size_t>(m_seek->sliderPosition()));
    }
  });
  attach(nullptr);
}

void PlaybackPanel::attach(PlaybackController* controller) {
  m_controller = controller;
  for (QWidget* w : std::initializer_list<QWidget*>{m_play, m_stop, m_speed, m_seek}) {
    w->setEnabled(controller != nullptr);
  }
  for (QWidget* w : std::initializer_list<QWidget*>{m_start, m_rate, m_method, m_adaptive}) {
    w->setEnabled(controller == nullptr);
  }
  if (controller != nullptr) {
    m_seek->setRange(0, static_cast<int>(controller->cloud().size()));
    controller->setSpeed(speeds()[static_cast<std::size_t>(std::max(0, m_speed->currentIndex()))]);
    showFrame();
  }
}

void PlaybackPanel::showFrame() {
  if (m_controller == nullptr) return;
  const PlaybackFrame& f = m_controller->frame();
  m_play->setText(m_controller->playing() ? tr("Pause") : tr("Play"));
  if (!m_seek->isSliderDown()) {
    const QSignalBlocker block(m_seek);
    m_seek->setValue(static_cast<int>(f.position));
  }
  m_status->setText(
      tr("%1 of %2 points (sensor time %3 s)\n%4 voxels, %5 classified\n"
         "latency t50 %6 ms, t90 %7 ms\n"
         "keeps up with %8 points/s; largest chunk %9")
          .arg(f.position)
          .arg(f.total)
          .arg(f.simulatedSeconds, 0, 'f', 2)
          .arg(f.voxels)
          .arg(f.classifiedVoxels)
          .arg(1000.0 * f.t50, 0, 'f', 1)
          .arg(1000.0 * f.t90, 0, 'f', 1)
          .arg(f.computeSeconds > 0.0 ? static_cast<double>(f.position) / f.computeSeconds : 0.0, 0,
               'g', 3)
          .arg(f.largestChunk));
}

QString PlaybackPanel::statusText() const { return m_status->text(); }

double PlaybackPanel::rate() const { return m_rate->value(); }

bool PlaybackPanel::adaptiveChunks() const { return m_adaptive->isChecked(); }

core::SupportMethod PlaybackPanel::method() const {
  return static_cast<core::SupportMethod>(m_method->currentData().toInt());
}

}  // namespace lidarscope::ui
