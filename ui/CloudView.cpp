#include "ui/CloudView.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPointPicker.h>
#include <vtkRenderer.h>

#include <QContextMenuEvent>
#include <QMouseEvent>
#include <algorithm>
#include <chrono>
#include <utility>
#include <vector>

#include "core/common/Error.h"
#include "core/common/Quantiles.h"

namespace lidarscope::ui {

CloudView::CloudView(QWidget* parent) : QVTKOpenGLNativeWidget(parent) {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  // No multisampling: points gain nothing from it, and Mesa's software rasteriser draws every
  // sample (VTK's default, 8, made each frame almost three times as slow).
  window->SetMultiSamples(0);
  setRenderWindow(window);
  m_scene.addTo(renderWindow());
  setMinimumSize(320, 240);
  // After the last frame of an interaction (a drag, a wheel step), refine for where it stopped.
  constexpr int kRestMilliseconds = 200;
  m_restTimer.setSingleShot(true);
  m_restTimer.setInterval(kRestMilliseconds);
  connect(&m_restTimer, &QTimer::timeout, this, [this]() {
    if (updateDetail()) {
      renderWindow()->Render();
    }
  });
  vtkNew<vtkCallbackCommand> frameDrawn;
  frameDrawn->SetClientData(&m_restTimer);
  frameDrawn->SetCallback(
      [](vtkObject*, unsigned long, void* timer, void*) { static_cast<QTimer*>(timer)->start(); });
  renderWindow()->AddObserver(vtkCommand::EndEvent, frameDrawn);
}

CloudView::~CloudView() { renderWindow()->RemoveAllObservers(); }

bool CloudView::updateDetail() {
  const qreal ratio = devicePixelRatioF();
  const bool changed =
      m_scene.updateDetail(static_cast<int>(width() * ratio), static_cast<int>(height() * ratio));
  if (changed) {
    emit detailChanged();
  }
  return changed;
}

void CloudView::refresh() {
  if (!updateDetail()) {
    emit detailChanged();  // the scene itself may have changed what is drawn (a new cloud)
  }
  renderWindow()->Render();
}

void CloudView::saveScreenshot(const std::string& path, int imageWidth, int imageHeight,
                               bool transparent) {
  // The renderer belongs to one window at a time: lend it to the offscreen one, then take it back.
  m_scene.removeFrom(renderWindow());
  // Points and legend as large in the picture as on screen: a 2x image gets 2x points and text,
  // not faint dots and a postage-stamp legend.
  const float onScreen = m_scene.pointSize();
  const double viewWidth = std::max(1.0, width() * devicePixelRatioF());
  const double scale = static_cast<double>(imageWidth) / viewWidth;
  m_scene.setPointSize(static_cast<float>(std::clamp(onScreen * scale, 1.0, 64.0)));
  m_scene.setLegendScale(std::clamp(scale, 0.5, 16.0));
  const auto restore = [&]() {
    m_scene.setPointSize(onScreen);
    m_scene.setLegendScale(1.0);
    m_scene.addTo(renderWindow());
  };
  try {
    writePng(renderOffscreen(m_scene, imageWidth, imageHeight, transparent), path);
  } catch (...) {
    restore();
    throw;
  }
  restore();
  refresh();
}

OrbitTiming CloudView::measureOrbit(int frames) {
  if (frames < 1) {
    throw core::ParameterError("frames must be at least 1");
  }
  vtkCamera* camera = m_scene.renderer()->GetActiveCamera();
  const auto drawnSeconds = [this](auto&& change) {
    const auto start = std::chrono::steady_clock::now();
    change();
    renderWindow()->Render();
    renderWindow()->WaitForCompletion();
    repaint();  // Qt composes the frame into the window now, not at the next event
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  refresh();
  std::vector<double> frameTimes;
  for (int f = 0; f < frames; ++f) {
    frameTimes.push_back(drawnSeconds([camera]() { camera->Azimuth(5.0); }));
  }
  std::vector<double> refineTimes;
  bool refined = true;
  for (int f = 0; f < frames && refined; ++f) {
    const double seconds = drawnSeconds([&]() {
      camera->Azimuth(5.0);
      refined = updateDetail();
    });
    if (refined) {
      refineTimes.push_back(seconds);
    }
  }
  m_restTimer.stop();
  OrbitTiming timing;
  timing.frameSeconds = core::quantiles(frameTimes).median;
  timing.refineSeconds = core::quantiles(refineTimes).median;
  return timing;
}

std::pair<int, int> CloudView::viewportPixel(const QPoint& position) const {
  const qreal ratio = devicePixelRatioF();
  return {static_cast<int>(position.x() * ratio),
          static_cast<int>((height() - position.y()) * ratio)};
}

bool CloudView::legendEvent(QEvent* event) {
  const auto* mouse = static_cast<QMouseEvent*>(event);
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      const auto [x, y] = viewportPixel(mouse->pos());
      if (mouse->button() != Qt::LeftButton || !m_scene.legendCovers(x, y)) {
        return false;
      }
      m_legendPress = mouse->pos();
      m_legendLast = mouse->pos();
      m_legendDragged = false;
      return true;
    }
    case QEvent::MouseMove: {
      if (!m_legendPress) {
        // Over the legend the cursor says it can be clicked and moved.
        const auto [x, y] = viewportPixel(mouse->pos());
        setCursor(m_scene.legendCovers(x, y) ? Qt::PointingHandCursor : Qt::ArrowCursor);
        return false;
      }
      if ((mouse->pos() - *m_legendPress).manhattanLength() > 3) {
        m_legendDragged = true;
      }
      if (m_legendDragged) {
        const qreal ratio = devicePixelRatioF();
        const QPoint step = mouse->pos() - m_legendLast;
        m_scene.moveLegend(static_cast<int>(step.x() * ratio), static_cast<int>(-step.y() * ratio));
        m_legendLast = mouse->pos();
        renderWindow()->Render();
      }
      return true;
    }
    case QEvent::MouseButtonRelease: {
      if (!m_legendPress || mouse->button() != Qt::LeftButton) {
        return m_legendPress.has_value();
      }
      const QPoint press = *std::exchange(m_legendPress, std::nullopt);
      if (m_legendDragged) {
        emit legendMoved();
      } else {
        const auto [x, y] = viewportPixel(press);
        if (const std::optional<std::size_t> entry = m_scene.legendEntryAt(x, y)) {
          emit legendEntryClicked(*entry);
        }
      }
      return true;
    }
    default:
      return false;
  }
}

