#include "editor/pass_warming.h"

namespace editor {

std::vector<WarmingGraph> warmingGraphs(const std::string& type, const graph::NodeRegistry& registry) {
    std::vector<WarmingGraph> graphs;
    const graph::NodeDefinition* def = registry.find(type);
    if (!def || def->isOutput) return graphs;
    graph::Node node;
    node.id = kWarmedNode;
    node.type = type;
    graph::Node asVec3 = node;  // the type parameter's inputs as vec3s (a colour linked in)
    for (const graph::InputDef& in : def->inputs)
        if (in.type.kind == graph::PortType::Kind::Generic && !in.isFunction())
            asVec3.setInput(in.name, graph::Value::vec({in.defaultValue.v[0], in.defaultValue.v[0], in.defaultValue.v[0]}));
    graph::Node output;
    output.id = "output";
    output.type = "output";
    std::vector<graph::Node> nodes = {node};
    if (!asVec3.inputs.empty()) nodes.push_back(asVec3);
    for (const graph::Node& n : nodes) {
        WarmingGraph w;
        w.graph.name = "warming";
        w.graph.nodes = {n, output};
        codegen::PassPlanResult planned = codegen::planPasses(w.graph, registry, {kWarmedNode});
        if (!planned.ok() || planned.plan.shown.empty()) continue;
        w.plan = std::move(planned.plan);
        graphs.push_back(std::move(w));
    }
    return graphs;
}

}  // namespace editor
