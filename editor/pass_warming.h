// Kinds of evaluator pass built while the render worker has nothing else to do (DESIGN.md, "Live
// preview": a program per node type, warmed at start-up). A pass's generic program does not
// depend on which of its node's inputs are linked (codegen/pass_plan.h), so a node type's pass as
// the palette adds it covers the links made to it afterwards: a new node's first edits draw at
// once instead of waiting 5-380 ms for llvmpipe to compile and JIT its pass. It does depend on the
// input types, so a type with a type parameter (add, mix) is warmed with each value type. A muted
// node's pass is a choice of the value it passes on (a program per value type and context
// default): warmed muted too.
#pragma once

#include <string>
#include <vector>

#include "codegen/pass_plan.h"
#include "graph/graph.h"
#include "graph/node_registry.h"

namespace editor {

// A graph that shows one node of `type` beside an output reading nothing, and its passes: what
// warming draws for that type.
struct WarmingGraph {
    graph::Graph graph;
    codegen::PassPlan plan;
};
// The node with its inputs at their defaults, as the palette adds it, and for a type with a type
// parameter also with vec3s, then vec2s and vec4s in its parameter's inputs; each also muted; with
// each other value of its enum settings; and with its function inputs linked to constants. None
// for a type that cannot be drawn so (it needs a file, code or links; a group).
std::vector<WarmingGraph> warmingGraphs(const std::string& type, const graph::NodeRegistry& registry);

// The node id warmingGraphs() give their node: the thumbnail its evaluation draws.
constexpr const char* kWarmedNode = "warmed";

}  // namespace editor
