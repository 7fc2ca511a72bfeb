// Graph validation: structure, catalogue, cycles (iteratively: depth never follows the input), types.
#include "graph/validate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <set>
#include <tuple>
#include <unordered_set>

#include "graph/groups.h"

namespace graph {

std::optional<NodeTyping> GraphTyping::at(size_t node) const {
    if (!typed[node]) return std::nullopt;
    const NodeDefinition* def = definitions[node];
    return NodeTyping{PortTypes(inputTypes.data() + firstInput[node], def->inputs.size()),
                      PortTypes(outputTypes.data() + firstOutput[node], def->outputs.size())};
}

std::optional<NodeTyping> GraphTyping::find(const std::string& id) const {
    const int i = indexOf(id);
    return i < 0 ? std::nullopt : at(static_cast<size_t>(i));
}

int GraphTyping::indexOf(const std::string& id) const {
    const size_t k = ids.find(id);
    return k == StringTable::npos ? -1 : static_cast<int>(firstWithId[k]);
}

int mutedInput(const GraphTyping& typing, size_t node, size_t output) {
    const NodeDefinition* d = typing.definitions[node];
    int unlinked = -1;
    for (size_t in = 0; in < d->inputs.size(); ++in) {
        if (d->inputs[in].isFunction() || typing.inputType(node, in) != typing.outputType(node, output)) continue;
        if (typing.link(node, in).node >= 0) return static_cast<int>(in);
        if (unlinked < 0) unlinked = static_cast<int>(in);
    }
    return unlinked;
}

size_t GraphTyping::typedCount() const {
    return static_cast<size_t>(std::count(typed.begin(), typed.end(), true));
}

std::string settingValue(const Node& node, const SettingDef& def) {
    const Json* v = node.setting(def.name);
    return v && v->is_string() ? v->get<std::string>() : def.defaultValue;
}

ValueType resolveSettingType(const Node& node, const NodeDefinition& def, const PortType& type) {
    if (type.kind == PortType::Kind::Fixed) return type.fixed;
    if (type.kind == PortType::Kind::FromSetting) {
        if (const SettingDef* s = def.findSetting(type.setting))
            if (auto t = parseTypeName(settingValue(node, *s))) return *t;
    }
    return ValueType::Float;
}

namespace {

size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// " (did you mean "x"?)" for the closest candidate, if it is close.
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best;
    size_t bestDistance = 3;
    for (const auto& c : candidates) {
        const size_t d = editDistance(word, c);
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best.empty() ? "" : " (did you mean \"" + best + "\"?)";
}

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out.empty() ? "none" : out;
}

template <typename Defs>
std::vector<std::string> namesOf(const Defs& defs) {
    std::vector<std::string> out;
    for (const auto& d : defs) out.push_back(d.name);
    return out;
}

std::string shapeName(int size) {
    return size == 1 ? "a number" : "an array of " + std::to_string(size) + " numbers";
}

class Validator {
public:
    // `body`: the graph is that group's nodes (its root is a group_output, not an output).
    Validator(const Graph& g, const NodeRegistry& r, bool checkFiles, GraphTyping& typing, const Group* body = nullptr)
        : m_graph(g), m_registry(r), m_checkFiles(checkFiles), m_typing(typing), m_body(body) {}

    std::vector<Diagnostic> run() {
        indexNodes();
        for (size_t i = 0; i < m_graph.nodes.size(); ++i) checkNode(i);
        checkOutputs();
        const std::vector<size_t> order = topologicalOrder();
        typeNodes(order);
        return std::move(m_diagnostics);
    }

private:
    std::string nodePath(size_t i) const { return "/nodes/" + std::to_string(i); }
    std::string label(const Node& n) const { return "node \"" + n.id + "\" (" + n.type + ")"; }

    void error(const std::string& path, const std::string& message, const std::string& node, const std::string& field) {
        Diagnostic d;
        d.message = message;
        d.node = node;
        d.field = field;
        d.path = path;
        m_diagnostics.push_back(std::move(d));
    }

