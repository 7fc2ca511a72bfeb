// Graph validation: structure, catalogue, cycles (iteratively: depth never follows the input), types.
#include "graph/validate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

namespace graph {

const NodeTyping* GraphTyping::find(const std::string& id) const {
    auto it = nodes.find(id);
    return it == nodes.end() ? nullptr : &it->second;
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
    Validator(const Graph& g, const NodeRegistry& r, bool checkFiles) : m_graph(g), m_registry(r), m_checkFiles(checkFiles) {}

    std::vector<Diagnostic> run(GraphTyping* typing) {
        indexNodes();
        for (size_t i = 0; i < m_graph.nodes.size(); ++i) checkNode(i);
        checkOutputs();
        const std::vector<size_t> order = topologicalOrder();
        typeNodes(order, typing);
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

    void indexNodes() {
        m_defs.assign(m_graph.nodes.size(), nullptr);
        for (size_t i = 0; i < m_graph.nodes.size(); ++i) {
            const Node& n = m_graph.nodes[i];
            auto [it, fresh] = m_index.emplace(n.id, i);
            if (!fresh)
                error(nodePath(i) + "/id", "node \"" + n.id + "\": duplicate id (also node " + std::to_string(it->second) +
                                               "); ids must be unique", n.id, "id");
            std::string codeError;
            m_defs[i] = m_registry.resolve(n, &codeError);
            if (!codeError.empty())
                error(nodePath(i) + "/settings/code", "node \"" + n.id + "\" (" + n.type + "): setting \"code\": " + codeError,
                      n.id, "code");
            if (!m_defs[i] && !n.type.empty())
                error(nodePath(i) + "/type", "node \"" + n.id + "\": unknown node type \"" + n.type + "\"" +
                                                 suggestion(n.type, m_registry.typeNames()) +
                                                 "; `shadegraph nodes` lists the types", n.id, "type");
        }
    }

    // The node a link points at, if it exists and has that output.
    const NodeDefinition* linkTarget(const Link& link, size_t& index) const {
        auto it = m_index.find(link.node);
        if (it == m_index.end()) return nullptr;
        index = it->second;
        const NodeDefinition* def = m_defs[index];
        return def && def->findOutput(link.output) ? def : nullptr;
    }

    void checkNode(size_t i) {
        const Node& n = m_graph.nodes[i];
        const NodeDefinition* def = m_defs[i];
        if (!def) return;
        for (const auto& [name, value] : n.inputs) {
            const std::string path = nodePath(i) + "/inputs/" + name;
            const InputDef* in = def->findInput(name);
            if (!in) {
                error(path, label(n) + ": unknown input \"" + name + "\"" + suggestion(name, namesOf(def->inputs)) +
                                " (inputs: " + joined(namesOf(def->inputs)) + ")", n.id, name);
                continue;
            }
            if (const Link* link = asLink(value)) {
                auto it = m_index.find(link->node);
                if (it == m_index.end()) {
                    error(path + "/link", label(n) + ": input \"" + name + "\" links to missing node \"" + link->node + "\"",
                          n.id, name);
                } else if (const NodeDefinition* src = m_defs[it->second]; src && !src->findOutput(link->output)) {
                    error(path + "/link", label(n) + ": input \"" + name + "\" links to unknown output \"" + link->output +
                                              "\" of node \"" + link->node + "\" (outputs: " + joined(namesOf(src->outputs)) + ")",
                          n.id, name);
                }
            } else {
                const Value& constant = *asConstant(value);
                // Shaders compute in 32-bit floats: a larger constant would be infinite (and not GLSL).
                for (int c = 0; c < constant.size; ++c)
                    if (!(std::fabs(constant.v[c]) <= std::numeric_limits<float>::max())) {
                        error(path, label(n) + ": input \"" + name + "\": " + Json(constant.v[c]).dump() +
                                        " is beyond the range of a 32-bit float (about 3.4e38)", n.id, name);
                        break;
                    }
                if (in->type.kind != PortType::Kind::Generic) {
                    const int want = componentCount(resolveSettingType(n, *def, in->type));
                    if (want != constant.size)
                        error(path, label(n) + ": input \"" + name + "\" expects " + std::string(typeName(*typeWithComponents(want))) +
                                        " (" + shapeName(want) + "), got " + shapeName(constant.size), n.id, name);
                }
            }
        }
        if (m_checkFiles)
            for (const auto& s : def->settings)
                if (s.kind == SettingDef::Kind::File) checkFile(i, s);
        for (const auto& [name, value] : n.settings) {
            const std::string path = nodePath(i) + "/settings/" + name;
            const SettingDef* s = def->findSetting(name);
            if (!s) {
                error(path, label(n) + ": unknown setting \"" + name + "\"" + suggestion(name, namesOf(def->settings)) +
                                " (settings: " + joined(namesOf(def->settings)) + ")", n.id, name);
            } else if (!value.is_string()) {
                error(path, label(n) + ": setting \"" + name + "\" must be a string", n.id, name);
            } else if (s->kind == SettingDef::Kind::Enum &&
                       std::find(s->values.begin(), s->values.end(), value.get<std::string>()) == s->values.end()) {
                error(path, label(n) + ": unknown " + name + " \"" + value.get<std::string>() + "\"" +
                                suggestion(value.get<std::string>(), s->values) + " (expected one of: " + joined(s->values) + ")",
                      n.id, name);
            }
        }
    }

    void checkOutputs() {
        std::vector<size_t> outputs;
        for (size_t i = 0; i < m_graph.nodes.size(); ++i)
            if (m_defs[i] && m_defs[i]->isOutput) outputs.push_back(i);
        if (outputs.empty()) error("/nodes", "the graph has no output node; add one node of type \"output\"", "", "nodes");
        for (size_t k = 1; k < outputs.size(); ++k) {
            const Node& n = m_graph.nodes[outputs[k]];
            error(nodePath(outputs[k]), "node \"" + n.id + "\": a second output node (the first is \"" +
                                            m_graph.nodes[outputs[0]].id + "\"); a graph has exactly one", n.id, "type");
        }
    }

    // Kahn's algorithm over resolvable links; every node left over lies on or behind a cycle.
    std::vector<size_t> topologicalOrder() {
        const size_t count = m_graph.nodes.size();
        std::vector<std::vector<size_t>> dependents(count);
        std::vector<size_t> pending(count, 0);
        for (size_t i = 0; i < count; ++i) {
            if (!m_defs[i] || m_index.at(m_graph.nodes[i].id) != i) continue;
            for (const auto& [name, value] : m_graph.nodes[i].inputs) {
                const Link* link = asLink(value);
                size_t src = 0;
                if (!link || !m_defs[i]->findInput(name) || !linkTarget(*link, src)) continue;
                dependents[src].push_back(i);
                ++pending[i];
            }
        }
        std::vector<size_t> order;
        for (size_t i = 0; i < count; ++i)
            if (pending[i] == 0) order.push_back(i);
        for (size_t k = 0; k < order.size(); ++k)
            for (size_t d : dependents[order[k]])
                if (--pending[d] == 0) order.push_back(d);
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
                    size_t src = 0;
                    const Link* link = asLink(value);
                    if (link && m_defs[current]->findInput(name) && linkTarget(*link, src) && pending[src] > 0) {
                        next = src;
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

    void typeNodes(const std::vector<size_t>& order, GraphTyping* typing) {
        GraphTyping local;
        GraphTyping& types = typing ? *typing : local;
        for (size_t i : order) {
            const Node& n = m_graph.nodes[i];
            const NodeDefinition* def = m_defs[i];
            if (!def || m_index.at(n.id) != i) continue;
            // The source type of every input: linked output, constant shape, or default.
            std::vector<std::optional<ValueType>> sources(def->inputs.size());
            for (size_t k = 0; k < def->inputs.size(); ++k) {
                const InputDef& in = def->inputs[k];
                const InputValue* v = n.input(in.name);
                if (!v) {
                    sources[k] = in.contextDefault.empty() ? *typeWithComponents(in.defaultValue.size)
                                                           : findContextValue(in.contextDefault)->type;
                } else if (const Link* link = asLink(*v)) {
                    size_t src = 0;
                    if (linkTarget(*link, src))
                        if (const NodeTyping* t = types.find(link->node))
                            sources[k] = t->outputs[m_defs[src]->outputIndex(link->output)];
                } else {
                    sources[k] = typeWithComponents(asConstant(*v)->size);
                }
            }
            int generic = 1;
            for (size_t k = 0; k < def->inputs.size(); ++k)
                if (def->inputs[k].type.kind == PortType::Kind::Generic && sources[k])
                    generic = std::max(generic, componentCount(*sources[k]));
            auto resolve = [&](const PortType& t) {
                return t.kind == PortType::Kind::Generic ? *typeWithComponents(generic) : resolveSettingType(n, *def, t);
            };
            NodeTyping nt;
            for (size_t k = 0; k < def->inputs.size(); ++k) {
                const InputDef& in = def->inputs[k];
                nt.inputs.push_back(resolve(in.type));
                const InputValue* v = n.input(in.name);
                const Link* link = v ? asLink(*v) : nullptr;
                if (link && sources[k] && !canCoerce(*sources[k], nt.inputs.back()))
                    error(nodePath(i) + "/inputs/" + in.name + "/link",
                          label(n) + ": input \"" + in.name + "\" expects " + std::string(typeName(nt.inputs.back())) +
                              ", got " + std::string(typeName(*sources[k])) + " from \"" + link->node + "." + link->output +
                              "\" (a vector does not become a float implicitly: pick a component with a split node)",
                          n.id, in.name);
            }
            for (const auto& out : def->outputs) nt.outputs.push_back(resolve(out.type));
            types.nodes[n.id] = std::move(nt);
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
    std::unordered_map<std::string, size_t> m_index;
    std::vector<const NodeDefinition*> m_defs;
    std::vector<Diagnostic> m_diagnostics;
};

}  // namespace

std::filesystem::path resolvePath(const Graph& graph, const std::string& file) {
    const std::filesystem::path p(file);
    return (p.is_absolute() ? p : graph.baseDir / p).lexically_normal();
}

std::vector<Diagnostic> validateGraph(const Graph& graph, const NodeRegistry& registry, GraphTyping* typing,
                                      bool checkFiles) {
    return Validator(graph, registry, checkFiles).run(typing);
}

}  // namespace graph
