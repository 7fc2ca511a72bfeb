// Problems panel.
#include "editor/problems_panel.h"

#include <imgui.h>

namespace editor {

std::string drawProblems(const std::vector<graph::Diagnostic>& diagnostics, const std::vector<render::ShaderMessage>& compile,
                         const std::string& renderError) {
    std::string clicked;
    if (diagnostics.empty() && compile.empty() && renderError.empty()) {
        ImGui::TextDisabled("no problems");
        return clicked;
    }
    const ImVec4 red(1.0f, 0.45f, 0.45f, 1.0f), yellow(1.0f, 0.85f, 0.4f, 1.0f);
    int row = 0;
    for (const graph::Diagnostic& d : diagnostics) {
        ImGui::PushID(row++);
        ImGui::PushStyleColor(ImGuiCol_Text, d.severity == graph::Severity::Error ? red : yellow);
        const std::string text = (d.severity == graph::Severity::Error ? "error: " : "warning: ") + d.message;
        if (ImGui::Selectable(text.c_str())) clicked = d.node;
        ImGui::PopStyleColor();
        ImGui::PopID();
    }
    for (const render::ShaderMessage& m : compile) {
        ImGui::PushID(row++);
        ImGui::PushStyleColor(ImGuiCol_Text, red);
        if (ImGui::Selectable(m.message().c_str())) clicked = m.node;
        ImGui::PopStyleColor();
        ImGui::PopID();
    }
    if (!renderError.empty()) ImGui::TextColored(red, "render: %s", renderError.c_str());
    return clicked;
}

}  // namespace editor
