#include "ui/VisibilityChange.h"

#include <utility>

namespace lidarscope::ui {

VisibilityChange::VisibilityChange(const QString& text, bool shown, std::function<void(bool)> show)
    : QUndoCommand(text), m_shown(shown), m_show(std::move(show)) {}

}  // namespace lidarscope::ui
