// Node groups as node types (see groups.h).
#include "graph/groups.h"

#include <algorithm>
#include <deque>

#include "graph/validate.h"

namespace graph {

namespace {

InputDef inputFrom(const GroupPort& port) {
    InputDef in;
    in.name = port.name;
    in.type.fixed = port.type;
    in.defaultValue = port.defaultValue;
    in.min = port.min;
    in.max = port.max;
    in.isColor = port.isColor;
    in.doc = port.doc;
    return in;
}

OutputDef outputFrom(const GroupPort& port) {
    OutputDef out;
    out.name = port.name;
    out.type.fixed = port.type;
    out.doc = port.doc;
    return out;
}

}  // namespace

NodeDefinition instanceDefinition(const Group& group) {
    NodeDefinition def;
    def.type = group.name;
    def.category = group.category.empty() ? "Groups" : group.category;
    def.doc = group.doc.empty() ? "Node group \"" + group.name + "\"" : group.doc;
    def.groupRole = NodeDefinition::GroupRole::Instance;
    for (const GroupPort& port : group.inputs) def.inputs.push_back(inputFrom(port));
    for (const GroupPort& port : group.outputs) def.outputs.push_back(outputFrom(port));
    return def;
}

const NodeRegistry& withoutGroups(const NodeRegistry& registry) {
    const NodeRegistry* layer = &registry;
    auto instancesOnly = [](const NodeRegistry& r) {
        return std::all_of(r.all().begin(), r.all().end(),
                           [](const NodeDefinition& d) { return d.groupRole == NodeDefinition::GroupRole::Instance; });
    };
    while (layer->base() && instancesOnly(*layer)) layer = layer->base();
    return *layer;
}

std::shared_ptr<const NodeRegistry> registryWithGroups(const Graph& graph, const NodeRegistry& registry) {
    const NodeRegistry& base = withoutGroups(registry);
    std::vector<NodeDefinition> definitions;
    for (const Group& group : graph.groups)
        if (!base.find(group.name) && group.name != kGroupInputType && group.name != kGroupOutputType)
            definitions.push_back(instanceDefinition(group));
    return std::make_shared<const NodeRegistry>(NodeRegistry::layered(base, std::move(definitions)));
}

NodeRegistry bodyRegistry(const Group& group, const NodeRegistry& graphTypes) {
    NodeDefinition input;
    input.type = kGroupInputType;
    input.category = "Groups";
    input.doc = "The inputs of group \"" + group.name + "\", inside it";
    input.groupRole = NodeDefinition::GroupRole::Input;
    for (const GroupPort& port : group.inputs) input.outputs.push_back(outputFrom(port));
    NodeDefinition output;
    output.type = kGroupOutputType;
    output.category = "Groups";
    output.doc = "The outputs of group \"" + group.name + "\", inside it";
    output.groupRole = NodeDefinition::GroupRole::Output;
    output.isOutput = true;
    for (const GroupPort& port : group.outputs) output.inputs.push_back(inputFrom(port));
    std::vector<NodeDefinition> boundary;
    boundary.push_back(std::move(input));
    boundary.push_back(std::move(output));
    return NodeRegistry::layered(graphTypes, std::move(boundary));
}

Graph groupBody(const Graph& graph, const Group& group) {
    Graph body;
    body.name = graph.name;
    body.shading = graph.shading;
    body.preview = graph.preview;
    body.nodes = group.nodes;
    // A library group's files lie beside its library file.
    body.baseDir = group.library.empty() ? graph.baseDir : std::filesystem::path(group.library).parent_path();
    return body;
}

std::unordered_map<std::string, std::string> groupPaths(const Graph& graph) {
    std::unordered_map<std::string, std::string> paths;
    // Breadth first from the graph's nodes: the shortest path names a group.
    std::deque<std::pair<const std::vector<Node>*, std::string>> queue{{&graph.nodes, ""}};
    while (!queue.empty()) {
        const auto [nodes, prefix] = queue.front();
        queue.pop_front();
        for (const Node& n : *nodes) {
            const Group* group = graph.findGroup(n.type);
            if (!group || paths.count(group->name)) continue;
            const std::string path = prefix + n.id;
            paths[group->name] = path;
            queue.emplace_back(&group->nodes, path + "/");
        }
    }
    for (const Group& group : graph.groups)
        if (!paths.count(group.name)) paths[group.name] = group.name;
    return paths;
}

void makeFilesAbsolute(Group& group, const Graph& graph) {
    const Graph body = groupBody(graph, group);  // a library group's files resolve beside its library file
    for (Node& n : group.nodes) {
        const NodeDefinition* def = NodeRegistry::builtin().find(n.type);
        if (!def) continue;
        for (const SettingDef& s : def->settings) {
            const Json* value = n.setting(s.name);
            if (s.kind != SettingDef::Kind::File || !value || !value->is_string() || value->get<std::string>().empty()) continue;
            std::error_code ec;
            n.setSetting(s.name, std::filesystem::absolute(resolvePath(body, value->get<std::string>()), ec).lexically_normal().generic_string());
        }
    }
}

void makeGroupLocal(Group& group, const Graph& graph) {
    if (group.library.empty()) return;
    makeFilesAbsolute(group, graph);
    group.library.clear();
}

Node* findNodeAtPath(Graph& graph, const std::string& path, std::string* problem) {
    std::vector<Node>* nodes = &graph.nodes;
    std::string where = "this graph";
    size_t start = 0;
    while (true) {
        const size_t slash = path.find('/', start);
        const std::string id = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
        Node* node = nullptr;
        for (Node& n : *nodes)
            if (n.id == id) node = &n;
        if (!node) {
            std::string ids;
            for (const Node& n : *nodes) ids += (ids.empty() ? "" : ", ") + n.id;
            if (problem) *problem = "no node \"" + id + "\" in " + where + " (nodes: " + (ids.empty() ? "none" : ids) + ")";
            return nullptr;
        }
        if (slash == std::string::npos) return node;
        Group* group = graph.findGroup(node->type);
        if (!group) {
            if (problem) *problem = "node \"" + path.substr(0, slash) + "\" (" + node->type + ") is not a group instance";
            return nullptr;
        }
        nodes = &group->nodes;
        where = "group \"" + group->name + "\"";
        start = slash + 1;
    }
}

}  // namespace graph
