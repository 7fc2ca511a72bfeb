// Grouping and ungrouping (see group_edit.h).
#include "graph/group_edit.h"

#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "graph/groups.h"
#include "graph/validate.h"

namespace graph {

namespace {

std::string uniqueGroupName(const Graph& graph, const NodeRegistry& registry) {
    for (int k = 1;; ++k) {
        const std::string name = k == 1 ? "group" : "group_" + std::to_string(k);
        if (!graph.findGroup(name) && !registry.find(name)) return name;
    }
}

// A port name not among `taken`: `base`, "base_2", ...; added to `taken`.
std::string uniquePortName(const std::string& base, std::set<std::string>& taken) {
    std::string name = base;
    for (int k = 2; taken.count(name); ++k) name = base + "_" + std::to_string(k);
    taken.insert(name);
    return name;
}

}  // namespace

CommandPtr groupNodes(const Graph& graph, const NodeRegistry& registry, const std::vector<std::string>& ids,
                      std::string* groupName, std::string* instanceId, std::string* error,
                      std::vector<std::string>* grouped) {
    auto fail = [&](const std::string& why) {
        if (error) *error = why;
        return CommandPtr();
    };
    if (ids.empty()) return fail("select the nodes to group first");
    GraphTyping typing;
    validateGraph(graph, registry, &typing, /*checkFiles=*/false);
    const NodeRegistry& types = typing.types ? *typing.types : registry;
    std::set<std::string> selected(ids.begin(), ids.end());
    // Inside a group, a function input's nodes are evaluated at the offset coordinates (bump's
    // height) only if they are inside too: a value through group_input is the fragment's own.
    // So the nodes upstream of a selected function input join the selection.
    std::vector<std::string> pending(selected.begin(), selected.end());
    while (!pending.empty()) {
        const Node* n = graph.find(pending.back());
        pending.pop_back();
        const NodeDefinition* def = n ? types.resolve(*n) : nullptr;
        if (!def) continue;
        for (const InputDef& in : def->inputs) {
            const InputValue* v = in.isFunction() ? n->input(in.name) : nullptr;
            const Link* link = v ? asLink(*v) : nullptr;
            if (!link) continue;
            std::vector<std::string> upstream{link->node};
            std::set<std::string> walked;
            while (!upstream.empty()) {
                const std::string id = upstream.back();
                upstream.pop_back();
                const Node* u = graph.find(id);
                if (!u || !walked.insert(id).second) continue;
                // Grouping inside a group: what comes through its group_input stays outside.
                const NodeDefinition* upstreamDef = types.resolve(*u);
                if (upstreamDef && upstreamDef->groupRole == NodeDefinition::GroupRole::Input) continue;
                if (selected.insert(id).second) pending.push_back(id);
                for (const auto& [name, value] : u->inputs)
                    if (const Link* l = asLink(value)) upstream.push_back(l->node);
            }
        }
    }
    if (grouped) grouped->assign(selected.begin(), selected.end());
    for (const std::string& id : selected) {
        const Node* n = graph.find(id);
        if (!n) return fail("no node \"" + id + "\" to group");
        const NodeDefinition* def = types.resolve(*n);
        if (def && def->isOutput) return fail("the output node cannot go into a group");
        if (def && def->groupRole == NodeDefinition::GroupRole::Input) return fail("a group's group_input cannot go into a group");
    }

    Group group;
    group.name = uniqueGroupName(graph, registry);
    const std::string instance = graph.uniqueId(group.name);
    const std::string inputNode = "group_input", outputNode = "group_output";
    std::set<std::string> inputNames, outputNames;
    std::vector<std::pair<Link, std::string>> inputFor;   // an outside source -> its interface input
    std::vector<std::pair<Link, std::string>> outputFor;  // an inside output read outside -> its interface output
    auto typeOf = [&](const Link& source, ValueType fallback) {
        const int i = typing.indexOf(source.node);
        const NodeDefinition* def = i < 0 ? nullptr : typing.definitions[static_cast<size_t>(i)];
        const int k = def ? def->outputIndex(source.output) : -1;
        return k >= 0 && typing.typed[static_cast<size_t>(i)] ? typing.outputType(static_cast<size_t>(i), static_cast<size_t>(k)) : fallback;
    };

    // Inner nodes: the selection, links from outside turned into group_input's outputs.
    double minX = std::numeric_limits<double>::max(), maxX = -minX, sumY = 0, sumX = 0;
    for (const Node& n : graph.nodes) {
        if (!selected.count(n.id)) continue;
        Node inner = n;
        inner.frame.clear();  // frames belong to the graph's canvas
        const NodeDefinition* def = types.resolve(n);
        for (auto& [name, value] : inner.inputs) {
            const Link* link = asLink(value);
            if (!link || selected.count(link->node)) continue;
            auto known = std::find_if(inputFor.begin(), inputFor.end(), [&](const auto& p) { return p.first == *link; });
            if (known == inputFor.end()) {
                const int k = def ? def->inputIndex(name) : -1;
                const int at = typing.indexOf(n.id);
                const ValueType fallback = k >= 0 && at >= 0 && typing.typed[static_cast<size_t>(at)]
                                               ? typing.inputType(static_cast<size_t>(at), static_cast<size_t>(k))
                                               : ValueType::Float;
                GroupPort port;
                port.name = uniquePortName(name, inputNames);
                port.type = typeOf(*link, fallback);
                port.defaultValue.size = componentCount(port.type);
                if (def && k >= 0) {
                    port.min = def->inputs[static_cast<size_t>(k)].min;
                    port.max = def->inputs[static_cast<size_t>(k)].max;
                    port.isColor = def->inputs[static_cast<size_t>(k)].isColor;
                }
                group.inputs.push_back(port);
                known = inputFor.insert(inputFor.end(), {*link, port.name});
            }
            value = Link{inputNode, known->second};
        }
        group.nodes.push_back(std::move(inner));
        minX = std::min(minX, n.pos[0]);
        maxX = std::max(maxX, n.pos[0]);
        sumX += n.pos[0];
        sumY += n.pos[1];
    }
    const double count = static_cast<double>(group.nodes.size());
    const std::array<double, 2> centre{sumX / count, sumY / count};

    // The graph's nodes: the selection gone, the instance in the first one's place, links that
    // read the selection reading the instance.
    std::vector<Node> nodes;
    Node inst;
    inst.id = instance;
    inst.type = group.name;
    inst.pos = centre;
    bool placed = false;
    for (const Node& n : graph.nodes) {
        if (selected.count(n.id)) {
            if (!placed) nodes.push_back(inst);
            placed = true;
            continue;
        }
        Node outer = n;
        for (auto& [name, value] : outer.inputs) {
            const Link* link = asLink(value);
            if (!link || !selected.count(link->node)) continue;
            auto known = std::find_if(outputFor.begin(), outputFor.end(), [&](const auto& p) { return p.first == *link; });
            if (known == outputFor.end()) {
                GroupPort port;
                port.name = uniquePortName(link->output, outputNames);
                port.type = typeOf(*link, ValueType::Float);
                group.outputs.push_back(port);
                known = outputFor.insert(outputFor.end(), {*link, port.name});
            }
            value = Link{instance, known->second};
        }
        nodes.push_back(std::move(outer));
    }
    Node* placedInstance = nullptr;
    for (Node& n : nodes)
        if (n.id == instance) placedInstance = &n;
    for (const auto& [source, name] : inputFor) placedInstance->setInput(name, source);

    // The boundary, left and right of the selection (a group with no inputs still gets its
    // group_input: it is where the user adds them).
    Node in;
    in.id = inputNode;
    in.type = kGroupInputType;
    in.pos = {minX - 260.0, centre[1]};
    Node out;
    out.id = outputNode;
    out.type = kGroupOutputType;
    out.pos = {maxX + 260.0, centre[1]};
    for (const auto& [source, name] : outputFor) out.setInput(name, source);
    // Ids inside are the selection's: the boundary's must not clash with them.
    for (Node* boundary : {&in, &out}) {
        std::string id = boundary->id;
        for (int k = 2; std::any_of(group.nodes.begin(), group.nodes.end(), [&](const Node& n) { return n.id == id; }); ++k)
            id = boundary->id + "_" + std::to_string(k);
        if (id != boundary->id && boundary == &in)
            for (Node& n : group.nodes)
                for (auto& [name, value] : n.inputs)
                    if (const Link* l = asLink(value); l && l->node == inputNode) value = Link{id, l->output};
        boundary->id = id;
    }
    group.nodes.insert(group.nodes.begin(), in);
    group.nodes.push_back(out);

    std::vector<Group> groups = graph.groups;
    groups.push_back(group);
    if (groupName) *groupName = group.name;
    if (instanceId) *instanceId = instance;
    return setNodesAndGroups("Group nodes", std::move(nodes), std::move(groups));
}

std::optional<Graph> dissolvedAlong(const Graph& graph, const std::vector<std::string>& path,
                                    std::map<std::string, std::string>* inner, std::string* error) {
    Graph flat = graph;
    for (Group& group : flat.groups) makeGroupLocal(group, flat);  // the files' paths, absolute
    std::map<std::string, std::string> ids;  // the current level's node ids -> ids in `flat`
    for (const Node& n : flat.nodes) ids[n.id] = n.id;
    for (const std::string& step : path) {
        const auto at = ids.find(step);
        const Node* instance = at == ids.end() ? nullptr : flat.find(at->second);
        const Group* group = instance ? flat.findGroup(instance->type) : nullptr;
        if (!group) {
            if (error) *error = "no group instance \"" + step + "\" on the path";
            return std::nullopt;
        }
        if (instance->mute) {
            if (error) *error = "group instance \"" + step + "\" is muted";
            return std::nullopt;
        }
        std::vector<std::string> innerIds;  // in the order ungroupNode() adds them
        for (const Node& n : group->nodes)
            if (n.type != kGroupInputType && n.type != kGroupOutputType) innerIds.push_back(n.id);
        std::vector<std::string> added;
        CommandPtr ungroup = ungroupNode(flat, instance->id, &added, error);
        if (!ungroup || added.size() != innerIds.size()) return std::nullopt;
        ungroup->apply(flat);
        ids.clear();
        for (size_t k = 0; k < added.size(); ++k) ids[innerIds[k]] = added[k];
    }
    if (inner) *inner = std::move(ids);
    return flat;
}

CommandPtr withinGroup(const Graph& graph, const std::string& name, const std::function<CommandPtr(const Graph& body)>& edit,
                       std::string* error) {
    const Group* group = graph.findGroup(name);
    if (!group) {
        if (error) *error = "no group \"" + name + "\"";
        return nullptr;
    }
    Group local = *group;
    makeGroupLocal(local, graph);  // its files absolute: the nodes may move to a group of the file's
    Graph body = groupBody(graph, local);
    // The other groups: the edit may add one (Ctrl+G), or drop one its nodes no longer use (Alt+G).
    for (const Group& g : graph.groups)
        if (g.name != name) body.groups.push_back(g);
    CommandPtr command = edit(body);
    if (!command) return nullptr;
    command->apply(body);
    std::vector<Group> groups;
    for (const Group& g : graph.groups) {
        const bool kept = g.name == name || body.findGroup(g.name) ||
                          std::any_of(graph.nodes.begin(), graph.nodes.end(), [&](const Node& n) { return n.type == g.name; });
        if (!kept) continue;  // dropped by the edit, and the graph's own nodes do not use it
        groups.push_back(g.name == name ? local : body.findGroup(g.name) ? *body.findGroup(g.name) : g);
    }
    for (const Group& g : body.groups)
        if (!graph.findGroup(g.name)) groups.push_back(g);  // made by the edit
    for (Group& g : groups)
        if (g.name == name) g.nodes = std::move(body.nodes);
    return setNodesAndGroups(command->label() + " in " + name, graph.nodes, std::move(groups));
}

CommandPtr ungroupNode(const Graph& graph, const std::string& id, std::vector<std::string>* added, std::string* error) {
    auto fail = [&](const std::string& why) {
        if (error) *error = why;
        return CommandPtr();
    };
    const Node* instance = graph.find(id);
    if (!instance) return fail("no node \"" + id + "\" to ungroup");
    const Group* group = graph.findGroup(instance->type);
    if (!group) return fail("node \"" + id + "\" (" + instance->type + ") is not a group instance");

    // Inner ids, kept where the graph does not use them.
    std::vector<std::string> taken;
    for (const Node& n : graph.nodes)
        if (n.id != id) taken.push_back(n.id);
    std::vector<std::pair<std::string, std::string>> renamed;  // inner id -> id in the graph
    const Node* groupOutput = nullptr;
    for (const Node& n : group->nodes) {
        if (n.type == kGroupInputType) continue;
        if (n.type == kGroupOutputType) {
            groupOutput = &n;
            continue;
        }
        std::string fresh = n.id;
        for (int k = 2; std::find(taken.begin(), taken.end(), fresh) != taken.end(); ++k) fresh = n.id + "_" + std::to_string(k);
        taken.push_back(fresh);
        renamed.emplace_back(n.id, fresh);
    }
    auto newId = [&](const std::string& inner) -> const std::string* {
        for (const auto& [from, to] : renamed)
            if (from == inner) return &to;
        return nullptr;
    };
    auto isGroupInput = [&](const std::string& inner) {
        return std::any_of(group->nodes.begin(), group->nodes.end(),
                           [&](const Node& n) { return n.id == inner && n.type == kGroupInputType; });
    };
    // What the instance passes for interface input `name`: its link or constant, else the default.
    auto passed = [&](const std::string& name) -> std::optional<InputValue> {
        if (const InputValue* v = instance->input(name)) return *v;
        for (const GroupPort& port : group->inputs)
            if (port.name == name) return InputValue(port.defaultValue);
        return std::nullopt;
    };

    std::vector<Node> inlined;
    const std::array<double, 2> shift{instance->pos[0], instance->pos[1]};
    double sumX = 0, sumY = 0;
    for (const Node& n : group->nodes)
        if (newId(n.id)) {
            sumX += n.pos[0];
            sumY += n.pos[1];
        }
    const double count = std::max<double>(1.0, static_cast<double>(renamed.size()));
    for (const Node& n : group->nodes) {
        const std::string* fresh = newId(n.id);
        if (!fresh) continue;
        Node node = n;
        node.id = *fresh;
        node.frame = instance->frame;
        node.pos = {n.pos[0] - sumX / count + shift[0], n.pos[1] - sumY / count + shift[1]};
        for (size_t k = 0; k < node.inputs.size(); ++k) {
            InputValue& value = node.inputs[k].second;
            const Link* link = asLink(value);
            if (!link) continue;
            if (isGroupInput(link->node)) {
                if (std::optional<InputValue> v = passed(link->output)) value = *v;
                else node.inputs.erase(node.inputs.begin() + static_cast<long>(k--));  // a dangling port: its default
            } else if (const std::string* to = newId(link->node)) {
                value = Link{*to, link->output};
            }
        }
        inlined.push_back(std::move(node));
        if (added) added->push_back(*fresh);
    }

    // What fed group_output's input `name`, as seen from the graph.
    auto fedOutput = [&](const std::string& name) -> std::optional<InputValue> {
        const InputValue* v = groupOutput ? groupOutput->input(name) : nullptr;
        if (!v) return std::nullopt;
        const Link* link = asLink(*v);
        if (!link) return *v;
        if (isGroupInput(link->node)) return passed(link->output);
        if (const std::string* to = newId(link->node)) return InputValue(Link{*to, link->output});
        return std::nullopt;
    };
    std::vector<Node> nodes;
    for (const Node& n : graph.nodes) {
        if (n.id == id) {
            nodes.insert(nodes.end(), inlined.begin(), inlined.end());
            continue;
        }
        Node outer = n;
        for (size_t k = 0; k < outer.inputs.size(); ++k) {
            const Link* link = asLink(outer.inputs[k].second);
            if (!link || link->node != id) continue;
            if (std::optional<InputValue> v = fedOutput(link->output)) outer.inputs[k].second = *v;
            else outer.inputs.erase(outer.inputs.begin() + static_cast<long>(k--));
        }
        nodes.push_back(std::move(outer));
    }

    std::vector<Group> groups = graph.groups;
    const bool stillUsed =
        std::any_of(nodes.begin(), nodes.end(), [&](const Node& n) { return n.type == group->name; }) ||
        std::any_of(groups.begin(), groups.end(), [&](const Group& g) {
            return std::any_of(g.nodes.begin(), g.nodes.end(), [&](const Node& n) { return n.type == group->name; });
        });
    if (!stillUsed)
        groups.erase(std::remove_if(groups.begin(), groups.end(), [&](const Group& g) { return g.name == group->name; }), groups.end());
    return setNodesAndGroups("Ungroup", std::move(nodes), std::move(groups));
}

namespace {

// A socket's old name -> its new name and type; a socket absent was removed.
using SocketRenames = std::map<std::string, std::pair<std::string, ValueType>>;

// `value` where it may read a socket of one of `nodes` that was renamed or removed: itself if it
// reads none, the link to the new name, or nothing for a removed socket.
std::optional<InputValue> relinked(const InputValue& value, const std::set<std::string>& nodes, const SocketRenames& renames) {
    const Link* link = asLink(value);
    if (!link || !nodes.count(link->node)) return value;
    auto to = renames.find(link->output);
    if (to == renames.end()) return std::nullopt;
    return InputValue(Link{link->node, to->second.first});
}

}  // namespace

CommandPtr editGroupInterface(const Graph& graph, const std::string& name, std::vector<GroupPort> inputs,
                              std::vector<GroupPort> outputs, const std::vector<std::string>& inputFrom,
                              const std::vector<std::string>& outputFrom, std::string* error) {
    auto fail = [&](const std::string& why) {
        if (error) *error = why;
        return CommandPtr();
    };
    if (!graph.findGroup(name)) return fail("no group \"" + name + "\"");
    for (const std::vector<GroupPort>* ports : {&inputs, &outputs}) {
        std::set<std::string> names;
        for (const GroupPort& p : *ports) {
            if (p.name.empty()) return fail("a socket needs a name");
            if (p.name.find('.') != std::string::npos) return fail("a socket's name cannot hold \".\" (links are node.socket)");
            if (!names.insert(p.name).second) return fail("two sockets are named \"" + p.name + "\"");
        }
    }
    auto renames = [](const std::vector<GroupPort>& ports, const std::vector<std::string>& from) {
        SocketRenames out;
        for (size_t k = 0; k < ports.size() && k < from.size(); ++k)
            if (!from[k].empty()) out[from[k]] = {ports[k].name, ports[k].type};
        return out;
    };
    const auto inputTo = renames(inputs, inputFrom), outputTo = renames(outputs, outputFrom);
    std::vector<Group> groups = graph.groups;
    std::vector<Node> nodes = graph.nodes;
    Group& group = *std::find_if(groups.begin(), groups.end(), [&](const Group& g) { return g.name == name; });
    group.inputs = std::move(inputs);
    group.outputs = std::move(outputs);
    makeGroupLocal(group, graph);  // an edited library group is the file's own
    // Inside: group_input's links and group_output's inputs follow their sockets.
    std::set<std::string> boundaryInputs;
    for (const Node& n : group.nodes)
        if (n.type == kGroupInputType) boundaryInputs.insert(n.id);
    for (Node& n : group.nodes) {
        std::vector<std::pair<std::string, InputValue>> kept;
        for (auto& [input, value] : n.inputs) {
            std::string key = input;
            if (n.type == kGroupOutputType) {  // its inputs are the output sockets
                auto to = outputTo.find(input);
                if (to == outputTo.end()) continue;
                key = to->second.first;
            }
            if (std::optional<InputValue> v = relinked(value, boundaryInputs, inputTo)) kept.emplace_back(key, *v);
        }
        n.inputs = std::move(kept);
    }
    // Outside, in the graph and in every group: instances' inputs, and the links that read them.
    auto follow = [&](std::vector<Node>& list) {
        std::set<std::string> instances;
        for (const Node& n : list)
            if (n.type == name) instances.insert(n.id);
        for (Node& n : list) {
            std::vector<std::pair<std::string, InputValue>> kept;
            for (auto& [input, value] : n.inputs) {
                if (n.type == name) {
                    auto to = inputTo.find(input);
                    if (to == inputTo.end()) continue;
                    const Value* constant = asConstant(value);
                    if (constant && constant->size != componentCount(to->second.second)) continue;
                    kept.emplace_back(to->second.first, value);
                    continue;
                }
                if (std::optional<InputValue> v = relinked(value, instances, outputTo)) kept.emplace_back(input, *v);
            }
            n.inputs = std::move(kept);
        }
    };
    follow(nodes);
    for (Group& g : groups) follow(g.nodes);
    return setNodesAndGroups("Edit group interface", std::move(nodes), std::move(groups));
}

}  // namespace graph