    // Ids, definitions, and the per-port arrays: a slot per definition input and output.
    void indexNodes() {
        const size_t count = m_graph.nodes.size();
        m_typing = {};
        m_typing.ids.reserve(count, count * 8);  // an estimate of the characters: it grows if short
        m_typing.firstWithId.reserve(count);
        m_typing.definitions.assign(count, nullptr);
        m_typing.typed.assign(count, false);
        m_typing.firstInput.resize(count);
        m_typing.firstOutput.resize(count);
        m_duplicate.assign(count, false);
        size_t inputs = 0, outputs = 0;
        for (size_t i = 0; i < count; ++i) {
            const Node& n = m_graph.nodes[i];
            bool fresh = false;
            const size_t id = m_typing.ids.insert(n.id, &fresh);
            if (fresh) m_typing.firstWithId.push_back(i);
            if (!fresh) {
                m_duplicate[i] = true;
                const std::string first = std::to_string(m_typing.firstWithId[id]);
                error(nodePath(i) + "/id",
                      "node \"" + n.id + "\": duplicate id (also node " + first + "); ids must be unique", n.id, "id");
            }
            std::string codeError;
            const NodeDefinition* def = m_registry.resolve(n, &codeError);
            m_typing.definitions[i] = def;
            if (!codeError.empty())
                error(nodePath(i) + "/settings/code", "node \"" + n.id + "\" (" + n.type + "): setting \"code\": " + codeError,
                      n.id, "code");
            if (!def && (n.type == kGroupInputType || n.type == kGroupOutputType))
                error(nodePath(i) + "/type", "node \"" + n.id + "\": a " + n.type + " belongs inside a group's nodes (\"groups\")",
                      n.id, "type");
            else if (!def && !n.type.empty())
                error(nodePath(i) + "/type", "node \"" + n.id + "\": unknown node type \"" + n.type + "\"" +
                                                 suggestion(n.type, m_registry.typeNames()) +
                                                 "; `shadegraph nodes` lists the types", n.id, "type");
            m_typing.firstInput[i] = inputs;
            m_typing.firstOutput[i] = outputs;
            if (def) {
                inputs += def->inputs.size();
                outputs += def->outputs.size();
            }
        }
        m_typing.links.resize(inputs);
        m_values.assign(inputs, nullptr);
        m_typing.inputTypes.resize(inputs, ValueType::Float);
        m_typing.outputTypes.resize(outputs, ValueType::Float);
    }

    const NodeDefinition* def(size_t i) const { return m_typing.definitions[i]; }
    // Node i's value of its definition's input k (as Node::input() finds it), or nullptr.
    const InputValue* value(size_t i, size_t k) const { return m_values[m_typing.firstInput[i] + k]; }

    // The link's target by name; the slow way, for the error paths that walk links in file order.
    LinkTarget target(const Link& link) const {
        LinkTarget t;
        t.node = m_typing.indexOf(link.node);
        if (t.node < 0) return t;
        if (const NodeDefinition* d = def(static_cast<size_t>(t.node))) t.output = d->outputIndex(link.output);
        return t;
    }

    void checkNode(size_t i) {
        const Node& n = m_graph.nodes[i];
        const NodeDefinition* def = this->def(i);
        if (!def) return;
        for (const auto& [name, value] : n.inputs) {
            // Paths and labels only when there is something to report: this loop runs for every input.
            auto path = [&, &name = name] { return nodePath(i) + "/inputs/" + name; };
            const int k = def->inputIndex(name);
            if (k < 0) {
                error(path(), label(n) + ": unknown input \"" + name + "\"" + suggestion(name, namesOf(def->inputs)) +
                                  " (inputs: " + joined(namesOf(def->inputs)) + ")", n.id, name);
                continue;
            }
            const InputDef& in = def->inputs[static_cast<size_t>(k)];
            // The first input of a name counts, as in Node::input().
            const size_t slot = m_typing.firstInput[i] + static_cast<size_t>(k);
            const bool first = !m_values[slot];
            if (first) m_values[slot] = &value;
            if (const Link* link = asLink(value)) {
                const LinkTarget t = target(*link);
                if (first) m_typing.links[slot] = t;
                if (t.node < 0) {
                    error(path() + "/link", label(n) + ": input \"" + name + "\" links to missing node \"" + link->node + "\"",
                          n.id, name);
                } else if (const NodeDefinition* src = this->def(static_cast<size_t>(t.node)); src && t.output < 0) {
                    error(path() + "/link", label(n) + ": input \"" + name + "\" links to unknown output \"" + link->output +
                                                "\" of node \"" + link->node + "\" (outputs: " + joined(namesOf(src->outputs)) + ")",
                          n.id, name);
                }
            } else {
                const Value& constant = *asConstant(value);
                // Shaders compute in 32-bit floats: a larger constant would be infinite (and not GLSL).
                for (int c = 0; c < constant.size; ++c)
                    if (!(std::fabs(constant.v[c]) <= std::numeric_limits<float>::max())) {
                        error(path(), label(n) + ": input \"" + name + "\": " + Json(constant.v[c]).dump() +
                                          " is beyond the range of a 32-bit float (about 3.4e38)", n.id, name);
                        break;
                    }
                if (in.type.kind != PortType::Kind::Generic) {
                    const int want = componentCount(resolveSettingType(n, *def, in.type));
                    if (want != constant.size)
                        error(path(), label(n) + ": input \"" + name + "\" expects " + std::string(typeName(*typeWithComponents(want))) +
                                          " (" + shapeName(want) + "), got " + shapeName(constant.size), n.id, name);
                }
            }
        }
        if (m_checkFiles)
            for (const auto& s : def->settings)
                if (s.kind == SettingDef::Kind::File) checkFile(i, s);
        for (const auto& [name, value] : n.settings) {
            auto path = [&, &name = name] { return nodePath(i) + "/settings/" + name; };
            const SettingDef* s = def->findSetting(name);
            if (!s) {
                error(path(), label(n) + ": unknown setting \"" + name + "\"" + suggestion(name, namesOf(def->settings)) +
                                  " (settings: " + joined(namesOf(def->settings)) + ")", n.id, name);
            } else if (!value.is_string()) {
                error(path(), label(n) + ": setting \"" + name + "\" must be a string", n.id, name);
            } else if (s->kind == SettingDef::Kind::Enum &&
                       std::find(s->values.begin(), s->values.end(), value.get<std::string>()) == s->values.end()) {
                error(path(), label(n) + ": unknown " + name + " \"" + value.get<std::string>() + "\"" +
                                  suggestion(value.get<std::string>(), s->values) + " (expected one of: " + joined(s->values) + ")",
                      n.id, name);
            }
        }
    }

