// The add-node search popup (Shift+A, Tab, or a link dropped on empty canvas): type to filter the
// catalogue, Enter or click places the node; with a pending link, only nodes that accept it show.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "graph/commands.h"
#include "graph/node_registry.h"
#include "graph/validate.h"

namespace editor {

// A link being dragged from an output that the new node should take.
struct PendingLink {
    std::string node;
    std::string output;
    graph::ValueType type = graph::ValueType::Float;
};

// The first input of `def` that a link of `type` may go into, or -1.
int acceptingInput(const graph::NodeDefinition& def, graph::ValueType type);

// Catalogue entries matching `filter` (case-insensitive substring of type or category), and
// accepting `pending` when given; in catalogue order.
std::vector<const graph::NodeDefinition*> searchNodes(const graph::NodeRegistry& registry, const std::string& filter,
                                                      const std::optional<PendingLink>& pending);

// A new node of `def` at `pos` in `graph` (fresh id from the type name), plus the link if any.
graph::CommandPtr placeNode(const graph::Graph& graph, const graph::NodeDefinition& def, std::array<double, 2> pos,
                            const std::optional<PendingLink>& pending, std::string* newId);

class NodeSearch {
public:
    // Opens the popup at the mouse; the node will be placed at `gridPos`.
    void open(ImVec2 gridPos, std::optional<PendingLink> pending = std::nullopt);
    // Draws the popup if open; returns the command that places the chosen node, and its id.
    graph::CommandPtr draw(const graph::Graph& graph, const graph::NodeRegistry& registry, std::string* newId);
    bool isOpen() const { return m_open; }

private:
    bool m_requested = false;
    bool m_open = false;
    ImVec2 m_gridPos;
    std::optional<PendingLink> m_pending;
    std::string m_filter;
    int m_highlight = 0;
    // Counts openings: each gives the filter field a new ImGui id, so ImGui's edit state for the
    // field (its text copy and undo stack) never outlives the text it was made for.
    int m_generation = 0;
};

}  // namespace editor
