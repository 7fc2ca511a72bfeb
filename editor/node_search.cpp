// Node search popup and node placement.
#include "editor/node_search.h"

#include <algorithm>
#include <cctype>

#include <imgui_stdlib.h>

#include "editor/probe.h"

namespace editor {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

}  // namespace

int acceptingInput(const graph::NodeDefinition& def, graph::ValueType type) {
    graph::Node probeNode;
    probeNode.type = def.type;
    for (size_t i = 0; i < def.inputs.size(); ++i) {
        const graph::PortType& port = def.inputs[i].type;
        // A generic input takes any type: the node's result type follows it.
        if (port.kind == graph::PortType::Kind::Generic) return static_cast<int>(i);
        if (graph::canCoerce(type, graph::resolveSettingType(probeNode, def, port))) return static_cast<int>(i);
    }
    return -1;
}

std::vector<const graph::NodeDefinition*> searchNodes(const graph::NodeRegistry& registry, const std::string& filter,
                                                      const std::optional<PendingLink>& pending) {
    const std::string needle = lower(filter);
    std::vector<const graph::NodeDefinition*> out;
    for (const graph::NodeDefinition* each : registry.everyDefinition()) {
        const graph::NodeDefinition& def = *each;
        if (pending && acceptingInput(def, pending->type) < 0) continue;
        if (!needle.empty() && lower(def.type).find(needle) == std::string::npos &&
            lower(def.category).find(needle) == std::string::npos)
            continue;
        out.push_back(&def);
    }
    // Names that start with the filter first: "mix" before "remix".
    std::stable_sort(out.begin(), out.end(), [&](const graph::NodeDefinition* a, const graph::NodeDefinition* b) {
        return (lower(a->type).rfind(needle, 0) == 0) > (lower(b->type).rfind(needle, 0) == 0);
    });
    return out;
}

graph::CommandPtr placeNode(const graph::Graph& graph, const graph::NodeDefinition& def, std::array<double, 2> pos,
                            const std::optional<PendingLink>& pending, std::string* newId) {
    graph::Node node;
    node.id = graph.uniqueId(def.type);
    node.type = def.type;
    node.pos = pos;
    if (newId) *newId = node.id;
    const std::string id = node.id;
    std::vector<graph::CommandPtr> steps;
    steps.push_back(graph::addNode(std::move(node)));
    if (pending) {
        const int input = acceptingInput(def, pending->type);
        if (input >= 0) steps.push_back(graph::connect(pending->node, pending->output, id, def.inputs[static_cast<size_t>(input)].name));
    }
    return graph::group("add " + def.type, std::move(steps));
}

void NodeSearch::open(ImVec2 gridPos, std::optional<PendingLink> pending) {
    m_requested = true;
    m_gridPos = gridPos;
    m_pending = std::move(pending);
    m_filter.clear();
    m_highlight = 0;
    ++m_generation;
}

graph::CommandPtr NodeSearch::draw(const graph::Graph& graph, const graph::NodeRegistry& registry, std::string* newId) {
    if (m_requested) {
        ImGui::OpenPopup("node_search");
        m_requested = false;
    }
    m_open = ImGui::BeginPopup("node_search");
    if (!m_open) return nullptr;

    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(220);
    // ImGui 1.86 keeps a field's undo stack when the same id is focused again, even though the
    // text was cleared meanwhile: Ctrl+Z then replays edits of the old text and writes out of
    // bounds. A fresh id per opening gives a fresh edit state.
    ImGui::PushID(m_generation);
    ImGui::InputTextWithHint("##filter", m_pending ? "nodes taking this link" : "search nodes", &m_filter);
    ImGui::PopID();
    probe::recordItem("search/filter");
    const std::vector<const graph::NodeDefinition*> matches = searchNodes(registry, m_filter, m_pending);
    const int before = m_highlight;
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_DownArrow))) ++m_highlight;
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_UpArrow))) --m_highlight;
    m_highlight = std::clamp(m_highlight, 0, std::max(0, static_cast<int>(matches.size()) - 1));

    const graph::NodeDefinition* chosen = nullptr;
    const bool enter = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
                       ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter));
    if (enter && !matches.empty()) chosen = matches[static_cast<size_t>(m_highlight)];
    ImGui::BeginChild("matches", ImVec2(260, 240));
    std::string category;
    for (size_t i = 0; i < matches.size(); ++i) {
        if (m_filter.empty() && matches[i]->category != category) {
            category = matches[i]->category;
            ImGui::TextDisabled("%s", category.c_str());
        }
        const bool highlighted = static_cast<int>(i) == m_highlight;
        if (ImGui::Selectable(matches[i]->type.c_str(), highlighted)) chosen = matches[i];
        if (highlighted && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", matches[i]->doc.c_str());
        if (highlighted && m_highlight != before) ImGui::SetScrollHereY();
    }
    if (matches.empty()) ImGui::TextDisabled("no node matches");
    ImGui::EndChild();

    graph::CommandPtr command;
    if (chosen) {
        command = placeNode(graph, *chosen, {m_gridPos.x, m_gridPos.y}, m_pending, newId);
        ImGui::CloseCurrentPopup();
    }
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return command;
}

}  // namespace editor