    void checkOutputs() {
        if (m_body) return checkGroupOutputs();
        std::vector<size_t> outputs;
        for (size_t i = 0; i < m_graph.nodes.size(); ++i)
            if (def(i) && def(i)->isOutput) outputs.push_back(i);
        if (outputs.empty()) error("/nodes", "the graph has no output node; add one node of type \"output\"", "", "nodes");
        for (size_t i : outputs)
            if (m_graph.nodes[i].mute) {
                error(nodePath(i) + "/mute", "node \"" + m_graph.nodes[i].id + "\": the output node cannot be muted; the mute is ignored",
                      m_graph.nodes[i].id, "mute");
                m_diagnostics.back().severity = Severity::Warning;
            }
        for (size_t k = 1; k < outputs.size(); ++k) {
            const Node& n = m_graph.nodes[outputs[k]];
            error(nodePath(outputs[k]), "node \"" + n.id + "\": a second output node (the first is \"" +
                                            m_graph.nodes[outputs[0]].id + "\"); a graph has exactly one", n.id, "type");
        }
    }

    // A group's nodes end in exactly one group_output; the graph's output node is not among them.
    void checkGroupOutputs() {
        std::vector<size_t> outputs;
        for (size_t i = 0; i < m_graph.nodes.size(); ++i) {
            const NodeDefinition* d = def(i);
            if (!d || !d->isOutput) continue;
            const Node& n = m_graph.nodes[i];
            if (d->groupRole == NodeDefinition::GroupRole::Output) outputs.push_back(i);
            else error(nodePath(i) + "/type", "node \"" + n.id + "\": the output node belongs to the graph, not inside a group (use group_output)", n.id, "type");
            if (n.mute) error(nodePath(i) + "/mute", "node \"" + n.id + "\": a group_output cannot be muted", n.id, "mute");
        }
        if (outputs.empty())
            error("/nodes", "the group has no group_output node; add one: its inputs are the group's outputs", "", "nodes");
        for (size_t k = 1; k < outputs.size(); ++k) {
            const Node& n = m_graph.nodes[outputs[k]];
            error(nodePath(outputs[k]), "node \"" + n.id + "\": a second group_output node (the first is \"" +
                                            m_graph.nodes[outputs[0]].id + "\"); a group has exactly one", n.id, "type");
        }
    }

    // Calls f(source, node) for every resolved link between nodes that take part in typing.
    template <typename F>
    void forEachLink(F f) const {
        for (size_t i = 0; i < m_graph.nodes.size(); ++i) {
            if (!def(i) || m_duplicate[i]) continue;
            for (size_t k = 0; k < def(i)->inputs.size(); ++k)
                if (const LinkTarget& t = m_typing.link(i, k); t.resolved()) f(static_cast<size_t>(t.node), i);
        }
    }

