// Kinds of evaluator pass built while the render worker has nothing else to do (DESIGN.md, "Live
// preview": a program per node type, warmed at start-up). A pass's program does not depend on
// which of its node's inputs are linked (codegen/pass_plan.h), so a node type's kind as the
// palette adds it covers the links made to it afterwards: a new node's first edits draw at once
// instead of waiting 5-380 ms for llvmpipe to compile and JIT its pass.
#pragma once

#include <optional>
#include <string>

#include "codegen/pass_plan.h"
#include "graph/graph.h"
#include "graph/node_registry.h"

namespace editor {

// A graph that shows one node of `type` with its inputs at their defaults, as the palette adds it,
// beside an output reading nothing: what warming draws for that type. Nothing for a type that
// cannot be drawn so (it needs a file, code or links; a group).
struct WarmingGraph {
    graph::Graph graph;
    codegen::PassPlan plan;
};
std::optional<WarmingGraph> warmingGraph(const std::string& type, const graph::NodeRegistry& registry);

// The node id warmingGraph() gives its node: the thumbnail its evaluation draws.
constexpr const char* kWarmedNode = "warmed";

}  // namespace editor
