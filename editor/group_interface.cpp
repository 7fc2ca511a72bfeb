// The group interface editor (see group_interface.h).
#include "editor/group_interface.h"

#include <algorithm>
#include <array>
#include <optional>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "editor/probe.h"
#include "graph/group_edit.h"

namespace editor {

namespace {

constexpr std::array<graph::ValueType, 4> kTypes = {graph::ValueType::Float, graph::ValueType::Vec2, graph::ValueType::Vec3,
                                                    graph::ValueType::Vec4};

// A name not among `ports`: `base`, "base_2", ...
std::string freeName(const std::vector<graph::GroupPort>& ports, const std::string& base) {
    std::string name = base;
    for (int k = 2; std::any_of(ports.begin(), ports.end(), [&](const graph::GroupPort& p) { return p.name == name; }); ++k)
        name = base + "_" + std::to_string(k);
    return name;
}

}  // namespace

graph::CommandPtr GroupInterfaceEditor::draw(const graph::Graph& graph, const graph::Group& group) {
    ImGui::Text("group \"%s\"", group.name.c_str());
    ImGui::TextDisabled("its interface: the sockets every instance has");
    if (!group.library.empty()) ImGui::TextDisabled("from %s: an edit makes it this file's own", group.library.c_str());
    graph::CommandPtr edit = drawSide(graph, group, true);
    graph::CommandPtr outputs = drawSide(graph, group, false);
    return edit ? std::move(edit) : std::move(outputs);
}

graph::CommandPtr GroupInterfaceEditor::drawSide(const graph::Graph& graph, const graph::Group& group, bool inputs) {
    std::vector<graph::GroupPort> ins = group.inputs, outs = group.outputs;
    std::vector<std::string> inFrom, outFrom;
    for (const auto& p : ins) inFrom.push_back(p.name);
    for (const auto& p : outs) outFrom.push_back(p.name);
    std::vector<graph::GroupPort>& ports = inputs ? ins : outs;
    std::vector<std::string>& from = inputs ? inFrom : outFrom;
    bool changed = false;
    ImGui::PushID(inputs ? "inputs" : "outputs");
    ImGui::Separator();
    ImGui::TextDisabled(inputs ? "inputs" : "outputs");
    for (size_t k = 0; k < ports.size() && !changed; ++k) {
        graph::GroupPort& port = ports[k];
        ImGui::PushID(static_cast<int>(k));
        std::string name = port.name;
        ImGui::SetNextItemWidth(110);
        if (ImGui::InputText("##name", &name, ImGuiInputTextFlags_EnterReturnsTrue) && !name.empty() && name != port.name &&
            name.find('.') == std::string::npos) {
            port.name = name;
            changed = true;
        }
        probe::recordItem(std::string("group_interface/") + (inputs ? "input/" : "output/") + port.name);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(60);
        if (ImGui::BeginCombo("##type", std::string(graph::typeName(port.type)).c_str())) {
            for (graph::ValueType t : kTypes)
                if (ImGui::Selectable(std::string(graph::typeName(t)).c_str(), t == port.type) && t != port.type) {
                    port.type = t;
                    port.defaultValue.size = graph::componentCount(t);
                    changed = true;
                }
            ImGui::EndCombo();
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("^") && k > 0) {
            std::swap(ports[k], ports[k - 1]);
            std::swap(from[k], from[k - 1]);
            changed = true;
        }
        ImGui::SameLine();
        if (!changed && ImGui::SmallButton("v") && k + 1 < ports.size()) {
            std::swap(ports[k], ports[k + 1]);
            std::swap(from[k], from[k + 1]);
            changed = true;
        }
        ImGui::SameLine();
        if (!changed && ImGui::SmallButton("x")) {
            ports.erase(ports.begin() + static_cast<long>(k));
            from.erase(from.begin() + static_cast<long>(k));
            changed = true;
        }
        if (!changed && inputs) {
            std::array<float, 4> value{};
            for (int c = 0; c < port.defaultValue.size; ++c) value[static_cast<size_t>(c)] = static_cast<float>(port.defaultValue.v[static_cast<size_t>(c)]);
            ImGui::SetNextItemWidth(-70);
            if (ImGui::InputScalarN("default", ImGuiDataType_Float, value.data(), graph::componentCount(port.type), nullptr, nullptr,
                                    "%.3f", ImGuiInputTextFlags_EnterReturnsTrue)) {
                for (int c = 0; c < graph::componentCount(port.type); ++c) port.defaultValue.v[static_cast<size_t>(c)] = value[static_cast<size_t>(c)];
                changed = true;
            }
            bool ranged = port.min && port.max;
            if (ImGui::Checkbox("slider range", &ranged)) {
                port.min = ranged ? std::optional<double>(0.0) : std::nullopt;
                port.max = ranged ? std::optional<double>(1.0) : std::nullopt;
                changed = true;
            }
            if (ranged && !changed) {
                std::array<float, 2> range{static_cast<float>(*port.min), static_cast<float>(*port.max)};
                ImGui::SameLine();
                ImGui::SetNextItemWidth(-1);
                if (ImGui::InputFloat2("##range", range.data(), "%.3f", ImGuiInputTextFlags_EnterReturnsTrue)) {
                    port.min = range[0];
                    port.max = range[1];
                    changed = true;
                }
            }
        }
        ImGui::PopID();
    }
    if (!changed && ImGui::SmallButton(inputs ? "add input" : "add output")) {
        graph::GroupPort port;
        port.name = freeName(ports, inputs ? "input" : "output");
        ports.push_back(port);
        from.emplace_back();
        changed = true;
    }
    ImGui::PopID();
    if (!changed) return nullptr;
    std::string error;
    return graph::editGroupInterface(graph, group.name, ins, outs, inFrom, outFrom, &error);
}

}  // namespace editor