    // Kahn's algorithm over resolvable links; every node left over lies on or behind a cycle.
    std::vector<size_t> topologicalOrder() {
        const size_t count = m_graph.nodes.size();
        // The dependents of node s are dependents[first[s]] .. dependents[first[s + 1] - 1], in node order.
        std::vector<size_t> pending(count, 0), first(count + 1, 0);
        forEachLink([&](size_t src, size_t node) {
            ++first[src + 1];
            ++pending[node];
        });
        for (size_t s = 0; s < count; ++s) first[s + 1] += first[s];
        std::vector<size_t> dependents(first[count]);
        std::vector<size_t> fill(first.begin(), first.end() - 1);
        forEachLink([&](size_t src, size_t node) { dependents[fill[src]++] = node; });

        std::vector<size_t> order;
        order.reserve(count);
        for (size_t i = 0; i < count; ++i)
            if (pending[i] == 0) order.push_back(i);
        for (size_t k = 0; k < order.size(); ++k)
            for (size_t d = first[order[k]]; d < first[order[k] + 1]; ++d)
                if (--pending[dependents[d]] == 0) order.push_back(dependents[d]);
        if (order.size() < count) reportCycles(pending);
        return order;
    }

    void reportCycles(const std::vector<size_t>& pending) {
        std::vector<bool> reported(pending.size(), false);
        std::vector<bool> walked(pending.size(), false);  // so that each node is walked once: linear
        for (size_t start = 0; start < pending.size(); ++start) {
            if (pending[start] == 0 || walked[start]) continue;
            // Walk upstream along links into blocked nodes until a node repeats: that loop is a cycle.
            // A walk that reaches a node an earlier walk went through would find that walk's cycle.
            std::vector<size_t> walk;
            std::unordered_map<size_t, size_t> seenAt;
            size_t current = start;
            bool joinedEarlierWalk = false;
            while (!seenAt.count(current)) {
                if (walked[current]) {
                    joinedEarlierWalk = true;
                    break;
                }
                seenAt[current] = walk.size();
                walk.push_back(current);
                size_t next = current;
                for (const auto& [name, value] : m_graph.nodes[current].inputs) {
                    const Link* link = asLink(value);
                    if (!link || !def(current)->findInput(name)) continue;
                    const LinkTarget t = target(*link);
                    if (t.resolved() && pending[static_cast<size_t>(t.node)] > 0) {
                        next = static_cast<size_t>(t.node);
                        break;
                    }
                }
                current = next;
            }
            for (size_t w : walk) walked[w] = true;
            if (joinedEarlierWalk) continue;
            // The loop in data-flow order, starting from its first node in the file.
            std::vector<size_t> cycle(walk.rbegin(), walk.rend() - static_cast<long>(seenAt[current]));
            if (std::any_of(cycle.begin(), cycle.end(), [&](size_t c) { return reported[c]; })) continue;
            std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
            std::string text;
            for (size_t c : cycle) text += "\"" + m_graph.nodes[c].id + "\" -> ";
            text += "\"" + m_graph.nodes[cycle.front()].id + "\"";
            for (size_t c : cycle) reported[c] = true;
            const Node& n = m_graph.nodes[cycle.front()];
            error(nodePath(cycle.front()), "node \"" + n.id + "\": links form a cycle " + text +
                                               "; a shading network must be acyclic", n.id, "inputs");
        }
    }

    // The type that reaches input k of node i: the linked output's, the constant's shape, or the default's.
    std::optional<ValueType> sourceType(size_t i, size_t k) const {
        const InputDef& in = def(i)->inputs[k];
        const InputValue* v = value(i, k);
        if (!v)
            return in.contextDefault.empty() ? *typeWithComponents(in.defaultValue.size)
                                             : findContextValue(in.contextDefault)->type;
        if (!asLink(*v)) return typeWithComponents(asConstant(*v)->size);
        const LinkTarget& t = m_typing.link(i, k);
        if (!t.resolved() || !m_typing.typed[static_cast<size_t>(t.node)]) return std::nullopt;
        return m_typing.outputType(static_cast<size_t>(t.node), static_cast<size_t>(t.output));
    }