bool CloudView::event(QEvent* event) {
  const QEvent::Type type = event->type();
  if ((type == QEvent::MouseButtonPress || type == QEvent::MouseMove ||
       type == QEvent::MouseButtonRelease) &&
      legendEvent(event)) {
    return true;
  }
  if (type == QEvent::MouseMove) {
    const auto* move = static_cast<QMouseEvent*>(event);
    if (move->buttons() != Qt::NoButton) {
      const bool posted = m_pendingMove != nullptr;
      m_pendingMove = std::make_unique<QMouseEvent>(
          QEvent::MouseMove, move->localPos(), move->windowPos(), move->screenPos(), move->button(),
          move->buttons(), move->modifiers());
      if (!posted) {
        // Runs once the moves already queued have been merged: they are handled before timers.
        QTimer::singleShot(0, this, &CloudView::deliverPendingMove);
      }
      return true;
    }
  } else if (type == QEvent::MouseButtonRelease) {
    deliverPendingMove();  // the release rotates no further than the last move
  }
  return QVTKOpenGLNativeWidget::event(event);
}

void CloudView::deliverPendingMove() {
  if (const std::unique_ptr<QMouseEvent> move = std::move(m_pendingMove)) {
    QVTKOpenGLNativeWidget::event(move.get());
  }
}

void CloudView::mousePressEvent(QMouseEvent* event) {
  m_pressPosition = event->pos();
  QVTKOpenGLNativeWidget::mousePressEvent(event);
}

std::optional<std::size_t> CloudView::pointAt(const QPoint& position) {
  if (m_scene.pointCount() == 0) {
    return std::nullopt;
  }
  vtkNew<vtkPointPicker> picker;
  picker->SetTolerance(0.005);
  const auto [x, y] = viewportPixel(position);
  if (picker->Pick(x, y, 0, m_scene.renderer()) != 0 && picker->GetPointId() >= 0) {
    return m_scene.cloudIndex(static_cast<std::size_t>(picker->GetPointId()));
  }
  return std::nullopt;
}

void CloudView::mouseReleaseEvent(QMouseEvent* event) {
  QVTKOpenGLNativeWidget::mouseReleaseEvent(event);
  // A click, not the end of a rotation.
  if (event->button() != Qt::LeftButton || (event->pos() - m_pressPosition).manhattanLength() > 3 ||
      m_scene.pointCount() == 0) {
    return;
  }
  emit pointPicked(pointAt(event->pos()));
}

void CloudView::contextMenuEvent(QContextMenuEvent* event) {
  emit contextMenuRequested(pointAt(event->pos()), event->globalPos());
}

}  // namespace lidarscope::ui
