// Preview panel: draws only when the graph, the scene or the size changed (llvmpipe frames cost).
#include "editor/preview_panel.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "editor/probe.h"
#include "graph/commands.h"
#include "render/image_output.h"

namespace editor {

namespace {

render::RenderSettings settingsFor(const graph::Graph& graph, int size, int samples) {
    render::RenderSettings settings;
    settings.width = settings.height = size;
    settings.samples = samples;
    settings.detail = graph.preview.detail == "coarse" ? render::MeshDetail::Coarse : render::MeshDetail::Fine;
    return settings;
}

const char* kLightTypes[] = {"point", "directional", "spot"};

}  // namespace

void PreviewPanel::update(const Document& document, const graph::NodeRegistry& registry) {
    if (document.revision() == m_programRevision) return;
    m_programRevision = document.revision();
    m_lastChange = m_live.update(document.graph(), registry);
    m_compileMessages.clear();
    m_nodeErrors.clear();
    if (!m_live.ok()) return;
    // A cache hit unless the graph's shape changed; errors are cached too, so this is cheap.
    render::ProgramError error;
    if (m_renderer.programs().get(m_live.program(), &error)) return;
    for (const render::ShaderMessage& message : error.messages) {
        if (!message.error) continue;
        m_compileMessages.push_back(message);
        std::string& text = m_nodeErrors[message.node];
        text += (text.empty() ? "" : "\n") + message.text;
    }
}

void PreviewPanel::render(const Document& document, int size) {
    if (document.revision() == m_drawnRevision && size == m_drawnSize) return;
    m_drawnRevision = document.revision();
    m_drawnSize = size;
    m_drawnOk = false;
    m_renderError.clear();
    if (!m_live.ok() || !m_compileMessages.empty()) return;
    const graph::Graph& graph = document.graph();
    m_drawnOk = m_renderer.draw(m_live.program(), graph.preview, settingsFor(graph, size, 4), &m_renderError);
    if (m_drawnOk) m_display.encode(m_renderer.resolvedTexture(), size, size);
}

void PreviewPanel::draw(Document& document) {
    const float size = std::max(64.0f, std::min(ImGui::GetContentRegionAvail().x, ImGui::GetContentRegionAvail().y - 150.0f));
    drawImage(document, size);
    drawControls(document);
}

void PreviewPanel::drawImage(Document& document, float size) {
    render(document, static_cast<int>(size));
    const ImVec2 min = ImGui::GetCursorScreenPos();
    const ImVec2 max(min.x + size, min.y + size);
    ImGui::InvisibleButton("preview_image", ImVec2(size, size));
    probe::recordItem("preview/image");
    ImDrawList* draw = ImGui::GetWindowDrawList();
    if (m_drawnOk) {
        draw->AddImage(m_display.imguiId(), min, max, flippedUvMin(), flippedUvMax());
    } else {
        if (!m_checker.valid()) m_checker.makeChecker();
        draw->AddImage(m_checker.imguiId(), min, max, ImVec2(0, 0), ImVec2(size / 64.0f, size / 64.0f));
        const char* why = !m_live.ok() ? "graph has errors (see Problems)"
                          : !m_compileMessages.empty() ? "shader does not compile (see Problems)"
                                                       : m_renderError.c_str();
        draw->AddText(ImVec2(min.x + 8, min.y + 8), IM_COL32(255, 255, 255, 255), why);
    }

    graph::Preview preview = document.graph().preview;
    bool changed = false;
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
        const ImVec2 delta = ImGui::GetIO().MouseDelta;
        preview.camera.yaw = std::fmod(preview.camera.yaw - delta.x * 0.5, 360.0);
        preview.camera.pitch = std::clamp(preview.camera.pitch + delta.y * 0.5, -89.0, 89.0);
        changed = delta.x != 0.0f || delta.y != 0.0f;
    }
    if (ImGui::IsItemHovered() && ImGui::GetIO().MouseWheel != 0.0f) {
        preview.camera.distance = std::clamp(preview.camera.distance * std::pow(0.9, ImGui::GetIO().MouseWheel), 1.2, 50.0);
        changed = true;
    }
    bool merge = false;
    if (m_edits.changed(changed, &merge)) document.execute(graph::setPreview(preview), merge);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("drag to orbit, wheel to zoom");
}

