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
    auto muted = [](graph::Node n) {  // the pass of the value it passes on: a choice per value type
        n.mute = true;
        return n;
    };
    // Each graph's nodes besides the output.
    std::vector<std::vector<graph::Node>> variants = {{node}};
    // Its function inputs linked (bump's height), to a constant of their type: the passes of the
    // coordinates their samples run at.
    std::vector<graph::Node> linkedFunctions = {node};
    for (const graph::InputDef& in : def->inputs)
        if (in.isFunction()) {
            graph::Node constant;
            constant.id = std::string(kWarmedNode) + "_" + in.name;
            constant.type = "constant";
            constant.setSetting("type", graph::typeName(in.type.fixed));
            linkedFunctions.front().setInput(in.name, graph::Link{constant.id, "value"});
            linkedFunctions.push_back(constant);
        }
    if (linkedFunctions.size() > 1) variants.push_back(linkedFunctions);
    const graph::Node asVec3 = parameterAs(3);
    const bool parameterised = !asVec3.inputs.empty();
    if (parameterised) variants.push_back({asVec3});
    variants.push_back({muted(node)});
    if (parameterised) variants.push_back({muted(asVec3)});
    // Each other value of a setting that may change its code (a constant's or combine's type).
    for (const graph::SettingDef& setting : def->settings)
        if (setting.kind == graph::SettingDef::Kind::Enum)
            for (const std::string& value : setting.values)
                if (value != setting.defaultValue) {
                    graph::Node n = node;
                    n.setSetting(setting.name, value);
                    variants.push_back({n});
                }
    if (parameterised)  // rarer: last
        for (int components : {2, 4}) {
            variants.push_back({parameterAs(components)});
            variants.push_back({muted(parameterAs(components))});
        }
    graph::Node output;
    output.id = "output";
    output.type = "output";
    for (std::vector<graph::Node>& nodes : variants) {
        WarmingGraph w;
        w.graph.name = "warming";
        w.graph.nodes = std::move(nodes);
        w.graph.nodes.push_back(output);
        codegen::PassPlanResult planned = codegen::planPasses(w.graph, registry, {kWarmedNode});
        if (!planned.ok() || planned.plan.shown.empty()) continue;
        w.plan = std::move(planned.plan);
        graphs.push_back(std::move(w));
    }
    return graphs;
}

}  // namespace editor
