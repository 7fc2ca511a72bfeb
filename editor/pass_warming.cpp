#include "editor/pass_warming.h"

namespace editor {

std::vector<WarmingGraph> warmingGraphs(const std::string& type, const graph::NodeRegistry& registry) {
    std::vector<WarmingGraph> graphs;
    const graph::NodeDefinition* def = registry.find(type);
    if (!def || def->isOutput) return graphs;
    graph::Node node;
    node.id = kWarmedNode;
    node.type = type;
    // The type parameter's inputs as another type (a colour, a texture coordinate linked in).
    auto parameterAs = [&](int components) {
        graph::Node n = node;
        for (const graph::InputDef& in : def->inputs)
            if (in.type.kind == graph::PortType::Kind::Generic && !in.isFunction()) {
                graph::Value v;
                v.size = components;
                v.v.fill(in.defaultValue.v[0]);
                n.setInput(in.name, v);
            }
        return n;
    };
    std::vector<graph::Node> nodes = {node};
    const graph::Node asVec3 = parameterAs(3);
    const bool parameterised = !asVec3.inputs.empty();
    if (parameterised) nodes.push_back(asVec3);
    // Muted: the pass of the value it passes on (a choice per value type, whatever the node).
    for (size_t k = 0, unmuted = nodes.size(); k < unmuted; ++k) {
        nodes.push_back(nodes[k]);
        nodes.back().mute = true;
    }
    if (parameterised)  // rarer: last
        for (int components : {2, 4}) {
            nodes.push_back(parameterAs(components));
            nodes.push_back(nodes.back());
            nodes.back().mute = true;
        }
    graph::Node output;
    output.id = "output";
    output.type = "output";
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