    void typeNodes(const std::vector<size_t>& order) {
        std::vector<std::optional<ValueType>> sources;  // reused: no allocation per node
        for (size_t i : order) {
            const Node& n = m_graph.nodes[i];
            const NodeDefinition* def = this->def(i);
            if (!def || m_duplicate[i]) continue;
            sources.clear();
            for (size_t k = 0; k < def->inputs.size(); ++k) sources.push_back(sourceType(i, k));
            int generic = 1;
            for (size_t k = 0; k < def->inputs.size(); ++k)
                if (def->inputs[k].type.kind == PortType::Kind::Generic && sources[k])
                    generic = std::max(generic, componentCount(*sources[k]));
            auto resolve = [&](const PortType& t) {
                return t.kind == PortType::Kind::Generic ? *typeWithComponents(generic) : resolveSettingType(n, *def, t);
            };
            ValueType* inputs = m_typing.inputTypes.data() + m_typing.firstInput[i];
            for (size_t k = 0; k < def->inputs.size(); ++k) {
                const InputDef& in = def->inputs[k];
                inputs[k] = resolve(in.type);
                const InputValue* v = value(i, k);
                const Link* link = v ? asLink(*v) : nullptr;
                if (link && sources[k] && !canCoerce(*sources[k], inputs[k])) {
                    error(nodePath(i) + "/inputs/" + in.name + "/link",
                          label(n) + ": input \"" + in.name + "\" expects " + std::string(typeName(inputs[k])) +
                              ", got " + std::string(typeName(*sources[k])) + " from \"" + link->node + "." + link->output +
                              "\" (a vector does not become a float implicitly: pick a component with a split node)",
                          n.id, in.name);
                }
            }
            ValueType* outputs = m_typing.outputTypes.data() + m_typing.firstOutput[i];
            for (size_t k = 0; k < def->outputs.size(); ++k) outputs[k] = resolve(def->outputs[k].type);
            m_typing.typed[i] = true;
        }
    }

    void checkFile(size_t i, const SettingDef& s) {
        const Node& n = m_graph.nodes[i];
        const Json* v = n.setting(s.name);
        const std::string path = nodePath(i) + "/settings/" + s.name;
        if (!v || (v->is_string() && v->get<std::string>().empty())) {
            error(path, label(n) + ": setting \"" + s.name + "\" is empty; choose a file", n.id, s.name);
            return;
        }
        if (!v->is_string()) return;
        const std::filesystem::path file = resolvePath(m_graph, v->get<std::string>());
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec))
            error(path, label(n) + ": setting \"" + s.name + "\": file not found: " + file.string(), n.id, s.name);
    }

    const Graph& m_graph;
    const NodeRegistry& m_registry;
    bool m_checkFiles;
    GraphTyping& m_typing;
    const Group* m_body;
    std::vector<bool> m_duplicate;  // per node: a later node with an id taken before
    std::vector<const InputValue*> m_values;  // per definition input, laid out like m_typing.links
    std::vector<Diagnostic> m_diagnostics;
};

}  // namespace

std::filesystem::path resolvePath(const Graph& graph, const std::string& file) {
    const std::filesystem::path p(file);
    return (p.is_absolute() ? p : graph.baseDir / p).lexically_normal();
}

std::vector<Diagnostic> checkConfinement(const Graph& graph, const NodeRegistry& registry) {
    std::vector<Diagnostic> out;
    std::error_code ec;
    const std::filesystem::path folder = std::filesystem::weakly_canonical(std::filesystem::absolute(graph.baseDir, ec), ec);
    // The graph's nodes and its own groups' (a library is the user's own, not from elsewhere).
    std::vector<std::tuple<const Node*, std::string, std::string>> nodes;  // node, its path, its JSON path
    for (size_t i = 0; i < graph.nodes.size(); ++i) nodes.emplace_back(&graph.nodes[i], graph.nodes[i].id, "/nodes/" + std::to_string(i));
    const auto paths = groupPaths(graph);
    for (const Group& g : graph.groups)
        if (g.library.empty())
            for (size_t i = 0; i < g.nodes.size(); ++i)
                nodes.emplace_back(&g.nodes[i], paths.at(g.name) + "/" + g.nodes[i].id, "/groups/" + g.name + "/nodes/" + std::to_string(i));
    auto outside = [&](const std::string& file) {
        const std::filesystem::path real = std::filesystem::weakly_canonical(resolvePath(graph, file), ec);
        const std::filesystem::path inside = real.lexically_relative(folder);
        return ec || inside.empty() || *inside.begin() == "..";
    };
    if (isMeshFile(graph.preview.mesh) && outside(graph.preview.mesh)) {
        Diagnostic d;
        d.field = "mesh";
        d.path = "/preview/mesh";
        d.message = "preview: mesh file \"" + graph.preview.mesh + "\" is outside the graph's folder " + folder.string() +
                    " (refused by --confine)";
        out.push_back(std::move(d));
    }
    const Environment& environment = graph.preview.environment;
    if (environment.enabled && !environment.file.empty() && outside(environment.file)) {
        Diagnostic d;
        d.field = "file";
        d.path = "/preview/environment/file";
        d.message = "preview: environment file \"" + environment.file + "\" is outside the graph's folder " + folder.string() +
                    " (refused by --confine)";
        out.push_back(std::move(d));
    }
    for (const auto& [node, id, at] : nodes) {
        const Node& n = *node;
        const NodeDefinition* def = registry.resolve(n);
        if (!def) continue;
        for (const SettingDef& s : def->settings) {
            const std::string file = s.kind == SettingDef::Kind::File ? settingValue(n, s) : "";
            if (file.empty() || !outside(file)) continue;
            Diagnostic d;
            d.node = id;
            d.field = s.name;
            d.path = at + "/settings/" + s.name;
            d.message = "node \"" + n.id + "\" (" + n.type + "): setting \"" + s.name + "\": \"" + file +
                        "\" is outside the graph's folder " + folder.string() + " (refused by --confine)";
            out.push_back(std::move(d));
        }
    }
    return out;
}

