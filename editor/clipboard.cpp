// Node copy/paste through graph JSON.
#include "editor/clipboard.h"

#include <algorithm>
#include <map>

#include "graph/json_io.h"

namespace editor {

std::string copyNodes(const graph::Graph& graph, const std::vector<std::string>& ids) {
    graph::Graph copy;
    copy.name = "clipboard";
    for (const graph::Node& node : graph.nodes)
        if (std::find(ids.begin(), ids.end(), node.id) != ids.end()) copy.nodes.push_back(node);
    for (graph::Node& node : copy.nodes) {
        std::vector<std::string> outside;
        for (const auto& [name, value] : node.inputs)
            if (const graph::Link* link = graph::asLink(value); link && !copy.find(link->node)) outside.push_back(name);
        for (const std::string& name : outside) node.clearInput(name);
        node.frame.clear();  // the frames stay where they are; a pasted node lands in none
    }
    return graph::serializeGraph(copy);
}

graph::CommandPtr pasteNodes(const graph::Graph& graph, const std::string& text, std::array<double, 2> at,
                             std::vector<std::string>* newIds) {
    graph::LoadResult loaded = graph::parseGraph(text, "clipboard");
    if (!loaded.ok() || loaded.graph.nodes.empty()) return nullptr;

    // Reserve each new id in a scratch graph so that two pasted "noise" nodes get distinct ids.
    graph::Graph scratch;
    scratch.nodes = graph.nodes;
    std::map<std::string, std::string> renamed;
    for (const graph::Node& node : loaded.graph.nodes) {
        graph::Node reserved;
        reserved.id = scratch.uniqueId(node.id);
        renamed[node.id] = reserved.id;
        scratch.nodes.push_back(reserved);
    }
    std::array<double, 2> corner = loaded.graph.nodes.front().pos;
    for (const graph::Node& node : loaded.graph.nodes)
        corner = {std::min(corner[0], node.pos[0]), std::min(corner[1], node.pos[1])};
    const std::array<double, 2> offset{at[0] - corner[0], at[1] - corner[1]};
    std::vector<graph::CommandPtr> adds;
    for (graph::Node node : loaded.graph.nodes) {
        node.id = renamed[node.id];
        node.pos = {node.pos[0] + offset[0], node.pos[1] + offset[1]};
        for (auto& [name, value] : node.inputs)
            if (const graph::Link* link = graph::asLink(value))
                value = graph::Link{renamed.count(link->node) ? renamed[link->node] : link->node, link->output};
        if (newIds) newIds->push_back(node.id);
        adds.push_back(graph::addNode(std::move(node)));
    }
    return graph::group("paste", std::move(adds));
}

}  // namespace editor
