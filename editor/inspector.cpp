// Inspector widgets, one per input or setting kind, from the node definition alone.
#include "editor/inspector.h"

#include <algorithm>
#include <filesystem>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "editor/imgui_values.h"
#include "editor/probe.h"
#include "graph/commands.h"
#include "graph/validate.h"

namespace editor {

namespace {

// How many components a constant of this input has.
int constantSize(const graph::Node& node, const graph::NodeDefinition& def, const graph::InputDef& input,
                 const graph::Value* current) {
    switch (input.type.kind) {
        case graph::PortType::Kind::Fixed: return graph::componentCount(input.type.fixed);
        case graph::PortType::Kind::FromSetting: return graph::componentCount(graph::resolveSettingType(node, def, input.type));
        case graph::PortType::Kind::Generic: return current ? current->size : input.defaultValue.size;
    }
    return 1;
}

}  // namespace

void Inspector::draw(const EditScope& scope, const graph::NodeRegistry& registry, const std::string& id) {
    const graph::Node* node = scope.graph.find(id);
    if (!node) {
        ImGui::TextDisabled("select a node to edit it");
        return;
    }
    const graph::NodeDefinition* def = registry.resolve(*node);
    ImGui::Text("%s", node->id.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("%s", node->type.c_str());
    if (!def) {
        ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "unknown node type");
        return;
    }
    if (!def->doc.empty()) ImGui::TextWrapped("%s", def->doc.c_str());
    ImGui::Separator();
    // Copies: an edit changes the graph while these widgets still read it.
    const graph::Node current = *node;
    const graph::NodeDefinition definition = *def;
    ImGui::PushItemWidth(-90.0f);
    for (const graph::InputDef& input : definition.inputs) drawInput(scope, current, definition, input);
    if (!definition.settings.empty()) ImGui::Separator();
    for (const graph::SettingDef& setting : definition.settings) drawSetting(scope, current, setting);
    ImGui::PopItemWidth();

    if (std::optional<std::string> chosen = m_fileDialog.draw()) {
        const size_t slash = m_fileDialogTarget.find('/');
        const std::string nodeId = m_fileDialogTarget.substr(0, slash), name = m_fileDialogTarget.substr(slash + 1);
        scope.execute(graph::setSetting(nodeId, name, graph::Json(graph::storedPath(scope.graph, *chosen))), false);
    }
}

void Inspector::drawFrame(Document& document, const std::string& id) {
    const graph::Frame* found = document.graph().findFrame(id);
    if (!found) {
        ImGui::TextDisabled("select a node to edit it");
        return;
    }
    graph::Frame frame = *found;  // a copy: an edit changes the graph while the widgets read it
    ImGui::Text("%s", frame.id.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("frame");
    ImGui::Separator();
    ImGui::PushItemWidth(-90.0f);
    // Typing a label or dragging in the colour picker is one undo step, until the widget is left.
    std::string edited;
    if (ImGui::InputText("label", &frame.label)) edited = "label";
    const bool labelActive = ImGui::IsItemActive();
    float colour[3] = {static_cast<float>(frame.color[0]), static_cast<float>(frame.color[1]), static_cast<float>(frame.color[2])};
    if (ImGui::ColorEdit3("colour", colour)) {
        frame.color = {colour[0], colour[1], colour[2]};
        edited = "colour";
    }
    const bool colourActive = ImGui::IsItemActive();
    if (!edited.empty()) {
        document.execute(graph::setFrame(frame), m_frameEdit == frame.id + "/" + edited);
        m_frameEdit = frame.id + "/" + edited;
    } else if (!labelActive && !colourActive) {
        m_frameEdit.clear();
    }
    ImGui::PopItemWidth();
    probe::recordItem("inspector/frame/" + frame.id);
}

void Inspector::drawInput(const EditScope& scope, const graph::Node& node, const graph::NodeDefinition& def,
                          const graph::InputDef& input) {
    ImGui::PushID(input.name.c_str());
    const graph::InputValue* value = node.input(input.name);
    if (const graph::Link* link = value ? graph::asLink(*value) : nullptr) {
        ImGui::Text("%s", input.name.c_str());
        ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.35f);
        ImGui::TextDisabled("<- %s.%s", link->node.c_str(), link->output.c_str());
        ImGui::SameLine();
        if (ImGui::SmallButton("unlink")) scope.execute(graph::disconnect(node.id, input.name), false);
        ImGui::PopID();
        return;
    }
    if (!value && !input.contextDefault.empty()) {
        ImGui::Text("%s", input.name.c_str());
        ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.35f);
        ImGui::TextDisabled("(%s)", input.contextDefault.c_str());
        ImGui::SameLine();
        if (ImGui::SmallButton("set")) {
            graph::Value v = input.defaultValue;
            v.size = constantSize(node, def, input, nullptr);
            scope.execute(graph::setInput(node.id, input.name, graph::InputValue(v)), false);
        }
        ImGui::PopID();
        return;
    }
    const graph::Value* constant = value ? graph::asConstant(*value) : nullptr;
    graph::Value shown = constant ? *constant : input.defaultValue;
    shown.size = std::clamp(constantSize(node, def, input, constant), 1, 4);
    float f[4] = {float(shown.v[0]), float(shown.v[1]), float(shown.v[2]), float(shown.v[3])};
    const float lo = input.min ? float(*input.min) : 0.0f, hi = input.max ? float(*input.max) : 0.0f;
    const float speed = (input.min && input.max) ? std::max(0.001f, (hi - lo) / 200.0f) : 0.01f;
    bool changed = false;
    const char* label = input.name.c_str();
    if (input.isColor && shown.size == 3) changed = ImGui::ColorEdit3(label, f, ImGuiColorEditFlags_Float);
    else if (input.isColor && shown.size == 4) changed = ImGui::ColorEdit4(label, f, ImGuiColorEditFlags_Float);
    else if (shown.size == 1) changed = ImGui::DragFloat(label, f, speed, lo, hi, "%.3f");
    else changed = ImGui::DragScalarN(label, ImGuiDataType_Float, f, shown.size, speed, input.min ? &lo : nullptr, input.max ? &hi : nullptr, "%.3f");
    probe::recordItem("inspector/" + input.name);
    if (ImGui::IsItemHovered() && !input.doc.empty()) ImGui::SetTooltip("%s", input.doc.c_str());
    bool merge = false;
    if (m_edits.changed(changed, &merge)) {
        for (int i = 0; i < shown.size; ++i) shown.v[static_cast<size_t>(i)] = fromWidget(f[i]);
        scope.execute(graph::setInput(node.id, input.name, graph::InputValue(shown)), merge);
    }
    ImGui::PopID();
}

