#pragma once
// The 3-D view: a QVTKOpenGLNativeWidget showing a CloudScene, with point picking (click) and
// screenshots at any resolution rendered by the same scene.

#include <QVTKOpenGLNativeWidget.h>

#include <optional>

#include "ui/render/CloudScene.h"

namespace lidarscope::ui {

class CloudView : public QVTKOpenGLNativeWidget {
  Q_OBJECT
 public:
  explicit CloudView(QWidget* parent = nullptr);
  ~CloudView() override;

  CloudScene& scene() { return m_scene; }
  /// Re-renders after scene changes.
  void refresh();
  /// The scene at width x height, offscreen (independent of the window's size). Throws on bad size.
  void saveScreenshot(const std::string& path, int width, int height);

 signals:
  /// A click picked this point (index into the cloud shown), or nothing.
  void pointPicked(std::optional<std::size_t> index);

 protected:
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  CloudScene m_scene;
  QPoint m_pressPosition;
};

}  // namespace lidarscope::ui
