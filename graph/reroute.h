// Links through reroute nodes (Blender's Shift+right-drag across links, or a double-click on one):
// the link's path changes, not what it carries.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "graph/commands.h"

namespace graph {

// A link to pass through a reroute: the input it ends in, and where on the canvas it was crossed.
struct RerouteCrossing {
    std::string node;
    std::string input;
    std::array<double, 2> at{0.0, 0.0};  // the reroute node's position if it is the only one of its source
};

// One new reroute node per source output among the crossed links, at the mean of their points,
// and each of those links passing through it (source -> reroute.in, reroute.out -> the input).
// Crossings of inputs that hold no link are left out. One undo step; null if none is a link.
// The new nodes' ids go to *newIds when given.
CommandPtr insertReroutes(const Graph& graph, const std::vector<RerouteCrossing>& crossings, std::vector<std::string>* newIds);

}  // namespace graph