std::string storedPath(const Graph& graph, const std::filesystem::path& file) {
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(file, ec).lexically_normal();
    if (graph.baseDir.empty() || ec) return absolute.generic_string();
    const std::filesystem::path base = std::filesystem::absolute(graph.baseDir, ec).lexically_normal();
    const std::filesystem::path relative = absolute.lexically_relative(base);
    const bool under = !ec && !relative.empty() && *relative.begin() != "..";
    return (under ? relative : absolute).generic_string();
}

namespace {

constexpr size_t kMaxGroupDepth = 64;  // groups inside groups, as deep as a graph may nest them

// Groups that use themselves, directly or through others: an error per cycle naming the chain.
void checkGroupCycles(const Graph& graph, std::vector<Diagnostic>& out) {
    enum class Mark { Unvisited, OnPath, Done };
    std::unordered_map<std::string, Mark> marks;
    for (const Group& g : graph.groups) marks[g.name] = Mark::Unvisited;
    auto usedGroups = [&](const Group& g) {
        std::vector<const Group*> used;
        for (const Node& n : g.nodes)
            if (const Group* u = graph.findGroup(n.type); u && std::find(used.begin(), used.end(), u) == used.end())
                used.push_back(u);
        return used;
    };
    for (const Group& start : graph.groups) {
        if (marks[start.name] != Mark::Unvisited) continue;
        // Depth first, iteratively: (group, the groups it uses, the next of them to visit).
        struct Frame {
            const Group* group;
            std::vector<const Group*> used;
            size_t next = 0;
        };
        std::vector<Frame> path{{&start, usedGroups(start)}};
        marks[start.name] = Mark::OnPath;
        while (!path.empty()) {
            Frame& top = path.back();
            if (top.next == top.used.size()) {
                marks[top.group->name] = Mark::Done;
                path.pop_back();
                continue;
            }
            const Group* next = top.used[top.next++];
            if (marks[next->name] == Mark::OnPath) {
                std::string chain;
                bool inCycle = false;
                for (const Frame& f : path) {
                    inCycle = inCycle || f.group == next;
                    if (inCycle) chain += "\"" + f.group->name + "\" -> ";
                }
                chain += "\"" + next->name + "\"";
                out.push_back({Severity::Error, "group \"" + next->name + "\" uses itself: " + chain +
                                                    "; a group cannot contain an instance of itself",
                               next->name, "nodes", "/groups/" + next->name + "/nodes", ""});
            } else if (marks[next->name] == Mark::Unvisited) {
                marks[next->name] = Mark::OnPath;
                path.push_back({next, usedGroups(*next)});
            }
        }
    }
}

// Groups nested deeper than kMaxGroupDepth (code generation follows nesting by recursion: a bound
// keeps it off the stack's end). For graphs without cycles among their groups (those are errors).
void checkGroupDepth(const Graph& graph, std::vector<Diagnostic>& out) {
    std::unordered_map<std::string, size_t> depth;  // 1 for a group that uses none
    for (const Group& start : graph.groups) {
        std::vector<std::pair<const Group*, bool>> stack{{&start, false}};  // (group, its users done)
        while (!stack.empty()) {
            auto [g, expanded] = stack.back();
            stack.pop_back();
            if (depth.count(g->name)) continue;
            std::vector<const Group*> used;
            for (const Node& n : g->nodes)
                if (const Group* u = graph.findGroup(n.type)) used.push_back(u);
            if (!expanded) {
                stack.push_back({g, true});
                for (const Group* u : used)
                    if (!depth.count(u->name)) stack.push_back({u, false});
                continue;
            }
            size_t d = 1;
            for (const Group* u : used) d = std::max(d, 1 + depth[u->name]);
            depth[g->name] = d;
            if (d == kMaxGroupDepth + 1)
                out.push_back({Severity::Error, "group \"" + g->name + "\" nests groups more than " + std::to_string(kMaxGroupDepth) +
                                                    " deep; flatten some of them",
                               g->name, "nodes", "/groups/" + g->name + "/nodes", ""});
        }
    }
}

using SampledInputs = std::unordered_map<std::string, std::set<std::string>>;  // group -> its sampled interface inputs

// The interface inputs of `group` that its function inputs sample (bump's height reads them),
// those of the groups inside it (`nested`) included: what a nested instance's sampled input reads
// through this group's group_input is sampled here too.
std::set<std::string> sampledInterfaceInputs(const Group& group, const NodeRegistry& types, const SampledInputs& nested) {
    std::set<std::string> sampled;
    auto find = [&](const std::string& id) -> const Node* {
        for (const Node& n : group.nodes)
            if (n.id == id) return &n;
        return nullptr;
    };
    for (const Node& n : group.nodes) {
        const NodeDefinition* def = types.resolve(n);
        if (!def) continue;
        const auto inner = nested.find(n.type);
        for (const InputDef& in : def->inputs) {
            const bool sampledHere = in.isFunction() || (inner != nested.end() && inner->second.count(in.name));
            const InputValue* v = sampledHere ? n.input(in.name) : nullptr;
            const Link* link = v ? asLink(*v) : nullptr;
            if (!link) continue;
            std::vector<Link> upstream{*link};
            std::set<std::string> walked;
            while (!upstream.empty()) {
                const Link l = upstream.back();
                upstream.pop_back();
                const Node* u = find(l.node);
                if (!u) continue;
                if (u->type == kGroupInputType) sampled.insert(l.output);
                if (!walked.insert(l.node).second) continue;
                for (const auto& [name, value] : u->inputs)
                    if (const Link* next = asLink(value)) upstream.push_back(*next);
            }
        }
    }
    return sampled;
}

// A link into an instance's input that the group's function input samples: the value comes
// from outside, evaluated once at the fragment's own coordinates, not at the samples' offsets
// (a bump of it is flat). Said as a warning on the instance's input.
void checkSampledInterfaces(const Graph& graph, const NodeRegistry& types,
                            const std::unordered_map<std::string, std::string>& paths, std::vector<Diagnostic>& out) {
    SampledInputs sampled;
    // Outer groups learn from inner ones: until nothing changes (nesting is bounded, and a cycle
    // is an error reported elsewhere, so a few rounds at most).
    for (bool changed = true; changed;) {
        changed = false;
        for (const Group& g : graph.groups) {
            std::set<std::string> now = sampledInterfaceInputs(g, types, sampled);
            if (now.size() != sampled[g.name].size()) changed = true;
            sampled[g.name] = std::move(now);
        }
    }
    auto check = [&](const std::vector<Node>& nodes, const std::string& prefix, const std::string& pathPrefix) {
        for (size_t i = 0; i < nodes.size(); ++i) {
            auto it = sampled.find(nodes[i].type);
            if (it == sampled.end()) continue;
            for (const auto& [name, value] : nodes[i].inputs) {
                const Link* link = asLink(value);
                // Through the enclosing group's group_input: said at that group's instance, if
                // something outside links it there.
                const auto source = std::find_if(nodes.begin(), nodes.end(), [&](const Node& n) { return link && n.id == link->node; });
                if (source != nodes.end() && source->type == kGroupInputType) continue;
                if (link && it->second.count(name))
                    out.push_back({Severity::Warning,
                                   "node \"" + prefix + nodes[i].id + "\" (" + nodes[i].type + "): input \"" + name +
                                       "\" is sampled by a function input inside the group, but a value linked from outside "
                                       "is the fragment's own, not the samples' (a bump of it is flat); move the nodes "
                                       "that compute it into the group",
                                   prefix + nodes[i].id, name, pathPrefix + "/nodes/" + std::to_string(i) + "/inputs/" + name, ""});
            }
        }
    };
    check(graph.nodes, "", "");
    for (const Group& g : graph.groups) {
        const std::string& at = paths.at(g.name);
        check(g.nodes, at + "/", "/groups/" + g.name);
    }
}

// Every problem of the graph's groups: names, cycles, and each group's nodes validated as a graph
// of their own, each problem named by the instance path through which the group is reached.
void checkGroups(const Graph& graph, const NodeRegistry& builtins, const NodeRegistry& types, bool checkFiles,
                 std::vector<Diagnostic>& out) {
    for (const Group& g : graph.groups)
        if (builtins.find(g.name) || g.name == kGroupInputType || g.name == kGroupOutputType)
            out.push_back({Severity::Error, "group \"" + g.name + "\" has the name of a built-in node type; rename the group",
                           g.name, "groups", "/groups/" + g.name, ""});
    const size_t before = out.size();
    checkGroupCycles(graph, out);
    if (out.size() == before) checkGroupDepth(graph, out);  // a cycle has no depth
    const auto paths = groupPaths(graph);
    checkSampledInterfaces(graph, types, paths, out);
    for (const Group& g : graph.groups) {
        // A library's groups were checked when it loaded: only those this graph uses count here.
        if (!g.library.empty() && paths.at(g.name) == g.name) continue;
        const Graph body = groupBody(graph, g);
        const NodeRegistry bodyTypes = bodyRegistry(g, types);
        GraphTyping typing;
        const std::string& at = paths.at(g.name);
        for (Diagnostic& d : Validator(body, bodyTypes, checkFiles, typing, &g).run()) {
            d.message = "in group \"" + g.name + "\"" + (at == g.name ? "" : " (at \"" + at + "\")") + ": " + d.message;
            d.node = d.node.empty() ? at : at + "/" + d.node;
            d.path = "/groups/" + g.name + d.path;
            out.push_back(std::move(d));
        }
    }
}

}  // namespace

