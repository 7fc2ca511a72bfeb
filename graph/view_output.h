// The graph as the editor's preview shows it while one node's output is viewed (Ctrl+Shift+click,
// as Blender's Node Wrangler does with a Viewer node): the output node shows that value as its
// colour, unlit. A value the preview shows, never an edit: the document keeps its own graph.
#pragma once

#include <optional>
#include <string>

#include "graph/graph.h"
#include "graph/node_registry.h"

namespace graph {

// `graph` with its output node's first input linked from `viewed` and its other inputs at their
// defaults (opaque), so the picture is the value itself: a float as grey, a vec2 as red and green,
// a vec4's colour without its alpha, as the thumbnails show them. Null, with *why, when `viewed`
// is not an output of a node of the graph, or the graph has no output node to show it with.
std::optional<Graph> viewingOutput(const Graph& graph, const NodeRegistry& registry, const Link& viewed, std::string* why);

}  // namespace graph
