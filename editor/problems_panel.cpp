// Problems panel.
#include "editor/problems_panel.h"

#include <imgui.h>

#include "editor/probe.h"

namespace editor {

std::vector<Problem> collectProblems(const std::vector<graph::Diagnostic>& diagnostics,
                                     const std::vector<render::ShaderMessage>& compile, const std::string& renderError) {
    std::vector<Problem> problems;
    for (const graph::Diagnostic& d : diagnostics) {
        const bool error = d.severity == graph::Severity::Error;
        problems.push_back({error, (error ? "error: " : "warning: ") + d.message, d.node});
    }
    for (const render::ShaderMessage& m : compile) problems.push_back({true, m.message(), m.node});
    if (!renderError.empty()) problems.push_back({true, "render: " + renderError, ""});
    return problems;
}

std::string drawProblems(const std::vector<Problem>& problems) {
    std::string clicked;
    if (problems.empty()) {
        ImGui::TextDisabled("no problems");
        return clicked;
    }
    const ImVec4 red(1.0f, 0.45f, 0.45f, 1.0f), yellow(1.0f, 0.85f, 0.4f, 1.0f);
    for (size_t i = 0; i < problems.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        ImGui::PushStyleColor(ImGuiCol_Text, problems[i].error ? red : yellow);
        if (ImGui::Selectable(problems[i].text.c_str())) clicked = problems[i].node;
        probe::recordItem("problems/" + std::to_string(i));
        ImGui::PopStyleColor();
        ImGui::PopID();
    }
    return clicked;
}

}  // namespace editor
