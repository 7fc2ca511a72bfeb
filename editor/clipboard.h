// Copy and paste of nodes as text: a graph file holding just the copied nodes, so that a copy can
// be pasted into another document, another editor, or read by a person.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "graph/commands.h"
#include "graph/graph.h"

namespace editor {

// The nodes `ids` as graph JSON; links to nodes outside the copy are dropped.
std::string copyNodes(const graph::Graph& graph, const std::vector<std::string>& ids);

// A command adding the nodes in `text` to `graph` with their top-left corner at `at`, with fresh
// ids (links among them follow the renaming); their new ids go to *newIds. Nullptr if `text` is
// not a graph.
graph::CommandPtr pasteNodes(const graph::Graph& graph, const std::string& text, std::array<double, 2> at,
                             std::vector<std::string>* newIds);

}  // namespace editor
