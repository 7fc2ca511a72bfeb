// Dissolve: reconnect through the nodes as a mute would pass, then remove them.
#include "graph/dissolve.h"

#include <optional>
#include <set>

#include "graph/node_definition.h"

namespace graph {

namespace {

struct Source {
    std::string node, output;
};

class Dissolver {
public:
    Dissolver(const Graph& graph, const GraphTyping& typing, const std::set<std::string>& gone)
        : m_graph(graph), m_typing(typing), m_gone(gone) {}

    // What output `output` of dissolved node `node` passes on, followed through other dissolved
    // nodes; nothing if it passes a constant or nothing. `depth` bounds a cycle (validation
    // reports those; the graph may still hold one).
    std::optional<Source> through(const std::string& node, const std::string& output, size_t depth = 0) const {
        const int i = m_typing.indexOf(node);
        if (i < 0 || depth > m_graph.nodes.size()) return std::nullopt;
        const NodeDefinition* def = m_typing.definitions[static_cast<size_t>(i)];
        const std::optional<NodeTyping> types = m_typing.at(static_cast<size_t>(i));
        if (!def || !types) return std::nullopt;
        size_t k = 0;
        while (k < def->outputs.size() && def->outputs[k].name != output) ++k;
        if (k == def->outputs.size()) return std::nullopt;
        const Node& n = m_graph.nodes[static_cast<size_t>(i)];
        // As a mute passes: a linked input of the output's type (a function input never).
        const int in = mutedInput(m_typing, static_cast<size_t>(i), k);
        const InputValue* value = in >= 0 ? n.input(def->inputs[static_cast<size_t>(in)].name) : nullptr;
        const Link* link = value ? asLink(*value) : nullptr;
        if (!link) return std::nullopt;
        if (m_gone.count(link->node)) return through(link->node, link->output, depth + 1);
        return Source{link->node, link->output};
    }

private:
    const Graph& m_graph;
    const GraphTyping& m_typing;
    const std::set<std::string>& m_gone;
};

}  // namespace

CommandPtr dissolveNodes(const Graph& graph, const GraphTyping& typing, const std::vector<std::string>& ids,
                         std::string* error) {
    auto fail = [&](const std::string& why) -> CommandPtr {
        if (error) *error = why;
        return nullptr;
    };
    if (ids.empty()) return fail("nothing is selected to dissolve");
    const std::set<std::string> gone(ids.begin(), ids.end());
    for (const std::string& id : gone) {
        const int i = typing.indexOf(id);
        if (i < 0) return fail("no node \"" + id + "\" to dissolve");
        const NodeDefinition* def = typing.definitions[static_cast<size_t>(i)];
        if (def && def->isOutput) return fail("the output node cannot be dissolved");
    }
    const Dissolver dissolver(graph, typing, gone);
    std::vector<CommandPtr> steps;
    for (const Node& reader : graph.nodes) {
        if (gone.count(reader.id)) continue;
        for (const auto& [input, value] : reader.inputs) {
            const Link* link = asLink(value);
            if (!link || !gone.count(link->node)) continue;
            if (std::optional<Source> source = dissolver.through(link->node, link->output))
                steps.push_back(connect(source->node, source->output, reader.id, input));
            else
                steps.push_back(disconnect(reader.id, input));
        }
    }
    steps.push_back(removeNodes(ids));
    return group(ids.size() == 1 ? "dissolve " + ids.front() : "dissolve " + std::to_string(ids.size()) + " nodes",
                 std::move(steps));
}

}  // namespace graph