void PreviewPanel::drawControls(Document& document) {
    const graph::Graph& graph = document.graph();
    graph::Preview preview = graph.preview;
    bool changed = false, merge = false;
    auto edited = [&](bool widgetChanged) {
        bool m = false;
        if (m_edits.changed(widgetChanged, &m)) {
            changed = true;
            merge = m;
        }
    };

    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
    int mesh = 0;
    const auto& meshes = graph::meshNames();
    for (size_t i = 0; i < meshes.size(); ++i)
        if (meshes[i] == preview.mesh) mesh = static_cast<int>(i);
    const char* meshLabels[] = {"sphere", "plane", "cube", "torus"};
    if (ImGui::Combo("mesh", &mesh, meshLabels, IM_ARRAYSIZE(meshLabels))) {
        preview.mesh = meshLabels[mesh];
        edited(true);
    }
    bool perVertex = graph.shading == graph::Shading::Vertex;
    ImGui::SameLine();
    if (ImGui::Checkbox("per vertex", &perVertex)) {
        document.execute(graph::setShading(perVertex ? graph::Shading::Vertex : graph::Shading::Fragment));
        ImGui::PopItemWidth();
        return;
    }
    bool coarse = preview.detail == "coarse";
    if (ImGui::Checkbox("coarse mesh", &coarse)) {
        preview.detail = coarse ? "coarse" : "fine";
        edited(true);
    }
    float background[3] = {float(preview.background[0]), float(preview.background[1]), float(preview.background[2])};
    ImGui::SameLine();
    edited(ImGui::ColorEdit3("background", background, ImGuiColorEditFlags_NoInputs));
    for (int i = 0; i < 3; ++i) preview.background[i] = background[i];

    for (size_t i = 0; i < preview.lights.size(); ++i) {
        graph::Light& light = preview.lights[i];
        ImGui::PushID(static_cast<int>(i));
        int type = static_cast<int>(light.type);
        ImGui::SetNextItemWidth(90);
        if (ImGui::Combo("##type", &type, kLightTypes, IM_ARRAYSIZE(kLightTypes))) {
            light.type = static_cast<graph::LightType>(type);
            edited(true);
        }
        float colour[3] = {float(light.color[0]), float(light.color[1]), float(light.color[2])};
        ImGui::SameLine();
        edited(ImGui::ColorEdit3("##colour", colour, ImGuiColorEditFlags_NoInputs));
        for (int c = 0; c < 3; ++c) light.color[c] = colour[c];
        float intensity = float(light.intensity);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(60);
        edited(ImGui::DragFloat("##intensity", &intensity, 0.01f, 0.0f, 10.0f, "%.2f"));
        light.intensity = intensity;
        ImGui::SameLine();
        const bool remove = ImGui::SmallButton("x");
        graph::Vec3d& vector = light.type == graph::LightType::Directional ? light.direction : light.position;
        float v[3] = {float(vector[0]), float(vector[1]), float(vector[2])};
        edited(ImGui::DragFloat3(light.type == graph::LightType::Directional ? "direction" : "position", v, 0.05f));
        for (int c = 0; c < 3; ++c) vector[c] = v[c];
        ImGui::PopID();
        if (remove) {
            preview.lights.erase(preview.lights.begin() + static_cast<long>(i));
            edited(true);
            break;
        }
    }
    if (preview.lights.size() < 4 && ImGui::SmallButton("add light")) {
        preview.lights.push_back(graph::Light{});
        edited(true);
    }
    ImGui::PopItemWidth();
    if (changed) document.execute(graph::setPreview(preview), merge);
}

bool PreviewPanel::exportImage(const Document& document, const std::string& path, int size, std::string* error) {
    if (!m_live.ok()) {
        if (error) *error = "the graph has errors; see the Problems panel";
        return false;
    }
    const graph::Graph& graph = document.graph();
    std::optional<render::Image> image = m_renderer.render(m_live.program(), graph.preview, settingsFor(graph, size, 4), error);
    m_drawnRevision = ~0ull;  // the renderer's target now has another size
    return image && render::writeImage(path, *image, error);
}

}  // namespace editor
