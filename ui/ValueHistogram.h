#pragma once
// A histogram of a continuous colouring's values with the range its palette spans: bars inside
// the range in their colours, those outside (clipped to the ends' colours) in grey. Dragging
// either edge of the range moves it; the release reports the new range once.

#include <QWidget>
#include <utility>
#include <vector>

#include "ui/render/PointColoring.h"

namespace lidarscope::ui {

class ValueHistogram : public QWidget {
  Q_OBJECT
 public:
  explicit ValueHistogram(QWidget* parent = nullptr);

  /// The values (a sample is enough), binned over their finite minimum..maximum.
  void setValues(const std::vector<double>& values);
  void setRange(double low, double high);
  void setPalette(Palette palette);
  /// The finite values' extent (nullopt-like {0, 0} when none).
  std::pair<double, double> extent() const { return {m_min, m_max}; }
  std::pair<double, double> range() const { return {m_low, m_high}; }
  /// Counts per bin (for tests and the tooltip).
  const std::vector<std::size_t>& bins() const { return m_bins; }
  /// The widget's x of a value, and back (pixels inside the plot area).
  double xOf(double value) const;
  double valueAt(double x) const;

  QSize sizeHint() const override { return {240, 70}; }
  QSize minimumSizeHint() const override { return {120, 60}; }

 signals:
  /// A drag of an edge ended with this range.
  void rangeDragged(double low, double high);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  enum class Edge { None, Low, High };
  std::vector<std::size_t> m_bins;
  double m_min = 0.0;
  double m_max = 0.0;
  double m_low = 0.0;
  double m_high = 1.0;
  Palette m_palette = Palette::Viridis;
  Edge m_dragging = Edge::None;
};

}  // namespace lidarscope::ui
