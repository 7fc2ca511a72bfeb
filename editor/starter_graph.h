// The graph a new document starts with: a colour shaded by Blinn-Phong into the output.
#pragma once

#include "graph/graph.h"

namespace editor {

graph::Graph starterGraph();

}  // namespace editor
