// "Arrange nodes": a tidy left-to-right layout of the whole graph, as Godot's visual shader editor
// offers. Each node goes in a column by how far it is from the end of the network (the output on
// the right, what feeds it further left), ordered within its column after the nodes it feeds, with
// room for every node's real size (thumbnails included), so that nothing overlaps.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "graph/graph.h"
#include "graph/node_registry.h"

namespace editor {

// Whether the canvas draws a node with its thumbnail (it is taller then).
using ThumbnailShown = std::function<bool(const graph::Node&, const graph::NodeDefinition*)>;

// The new position of every node, in graph order. The graph keeps its top-left corner.
std::vector<std::pair<std::string, std::array<double, 2>>> arrangeNodes(const graph::Graph& graph,
                                                                        const graph::NodeRegistry& registry,
                                                                        const ThumbnailShown& thumbnail);

}  // namespace editor