void Inspector::drawSetting(const EditScope& scope, const graph::Node& node, const graph::SettingDef& setting) {
    ImGui::PushID(setting.name.c_str());
    const graph::Json* stored = node.setting(setting.name);
    const std::string value = stored && stored->is_string() ? stored->get<std::string>() : setting.defaultValue;
    switch (setting.kind) {
    case graph::SettingDef::Kind::Enum:
        if (ImGui::BeginCombo(setting.name.c_str(), value.c_str())) {
            for (const std::string& option : setting.values)
                if (ImGui::Selectable(option.c_str(), option == value) && option != value)
                    scope.execute(graph::setSetting(node.id, setting.name, graph::Json(option)), false);
            ImGui::EndCombo();
        }
        break;
    case graph::SettingDef::Kind::File: {
        std::string text = value;
        ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - 30.0f);
        if (ImGui::InputText("##file", &text, ImGuiInputTextFlags_EnterReturnsTrue))
            scope.execute(graph::setSetting(node.id, setting.name, graph::Json(text)), false);
        ImGui::SameLine();
        if (ImGui::Button("...")) {
            m_fileDialogTarget = node.id + "/" + setting.name;
            const std::filesystem::path current = graph::resolvePath(scope.graph, value);
            m_fileDialog.open("Choose texture", current.has_parent_path() ? current.parent_path() : std::filesystem::current_path(),
                              {".png", ".jpg", ".jpeg", ".tif", ".tiff", ".exr", ".hdr", ".tga", ".bmp"}, false);
        }
        ImGui::SameLine();
        ImGui::Text("%s", setting.name.c_str());
        if (!value.empty()) {
            const graph::Json* colorspace = node.setting("colorspace");
            drawTextureThumbnail(graph::resolvePath(scope.graph, value).string(),
                                 colorspace && colorspace->is_string() ? colorspace->get<std::string>() : "srgb");
        }
        break;
    }
    case graph::SettingDef::Kind::String: {
        // Multi-line (custom GLSL); applied when the field is left, so every keystroke does not recompile.
        std::string text = value;
        ImGui::TextUnformatted(setting.name.c_str());
        ImGui::InputTextMultiline("##text", &text, ImVec2(-1.0f, ImGui::GetTextLineHeight() * 8));
        if (ImGui::IsItemDeactivatedAfterEdit()) scope.execute(graph::setSetting(node.id, setting.name, graph::Json(text)), false);
        break;
    }
    }
    if (ImGui::IsItemHovered() && !setting.doc.empty()) ImGui::SetTooltip("%s", setting.doc.c_str());
    ImGui::PopID();
}

void Inspector::drawTextureThumbnail(const std::string& path, const std::string& colorspace) {
    const TexturePreview* preview = m_textures.get(path, colorspace);
    if (!preview) {
        ImGui::TextDisabled("reading %s...", std::filesystem::path(path).filename().string().c_str());
        return;
    }
    if (!preview->error.empty()) {
        ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", preview->error.c_str());
        return;
    }
    if (m_thumbnailOf != preview) {
        m_thumbnailOf = preview;
        m_thumbnail.upload(preview->rgba.data(), preview->previewWidth, preview->previewHeight);
    }
    const float scale = float(TexturePreview::kSize) / float(std::max(preview->previewWidth, preview->previewHeight));
    ImGui::Image(m_thumbnail.imguiId(), ImVec2(preview->previewWidth * scale, preview->previewHeight * scale), flippedUvMin(),
                 flippedUvMax());
    probe::recordItem("inspector/texture_thumbnail");
    ImGui::SameLine();
    ImGui::TextDisabled("%d x %d\n%d levels", preview->width, preview->height, preview->levels);
}

}  // namespace editor
