#include "ui/ParameterChange.h"

#include <utility>

namespace lidarscope::ui {

ParameterChange::ParameterChange(ParametersPanel* panel, ParametersPanel::State before,
                                 ParametersPanel::State after, ParametersPanel::State* shown)
    : QUndoCommand(QObject::tr("parameter change")),
      m_panel(panel),
      m_before(std::move(before)),
      m_after(std::move(after)),
      m_shown(shown) {}

void ParameterChange::undo() {
  *m_shown = m_before;
  m_panel->setState(m_before);
}

void ParameterChange::redo() {
  if (std::exchange(m_made, false)) {
    return;
  }
  *m_shown = m_after;
  m_panel->setState(m_after);
}

}  // namespace lidarscope::ui
