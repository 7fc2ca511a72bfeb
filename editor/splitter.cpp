// Pane splitter: an invisible button that follows the mouse while held.
#include "editor/splitter.h"

#include <algorithm>

#include <imgui.h>

namespace editor {

void splitter(const char* id, bool vertical, float thickness, float length, float* size, float sign, float minSize,
              float maxSize) {
    const ImVec2 extent = vertical ? ImVec2(thickness, length) : ImVec2(length, thickness);
    ImGui::InvisibleButton(id, extent);
    const bool hot = ImGui::IsItemActive() || ImGui::IsItemHovered();
    if (hot) ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
    if (ImGui::IsItemActive()) {
        const ImVec2 delta = ImGui::GetIO().MouseDelta;
        *size = std::clamp(*size + sign * (vertical ? delta.x : delta.y), minSize, std::max(minSize, maxSize));
    }
    const ImU32 colour = ImGui::GetColorU32(hot ? ImGuiCol_SeparatorHovered : ImGuiCol_Separator);
    ImGui::GetWindowDrawList()->AddRectFilled(ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), colour);
}

}  // namespace editor
