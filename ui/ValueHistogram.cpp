#include "ui/ValueHistogram.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <limits>

namespace lidarscope::ui {

namespace {
constexpr std::size_t kBins = 80;
constexpr int kMargin = 6;           // pixels left and right of the bars, room for the handles
constexpr double kGrabPixels = 8.0;  // how near an edge a press grabs it
}  // namespace

ValueHistogram::ValueHistogram(QWidget* parent) : QWidget(parent) {
  setMouseTracking(false);
  setToolTip(
      tr("Values of the colouring (counts on a log scale); drag an edge of the coloured "
         "range to change it. Grey bars are clipped to the palette's ends."));
}

void ValueHistogram::setValues(const std::vector<double>& values) {
  m_bins.assign(kBins, 0);
  m_min = std::numeric_limits<double>::infinity();
  m_max = -std::numeric_limits<double>::infinity();
  for (const double value : values) {
    if (std::isfinite(value)) {
      m_min = std::min(m_min, value);
      m_max = std::max(m_max, value);
    }
  }
  if (!(m_max >= m_min)) {
    m_min = m_max = 0.0;
    update();
    return;
  }
  const double span = m_max > m_min ? m_max - m_min : 1.0;
  for (const double value : values) {
    if (std::isfinite(value)) {
      const auto bin = static_cast<std::size_t>((value - m_min) / span * kBins);
      ++m_bins[std::min(bin, kBins - 1)];
    }
  }
  update();
}

void ValueHistogram::setRange(double low, double high) {
  m_low = low;
  m_high = high;
  update();
}

void ValueHistogram::setPalette(Palette palette) {
  m_palette = palette;
  update();
}

double ValueHistogram::xOf(double value) const {
  const double span = m_max > m_min ? m_max - m_min : 1.0;
  return kMargin + (value - m_min) / span * (width() - 2 * kMargin);
}

double ValueHistogram::valueAt(double x) const {
  const double span = m_max > m_min ? m_max - m_min : 1.0;
  return m_min + (x - kMargin) / std::max(1, width() - 2 * kMargin) * span;
}

void ValueHistogram::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  if (m_bins.empty()) {
    return;
  }
  const auto top = static_cast<double>(*std::max_element(m_bins.begin(), m_bins.end()));
  const double logTop = std::log1p(std::max(1.0, top));
  const double plotWidth = width() - 2 * kMargin;
  const double span = m_max > m_min ? m_max - m_min : 1.0;
  for (std::size_t b = 0; b < m_bins.size(); ++b) {
    if (m_bins[b] == 0) {
      continue;
    }
    const double centre = m_min + (static_cast<double>(b) + 0.5) / kBins * span;
    const double barHeight = std::log1p(static_cast<double>(m_bins[b])) / logTop * (height() - 4);
    QColor color(150, 150, 150);
    if (centre >= m_low && centre <= m_high) {
      const Rgb rgb = colorMap((centre - m_low) / std::max(1e-12, m_high - m_low), m_palette);
      color = QColor(rgb[0], rgb[1], rgb[2]);
    }
    const QRectF bar(kMargin + plotWidth * static_cast<double>(b) / kBins, height() - barHeight,
                     plotWidth / kBins + 0.5, barHeight);
    painter.fillRect(bar, color);
  }
  painter.setPen(QPen(palette().text().color(), 1.5));
  for (const double edge : {m_low, m_high}) {
    const double x = std::clamp(xOf(edge), 0.0, static_cast<double>(width() - 1));
    painter.drawLine(QPointF(x, 0), QPointF(x, height()));
  }
}

void ValueHistogram::mousePressEvent(QMouseEvent* event) {
  const double x = event->localPos().x();
  const double toLow = std::abs(x - xOf(m_low));
  const double toHigh = std::abs(x - xOf(m_high));
  m_dragging = Edge::None;
  if (std::min(toLow, toHigh) <= kGrabPixels) {
    m_dragging = toLow <= toHigh ? Edge::Low : Edge::High;
  }
}

void ValueHistogram::mouseMoveEvent(QMouseEvent* event) {
  if (m_dragging == Edge::None) {
    return;
  }
  const double value = valueAt(event->localPos().x());
  // The edges never cross: a range keeps a hundredth of the values' extent at least.
  const double gap = std::max(1e-9, (m_max - m_min) / 100.0);
  if (m_dragging == Edge::Low) {
    m_low = std::min(value, m_high - gap);
  } else {
    m_high = std::max(value, m_low + gap);
  }
  update();
}

void ValueHistogram::mouseReleaseEvent(QMouseEvent* event) {
  if (m_dragging == Edge::None) {
    return;
  }
  mouseMoveEvent(event);
  m_dragging = Edge::None;
  emit rangeDragged(m_low, m_high);
}

}  // namespace lidarscope::ui
