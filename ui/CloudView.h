#pragma once
// The 3-D view: a QVTKOpenGLNativeWidget showing a CloudScene, with point picking (click) and
// screenshots at any resolution rendered by the same scene. Above the point budget the scene's
// level of detail follows the camera: once it has rested (no frame for a moment) the view
// selects the points it needs and draws again.

#include <QVTKOpenGLNativeWidget.h>

#include <QMouseEvent>
#include <QTimer>
#include <memory>
#include <optional>

#include "ui/render/CloudScene.h"
#include "ui/render/OffscreenRender.h"

namespace lidarscope::ui {

class CloudView : public QVTKOpenGLNativeWidget {
  Q_OBJECT
 public:
  explicit CloudView(QWidget* parent = nullptr);
  ~CloudView() override;

  CloudScene& scene() { return m_scene; }
  /// Re-renders after scene changes (with the level of detail for the current camera).
  void refresh();
  /// The scene at width x height, offscreen (independent of the window's size), its points and
  /// legend text scaled by the image's width over the view's; `transparent` leaves the background
  /// out. Throws on bad size.
  void saveScreenshot(const std::string& path, int imageWidth, int imageHeight,
                      bool transparent = false);
  /// The window's own frame times: `frames` orbit steps of 5 degrees, each drawn in this widget
  /// and shown (the drawn points kept, as during a drag), then as many steps each refined as at
  /// rest (selection, upload, frame). Medians; refineSeconds 0 when nothing is selected by view.
  OrbitTiming measureOrbit(int frames);

 signals:
  /// A click picked this point (index into the cloud shown), or nothing.
  void pointPicked(std::optional<std::size_t> index);
  /// The drawn points changed (scene().drawnPointCount(), detailComplete()).
  void detailChanged();
  /// A right click: the point under it (or nothing), and where to show a menu.
  void contextMenuRequested(std::optional<std::size_t> point, const QPoint& globalPosition);
  /// A click on an entry of the points' legend (its index in scene().legend().categories).
  void legendEntryClicked(std::size_t entry);
  /// A drag moved the points' legend (to scene().legendPosition()).
  void legendMoved();

 protected:
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  /// Drags are drawn at the pace frames take: the moves that queue while a frame draws are merged
  /// into the last one (VTK rotates by the distance from the previous position), so the view
  /// stops where the mouse is released instead of catching up for seconds.
  bool event(QEvent* event) override;

 private:
  /// The cloud point drawn under `position` (widget pixels), if any.
  std::optional<std::size_t> pointAt(const QPoint& position);
  /// Selects the points for the current camera; true when the drawing changed.
  bool updateDetail();
  /// Hands the last merged drag move to VTK.
  void deliverPendingMove();
  /// A press, drag or release on the legend (moved by a drag, an entry clicked); true when the
  /// event was the legend's, which VTK then never sees (no rotation).
  bool legendEvent(QEvent* event);
  /// `position` (widget pixels) in the scene's viewport pixels, origin bottom left.
  std::pair<int, int> viewportPixel(const QPoint& position) const;

  CloudScene m_scene;
  QPoint m_pressPosition;
  std::unique_ptr<QMouseEvent> m_pendingMove;  // the drag's latest move, not yet drawn
  std::optional<QPoint> m_legendPress;         // a press on the legend, until its release
  QPoint m_legendLast;                         // where the legend's drag was last drawn
  bool m_legendDragged = false;
  QTimer m_restTimer;  // restarted by every frame; fires once the camera has rested
};

}  // namespace lidarscope::ui
