#pragma once
// The choices of File > Save screenshot in one dialog: the image size, by default the view's own
// shape scaled (2x by default), with width and height kept in the view's proportions unless the
// user unties them, and a transparent background if asked. The points and the legend's text are
// drawn scaled with the image (CloudView::saveScreenshot), so a large picture does not look faint.

#include <QDialog>
#include <QSize>

class QCheckBox;
class QDoubleSpinBox;
class QSpinBox;

namespace lidarscope::ui {

class ScreenshotDialog : public QDialog {
  Q_OBJECT
 public:
  /// `view`: the view's size in pixels, the shape and scale the image starts from.
  explicit ScreenshotDialog(QSize view, QWidget* parent = nullptr);
  QSize imageSize() const;
  QSpinBox* widthBox() const { return m_width; }
  QSpinBox* heightBox() const { return m_height; }
  QDoubleSpinBox* scaleBox() const { return m_scale; }
  /// The background left out (a PNG with alpha), for figures laid over a page or a slide.
  bool transparent() const;
  QCheckBox* transparentBox() const { return m_transparent; }

 private:
  void followScale();

  QSize m_view;
  QDoubleSpinBox* m_scale;
  QSpinBox* m_width;
  QSpinBox* m_height;
  QCheckBox* m_keepShape;
  QCheckBox* m_transparent;
  bool m_updating = false;
};

}  // namespace lidarscope::ui
