#pragma once
// One undoable edit of the Parameters panel (Edit > Undo): the panel's values before and after.
// A bad radius or threshold is one Ctrl+Z away from the values that worked.

#include <QUndoCommand>

#include "ui/ParametersPanel.h"

namespace lidarscope::ui {

class ParameterChange : public QUndoCommand {
 public:
  /// `shown` tracks the values the panel holds now; the edit has already been made.
  ParameterChange(ParametersPanel* panel, ParametersPanel::State before,
                  ParametersPanel::State after, ParametersPanel::State* shown);
  void undo() override;
  void redo() override;

 private:
  ParametersPanel* m_panel;
  ParametersPanel::State m_before;
  ParametersPanel::State m_after;
  ParametersPanel::State* m_shown;
  bool m_made = true;  // the first redo() (QUndoStack::push) finds the edit made
};

}  // namespace lidarscope::ui
