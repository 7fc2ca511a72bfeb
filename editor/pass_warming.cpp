#include "editor/pass_warming.h"

namespace editor {

std::optional<WarmingGraph> warmingGraph(const std::string& type, const graph::NodeRegistry& registry) {
    const graph::NodeDefinition* def = registry.find(type);
    if (!def || def->isOutput) return std::nullopt;
    WarmingGraph w;
    w.graph.name = "warming";
    graph::Node node;
    node.id = kWarmedNode;
    node.type = type;
    graph::Node output;
    output.id = "output";
    output.type = "output";
    w.graph.nodes = {node, output};
    codegen::PassPlanResult planned = codegen::planPasses(w.graph, registry, {kWarmedNode});
    if (!planned.ok() || planned.plan.shown.empty()) return std::nullopt;
    w.plan = std::move(planned.plan);
    return w;
}

}  // namespace editor