std::vector<Diagnostic> validateGraph(const Graph& graph, const NodeRegistry& registry, GraphTyping* typing,
                                      bool checkFiles) {
    GraphTyping local;
    GraphTyping& result = typing ? *typing : local;
    std::vector<Diagnostic> diagnostics;
    if (graph.groups.empty()) {
        diagnostics = Validator(graph, withoutGroups(registry), checkFiles, result).run();
    } else {
        std::shared_ptr<const NodeRegistry> types = registryWithGroups(graph, registry);
        diagnostics = Validator(graph, *types, checkFiles, result).run();
        result.types = types;  // the instances' definitions live there
        checkGroups(graph, withoutGroups(registry), *types, checkFiles, diagnostics);
    }
    std::error_code ec;
    if (checkFiles && isMeshFile(graph.preview.mesh) &&
        !std::filesystem::is_regular_file(resolvePath(graph, graph.preview.mesh), ec)) {
        Diagnostic d;
        d.field = "mesh";
        d.path = "/preview/mesh";
        d.message = "preview: mesh file not found: " + resolvePath(graph, graph.preview.mesh).string();
        diagnostics.push_back(std::move(d));
    }
    const Environment& environment = graph.preview.environment;
    if (checkFiles && environment.enabled && !environment.file.empty() &&
        !std::filesystem::is_regular_file(resolvePath(graph, environment.file), ec)) {
        Diagnostic d;
        d.field = "file";
        d.path = "/preview/environment/file";
        d.message = "preview: environment file not found: " + resolvePath(graph, environment.file).string();
        diagnostics.push_back(std::move(d));
    }
    return diagnostics;
}

