// Turns widget changes into undo steps: every change of a value while its widget stays held
// (a slider drag, a colour drag) merges into one step; a new press starts a new one.
#pragma once

#include <imgui.h>

namespace editor {

class EditTracker {
public:
    // Call right after a widget with what it returned. True when it changed; then *merge says
    // whether the change continues the previous one (History::execute's merge flag).
    bool changed(bool widgetChanged, bool* merge);

private:
    ImGuiID m_item = 0;  // the widget whose edit the last undo step holds
};

}  // namespace editor
