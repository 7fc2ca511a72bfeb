#include "graph/view_output.h"

namespace graph {

std::optional<Graph> viewingOutput(const Graph& graph, const NodeRegistry& registry, const Link& viewed, std::string* why) {
    const Node* source = graph.find(viewed.node);
    const NodeDefinition* sourceDef = source ? registry.resolve(*source) : nullptr;
    if (!sourceDef || sourceDef->outputIndex(viewed.output) < 0) {
        *why = "node \"" + viewed.node + "\" has no output \"" + viewed.output + "\"";
        return std::nullopt;
    }
    Graph shown = graph;
    for (Node& n : shown.nodes) {
        const NodeDefinition* d = registry.resolve(n);
        if (!d || !d->isOutput || d->inputs.empty()) continue;
        n.inputs.clear();  // the defaults: opaque, nothing else in the way of the value
        n.setInput(d->inputs.front().name, viewed);
        return shown;
    }
    *why = "the graph has no output node to show it with";
    return std::nullopt;
}

}  // namespace graph
