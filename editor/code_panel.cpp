// GLSL panel.
#include "editor/code_panel.h"

#include <imgui.h>

namespace editor {

bool CodePanel::draw(const codegen::Program* program) {
    if (!program) {
        ImGui::TextDisabled("the graph does not generate GLSL; see Problems");
        return false;
    }
    ImGui::RadioButton("fragment", &m_stage, 1);
    ImGui::SameLine();
    ImGui::RadioButton("vertex", &m_stage, 0);
    ImGui::SameLine();
    const std::string& source = m_stage ? program->fragmentSource : program->vertexSource;
    if (ImGui::SmallButton("copy")) ImGui::SetClipboardText(source.c_str());
    ImGui::SameLine();
    const bool exportRequested = ImGui::SmallButton("export .frag/.vert");
    ImGui::SameLine();
    ImGui::TextDisabled("GLSL %d, %d uniforms, %d samplers", program->glslVersion, int(program->uniforms.size()),
                        int(program->samplers.size()));
    ImGui::BeginChild("source", ImVec2(0, 0), true, ImGuiWindowFlags_HorizontalScrollbar | ImGuiWindowFlags_NoNavInputs);  // Tab is the editor's
    ImGui::TextUnformatted(source.c_str(), source.c_str() + source.size());
    ImGui::EndChild();
    return exportRequested;
}

}  // namespace editor
