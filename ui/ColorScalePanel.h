#pragma once
// The colour scale of a continuous colouring (elevation, a feature, the chosen radius): its values'
// histogram with the range the palette spans, the range typed or dragged, back to the 2..98 %
// default or the full extent, the palette, and how much the range clips. A categorical colouring
// (classes, labels) shows how to filter its categories instead.

#include <QWidget>
#include <utility>
#include <vector>

#include "ui/render/PointColoring.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace lidarscope::ui {

class ValueHistogram;

class ColorScalePanel : public QWidget {
  Q_OBJECT
 public:
  explicit ColorScalePanel(QWidget* parent = nullptr);

  /// The colouring shown: its legend (range, palette, clipped fractions) and, when continuous, a
  /// sample of its values for the histogram.
  void showColoring(const ColorLegend& legend, const std::vector<double>& sample);
  /// No cloud.
  void clear();
  Palette palette() const;
  void setPalette(Palette palette);

  // For tests.
  ValueHistogram& histogram() { return *m_histogram; }
  QDoubleSpinBox* minimumBox() { return m_minimum; }
  QDoubleSpinBox* maximumBox() { return m_maximum; }
  QComboBox* paletteBox() { return m_palette; }
  QPushButton* robustButton() { return m_robust; }
  QPushButton* fullButton() { return m_full; }
  QString clippingText() const;

 signals:
  /// A finished edit of the range (typed, dragged, or Full range).
  void rangeChosen(double low, double high);
  /// Back to the 2nd..98th percentile.
  void robustRangeRequested();
  void paletteChosen(Palette palette);

 private:
  void setContinuous(bool continuous);
  void emitTypedRange();

  QLabel* m_title;
  ValueHistogram* m_histogram;
  QDoubleSpinBox* m_minimum;
  QDoubleSpinBox* m_maximum;
  QPushButton* m_robust;
  QPushButton* m_full;
  QComboBox* m_palette;
  QLabel* m_clipping;
};

}  // namespace lidarscope::ui
