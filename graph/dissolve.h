// Dissolving nodes (Blender's Ctrl+X, "delete with reconnect"): the nodes go, and what read them
// reads what they passed on.
#pragma once

#include <string>
#include <vector>

#include "graph/commands.h"
#include "graph/validate.h"

namespace graph {

// Removes nodes `ids` and reconnects each link that read one of their outputs to what that output
// passes on when the node is muted: the link into its first input of the output's type (through
// further dissolved nodes); where there is none (that input is a constant, or no input has the
// type) the reader's input is unlinked and takes its own value. `typing` is validateGraph's of
// `graph`. One undo step. Null with *error if `ids` is empty, names a node the graph lacks, or
// holds the output node.
CommandPtr dissolveNodes(const Graph& graph, const GraphTyping& typing, const std::vector<std::string>& ids,
                         std::string* error);

}  // namespace graph