std::vector<std::string> nodesReadingTexcoord(const Graph& graph, const NodeRegistry& registry) {
    const auto reads = [&](const Node& n) {
        const NodeDefinition* def = registry.resolve(n);
        if (!def) return false;
        const std::string context = "{{@texcoord}}";
        for (const InputDef& in : def->inputs) {
            const InputValue* value = n.input(in.name);
            if (in.contextDefault == "texcoord" && !value) return true;
            for (const std::string& sample : in.samples)
                if (sample.find(context) != std::string::npos) return true;
        }
        for (const OutputDef& out : def->outputs)
            if (out.expr.find(context) != std::string::npos) return true;
        return false;
    };
    std::vector<std::string> ids;
    for (const Node& n : graph.nodes)
        if (reads(n)) ids.push_back(n.id);
    for (const Group& g : graph.groups)
        for (const Node& n : g.nodes)
            if (reads(n)) ids.push_back(g.name + "/" + n.id);
    return ids;
}

Preview scenePreview(const Graph& graph) {
    Preview preview = graph.preview;
    if (isMeshFile(preview.mesh)) preview.mesh = resolvePath(graph, preview.mesh).string();
    if (!preview.environment.file.empty()) preview.environment.file = resolvePath(graph, preview.environment.file).string();
    return preview;
}

}  // namespace graph
