// Edit merging keyed on ImGui's item id and activation.
#include "editor/edit_tracker.h"

#include <imgui_internal.h>  // GetItemID() is internal in 1.86

namespace editor {

bool EditTracker::changed(bool widgetChanged, bool* merge) {
    const ImGuiID id = ImGui::GetItemID();
    if (ImGui::IsItemActivated() && id == m_item) m_item = 0;  // pressed again: a new step
    if (!widgetChanged) return false;
    *merge = id != 0 && id == m_item;
    m_item = id;
    return true;
}

}  // namespace editor
