#include "ui/ColorScalePanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/ValueHistogram.h"

namespace lidarscope::ui {

namespace {
QDoubleSpinBox* valueBox() {
  auto* box = new QDoubleSpinBox;
  box->setRange(-1e4, 1e4);  // showColoring sets the values' own; a narrow box by default
  box->setDecimals(3);
  box->setKeyboardTracking(false);  // one edit when the value is typed and left, not per key
  box->setAccelerated(true);
  return box;
}
}  // namespace

ColorScalePanel::ColorScalePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  m_title = new QLabel;
  m_title->setWordWrap(true);
  layout->addWidget(m_title);
  m_histogram = new ValueHistogram;
  layout->addWidget(m_histogram);
  // Compact rows: the dock shares its column with the data browser.
  auto* limits = new QHBoxLayout;
  m_minimum = valueBox();
  m_maximum = valueBox();
  m_minimum->setObjectName("colorMinimum");
  m_maximum->setObjectName("colorMaximum");
  limits->addWidget(new QLabel(tr("From")));
  limits->addWidget(m_minimum, 1);
  limits->addWidget(new QLabel(tr("to")));
  limits->addWidget(m_maximum, 1);
  layout->addLayout(limits);
  auto* buttons = new QHBoxLayout;
  m_palette = new QComboBox;
  m_palette->setObjectName("palette");
  m_palette->setToolTip(tr("The colour map of continuous colourings"));
  for (const Palette palette : kPalettes) {
    m_palette->addItem(QString::fromUtf8(paletteName(palette)), static_cast<int>(palette));
  }
  buttons->addWidget(m_palette, 1);
  m_robust = new QPushButton(tr("2–98 %"));
  m_robust->setToolTip(
      tr("The range from the 2nd to the 98th percentile (the default): a few "
         "far returns do not wash out the colours"));
  m_full = new QPushButton(tr("Full"));
  m_full->setToolTip(tr("The full range: every value inside, nothing clipped"));
  buttons->addWidget(m_robust);
  buttons->addWidget(m_full);
  layout->addLayout(buttons);
  m_clipping = new QLabel;
  m_clipping->setWordWrap(true);
  layout->addWidget(m_clipping);
  layout->addStretch(1);

  connect(m_histogram, &ValueHistogram::rangeDragged, this, &ColorScalePanel::rangeChosen);
  connect(m_minimum, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &ColorScalePanel::emitTypedRange);
  connect(m_maximum, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &ColorScalePanel::emitTypedRange);
  connect(m_robust, &QPushButton::clicked, this, &ColorScalePanel::robustRangeRequested);
  connect(m_full, &QPushButton::clicked, this, [this]() {
    const auto [low, high] = m_histogram->extent();
    if (high > low) {
      emit rangeChosen(low, high);
    }
  });
  connect(m_palette, qOverload<int>(&QComboBox::activated), this,
          [this]() { emit paletteChosen(palette()); });
  clear();
}

void ColorScalePanel::emitTypedRange() {
  if (m_maximum->value() > m_minimum->value()) {
    emit rangeChosen(m_minimum->value(), m_maximum->value());
  }
}

void ColorScalePanel::setContinuous(bool continuous) {
  for (QWidget* widget : std::initializer_list<QWidget*>{m_histogram, m_minimum, m_maximum,
                                                         m_robust, m_full, m_palette}) {
    widget->setEnabled(continuous);
  }
}

void ColorScalePanel::clear() {
  m_title->setText(tr("No cloud"));
  m_histogram->setValues({});
  m_clipping->clear();
  setContinuous(false);
}

void ColorScalePanel::showColoring(const ColorLegend& legend, const std::vector<double>& sample) {
  m_title->setText(QString::fromStdString(legend.title));
  if (legend.categorical) {
    m_histogram->setValues({});
    m_clipping->setText(
        tr("Categories: click an entry of the view's legend to hide or show it "
           "(Edit > Undo takes it back)."));
    setContinuous(false);
    m_histogram->hide();  // an empty plot would look like a broken one
    return;
  }
  setContinuous(true);
  m_histogram->show();
  m_histogram->setValues(sample);
  m_histogram->setRange(legend.min, legend.max);
  m_histogram->setPalette(legend.palette);
  // Steps of a hundredth of the extent, decimals enough to show them.
  const auto [low, high] = m_histogram->extent();
  const double step = high > low ? (high - low) / 100.0 : 0.01;
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step))) + 1, 0, 6);
  for (QDoubleSpinBox* box : {m_minimum, m_maximum}) {
    const QSignalBlocker quiet(box);
    box->setDecimals(decimals);
    box->setSingleStep(step);
    // Room for a range ten times wider than the values span, no more (a narrow box).
    box->setRange(low - 1000.0 * step, high + 1000.0 * step);
  }
  {
    const QSignalBlocker quiet(m_minimum);
    m_minimum->setValue(legend.min);
  }
  {
    const QSignalBlocker quiet(m_maximum);
    m_maximum->setValue(legend.max);
  }
  setPalette(legend.palette);
  // As the legend's swatches: one decimal from 1 % up, two significant digits below.
  const auto percent = [](double fraction) {
    const double value = 100.0 * fraction;
    return value >= 1.0 ? QString::number(value, 'f', 1) : QString::number(value, 'g', 2);
  };
  m_clipping->setText(
      legend.belowFraction + legend.aboveFraction > 0.0
          ? tr("Clipped: %1 % below %2, %3 % above %4, drawn in the ends' colours (values "
               "span %5 … %6)")
                .arg(percent(legend.belowFraction), QString::number(legend.min, 'g', 4),
                     percent(legend.aboveFraction), QString::number(legend.max, 'g', 4),
                     QString::number(low, 'g', 4), QString::number(high, 'g', 4))
          : tr("Nothing clipped: every value is inside the range"));
}

QString ColorScalePanel::clippingText() const { return m_clipping->text(); }

Palette ColorScalePanel::palette() const {
  return static_cast<Palette>(m_palette->currentData().toInt());
}

void ColorScalePanel::setPalette(Palette palette) {
  const QSignalBlocker quiet(m_palette);
  m_palette->setCurrentIndex(m_palette->findData(static_cast<int>(palette)));
  m_histogram->setPalette(palette);
}

}  // namespace lidarscope::ui
