#pragma once
// One undoable change of what the view shows (a class or label hidden or shown again): Edit >
// Undo takes back a click on the legend, the class buttons or the view's menu.

#include <QUndoCommand>
#include <functional>

namespace lidarscope::ui {

class VisibilityChange : public QUndoCommand {
 public:
  /// `show(shown)` makes the change (`shown`) or takes it back (`!shown`); push() makes it.
  VisibilityChange(const QString& text, bool shown, std::function<void(bool)> show);
  void undo() override { m_show(!m_shown); }
  void redo() override { m_show(m_shown); }

 private:
  bool m_shown;
  std::function<void(bool)> m_show;
};

}  // namespace lidarscope::ui
