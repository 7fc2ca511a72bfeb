// The GLSL code generator. Node code generation sees only the definition and variable names.
#include "codegen/codegen.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <memory>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "codegen/code_cost.h"
#include "codegen/text.h"
#include "graph/groups.h"
#include "graph/string_table.h"
#include "graph/validate.h"
#include "shaders/embedded.h"

namespace codegen {

using graph::Diagnostic;
using graph::InputDef;
using graph::Node;
using graph::NodeDefinition;
using graph::OutputDef;
using graph::PortType;
using graph::ValueType;

namespace {

// glslFloat() appended to `out`: the packed uniform array alone holds thousands of them.
void appendGlslFloat(Text& out, double x) {
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, static_cast<float>(x));
    const std::string_view s(buf, ec == std::errc() ? static_cast<size_t>(end - buf) : 0);
    out += s;
    if (s.find_first_of(".e") == std::string_view::npos) out += ".0";
}

}  // namespace

std::string glslFloat(double x) {
    Text s;
    appendGlslFloat(s, x);
    return s.str();
}

namespace {

void appendInt(Text& out, size_t n) {
    char buf[24];
    out += std::string_view(buf, static_cast<size_t>(std::to_chars(buf, buf + sizeof buf, n).ptr - buf));
}

// The embedded text of a shared module, stage-specific if there is such a version (an evaluator
// pass's own first, then the fragment stage's).
std::optional<std::string_view> libText(const std::string& name, Stage stage, bool pass) {
    if (pass && stage == Stage::Fragment)
        if (auto t = shaders::findEmbedded("lib/pass/" + name + ".glsl")) return t;
    const std::string stageDir = stage == Stage::Vertex ? "vertex" : "fragment";
    if (auto t = shaders::findEmbedded("lib/" + stageDir + "/" + name + ".glsl")) return t;
    return shaders::findEmbedded("lib/" + name + ".glsl");
}

// A node id as a GLSL identifier fragment: letters and digits kept, anything else one '_'.
// GLSL reserves "gl_" prefixes and "__" anywhere; callers add a prefix and uniqueness.
void appendIdentifierPart(Text& out, const std::string& id) {
    constexpr size_t kMax = 48;  // a readable prefix: glslang refuses names past 1024 characters
    char part[kMax];
    size_t n = 0;
    for (unsigned char c : id) {
        const bool alnum = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
        if (alnum) part[n++] = static_cast<char>(c);
        else if (n > 0 && part[n - 1] != '_') part[n++] = '_';
        if (n == kMax) break;
    }
    while (n > 0 && part[n - 1] == '_') --n;
    if (n == 0) part[n++] = 'x';
    out += std::string_view(part, n);
}

// A comment-safe, ASCII, one-line rendering of user text, appended to `out`.
void appendQuoted(Text& out, const std::string& s) {
    const bool plain = std::all_of(s.begin(), s.end(), [](char c) { return c >= 0x20 && c < 0x7f && c != '"' && c != '\\'; });
    if (!plain) {
        out += graph::Json(s).dump(-1, ' ', true, graph::Json::error_handler_t::replace);
        return;
    }
    out += '"';
    out += s;
    out += '"';
}

std::string quoted(const std::string& s) {
    Text out;
    appendQuoted(out, s);
    return out.str();
}

// Unique GLSL names: a taken name gets "_2", "_3", ... (a 10,000-node graph claims some 17,000).
class NameTable {
public:
    void reserve(size_t names) { m_taken.reserve(names, 16 * names); }
    // `base`, or if that is taken `base_2`, `base_3`, ...: the number of the name claimed.
    size_t claim(std::string_view base) {
        bool added = false;
        size_t number = m_taken.insert(base, &added);
        for (int k = 2; !added; ++k) number = m_taken.insert(std::string(base) + "_" + std::to_string(k), &added);
        return number;
    }
    std::string_view operator[](size_t number) const { return m_taken[number]; }

private:
    graph::StringTable m_taken;
};

constexpr int kNoNode = SourceMap::kNoNode;

// Generated source in one buffer, and for each line the node it came from, as its entry in the
// program's SourceMap. Text is written in place, `e << a << b; e.endLine(node);`, no string per line.
class Emitter {
public:
    Emitter& operator<<(std::string_view text) {
        m_text += text;
        return *this;
    }
    // The buffer, for code that appends to the current line itself (numbers, quoted text).
    Text& text() { return m_text; }
    // Ends the current line; it, and every line of a multi-line text in it, came from `node`.
    void endLine(int node = kNoNode) {
        const std::string_view line = m_text.view().substr(m_lineStart);
        for (size_t at = line.find('\n'); at != std::string_view::npos; at = line.find('\n', at + 1))
            m_nodes.push_back(node);
        m_nodes.push_back(node);
        m_text += '\n';
        m_lineStart = m_text.size();
    }
    void line(std::string_view text, int node = kNoNode) {
        *this << text;
        endLine(node);
    }
    void block(std::string_view text, int node = kNoNode) {
        while (!text.empty() && text.back() == '\n') text.remove_suffix(1);
        line(text, node);
    }
    void reserve(size_t bytes, size_t lines) {
        m_text.reserve(bytes);
        m_nodes.reserve(lines);
    }
    // Another emitter's whole lines, with their source-map entries (the current line must be empty).
    void append(const Emitter& other) {
        m_text += other.source();
        m_nodes.insert(m_nodes.end(), other.m_nodes.begin(), other.m_nodes.end());
        m_lineStart = m_text.size();
    }
    std::string_view source() const { return m_text.view(); }
    const std::vector<int>& nodes() const { return m_nodes; }

private:
    Text m_text;
    size_t m_lineStart = 0;    // where the current line begins in m_text
    std::vector<int> m_nodes;  // per line: an index into SourceMap::nodes, or kNoNode
};

// A stage's source and, per line, its source-map entry.
struct StageCode {
    std::string source;
    std::vector<int> lines;
};

// The emitters' text one after the other, in one allocation of its final size.
StageCode join(std::initializer_list<const Emitter*> parts) {
    StageCode code;
    size_t bytes = 0, lines = 0;
    for (const Emitter* e : parts) {
        bytes += e->source().size();
        lines += e->nodes().size();
    }
    code.source.reserve(bytes);
    code.lines.reserve(lines);
    for (const Emitter* e : parts) {
        code.source += e->source();
        code.lines.insert(code.lines.end(), e->nodes().begin(), e->nodes().end());
    }
    return code;
}

// A piece of a definition's GLSL template: text, or a {{input}}, {{sampler}} or {{@context}}.
struct TemplatePiece {
    enum class Kind { Text, Input, Sampler, Context, UnknownContext, Unknown };
    Kind kind = Kind::Text;
    std::string_view text;  // Text: the text; otherwise the placeholder's name
    size_t input = 0;       // Input: its index in the definition
    const graph::ContextValue* context = nullptr;  // Context
};
using Template = std::vector<TemplatePiece>;

// `templ` (text of `d`, which outlives the result) split at its placeholders.
Template parseTemplate(std::string_view templ, const NodeDefinition& d) {
    using Kind = TemplatePiece::Kind;
    Template pieces;
    size_t pos = 0;
    while (true) {
        const size_t open = templ.find("{{", pos);
        if (open == std::string_view::npos) break;
        const size_t close = templ.find("}}", open);
        if (close == std::string_view::npos) break;
        if (open > pos) pieces.push_back({Kind::Text, templ.substr(pos, open - pos)});
        TemplatePiece p;
        p.text = templ.substr(open + 2, close - open - 2);
        const std::string name(p.text);
        if (!name.empty() && name[0] == '@') {
            p.context = graph::findContextValue(name.substr(1));
            p.kind = p.context ? Kind::Context : Kind::UnknownContext;
        } else if (int k = d.inputIndex(name); k >= 0) {
            p.kind = Kind::Input;
            p.input = static_cast<size_t>(k);
        } else if (std::find(d.samplers.begin(), d.samplers.end(), name) != d.samplers.end()) {
            p.kind = Kind::Sampler;
        } else {
            p.kind = Kind::Unknown;
        }
        pieces.push_back(p);
        pos = close + 2;
    }
    if (pos < templ.size()) pieces.push_back({Kind::Text, templ.substr(pos)});
    return pieces;
}

// Where node code is being emitted: main() or a function input's function of (s, t).
struct Scope {
    std::string texcoord;  // the GLSL that the texture coordinate is there
};

struct FunctionInput {
    size_t node;
    size_t input;
    std::vector<size_t> order;  // the subgraph feeding it, dependencies first
    std::string name;           // GLSL function name
};

constexpr size_t kPlainUniformLimit = 512;
constexpr const char* kPackedArray = "u_params";

// What one program's generators share: the main graph's and each group's write one set of names,
// uniforms, samplers, source-map entries, node code and functions.
struct Shared {
    const graph::Graph* file = nullptr;  // the whole graph: its groups
    std::shared_ptr<const graph::NodeRegistry> types;  // the graph's node types, its groups' included
    std::vector<Diagnostic> diagnostics;
    NameTable names;
    std::vector<UniformInfo> uniforms;
    std::vector<int> uniformEntries;  // per uniform: its node's source-map entry
    std::vector<SamplerInfo> samplers;
    std::vector<int> samplerEntries;  // per sampler: its node's source-map entry
    std::vector<std::string> mapIds;  // the source map's table of node ids
    std::unordered_map<const std::string*, Template> templates;  // by the template text's address
    // The node code the program needs: shared modules, each definition's GLSL once (with the
    // source-map entry of its first node), and the GLSL version all of it needs.
    std::vector<std::string> libs;
    std::vector<const NodeDefinition*> defs;
    std::vector<int> defEntries;
    int version = 330;
    // Functions outside main(): every prototype first, so that any function may call any other.
    Emitter prototypes;
    Emitter functions;
    std::unordered_map<std::string, std::string> groupFunctions;  // group name -> its GLSL function
};

class Generator {
public:
    // The main graph's generator.
    Generator(const graph::Graph& g, const graph::NodeRegistry& r, const Options& o, Shared& shared)
        : Generator(g, r, o, shared, nullptr, "") {}

    Result run() {
        Result result;
        m_diagnostics = graph::validateGraph(m_graph, m_registry, &m_typing, /*checkFiles=*/false);
        m_shared.file = &m_graph;
        m_shared.types = m_typing.types;
        m_used.assign(m_typing.outputTypes.size(), false);
        m_uniformFor.assign(m_typing.links.size(), -1);
        m_mapEntries.assign(m_graph.nodes.size(), kNoNode);
        findPassThroughs();
        if (!findRoot()) {
            result.diagnostics = std::move(m_diagnostics);
            return result;
        }
        order();
        // Several roots: the whole graph's program (its output node too), whose problems all count.
        if (m_options.root && m_options.roots.empty()) keepRelevantDiagnostics();
        if (graph::hasErrors(m_diagnostics)) {
            result.diagnostics = std::move(m_diagnostics);
            return result;
        }
        Program& p = result.program;
        p.graphStage = m_graph.shading == graph::Shading::Vertex && !m_options.bake && !m_options.pass ? Stage::Vertex
                                                                                                   : Stage::Fragment;
        reserve();
        nameEverything();
        StageCode graphStage = emitGraphStage(p.graphStage);
        p.glslVersion = m_shared.version;
        StageCode fixedStage = emitFixedStage(p.graphStage);
        for (const graph::Link& root : m_options.roots) p.previewRoots.push_back(root.node);
        if (m_packedSlots > 0) {
            p.packedArray = kPackedArray;
            p.packedSlots = m_packedSlots;
        }
        StageCode& fragmentStage = p.graphStage == Stage::Fragment ? graphStage : fixedStage;
        StageCode& vertexStage = p.graphStage == Stage::Fragment ? fixedStage : graphStage;
        p.fragmentSource = std::move(fragmentStage.source);
        p.vertexSource = std::move(vertexStage.source);
        p.sourceMap.fragmentLines = std::move(fragmentStage.lines);
        p.sourceMap.vertexLines = std::move(vertexStage.lines);
        p.sourceMap.nodes = std::move(m_mapIds);
        p.uniforms = std::move(m_uniforms);
        p.samplers = std::move(m_samplers);
        result.diagnostics = std::move(m_diagnostics);
        return result;
    }

private:
    // A group's generator: `g` is its nodes as a graph, `r` their types (graph/groups.h).
    Generator(const graph::Graph& g, const graph::NodeRegistry& r, const Options& o, Shared& shared,
              const graph::Group* group, std::string pathPrefix)
        : m_graph(g), m_registry(r), m_options(o), m_shared(shared), m_group(group), m_pathPrefix(std::move(pathPrefix)),
          m_diagnostics(shared.diagnostics), m_names(shared.names), m_uniforms(shared.uniforms),
          m_uniformEntries(shared.uniformEntries), m_samplers(shared.samplers), m_samplerEntries(shared.samplerEntries),
          m_mapIds(shared.mapIds), m_templates(shared.templates) {
        if (group) {
            Text prefix;
            appendIdentifierPart(prefix, group->name);
            m_namePrefix = prefix.str() + "_";
        }
    }

    using GroupRole = NodeDefinition::GroupRole;
    GroupRole role(size_t i) const { return def(i) ? def(i)->groupRole : GroupRole::None; }

    // The GLSL parameter of a group's input k (`input`) or output k: "gi0_scale", "go0_normal".
    std::string groupParameter(bool input, size_t k) const {
        const graph::GroupPort& port = input ? m_group->inputs[k] : m_group->outputs[k];
        Text name;
        name += input ? "gi" : "go";
        appendInt(name, k);
        name += '_';
        appendIdentifierPart(name, port.name);
        return name.str();
    }

    // The group's nodes as `void name(vec2 st, inputs, out outputs)` (with the prototype), and
    // the functions of their function inputs, into the shared functions. Its problems were
    // reported by the graph's validation.
    void emitGroupFunction(const std::string& name) {
        graph::validateGraph(m_graph, m_registry, &m_typing, /*checkFiles=*/false);
        m_used.assign(m_typing.outputTypes.size(), false);
        m_uniformFor.assign(m_typing.links.size(), -1);
        m_mapEntries.assign(m_graph.nodes.size(), kNoNode);
        findPassThroughs();
        if (!findRoot()) return;
        order();
        nameEverything();
        Text params;
        params += "vec2 st";
        for (size_t k = 0; k < m_group->inputs.size(); ++k) {
            const std::string parameter = groupParameter(true, k);
            m_extraParams += ", " + std::string(graph::typeName(m_group->inputs[k].type)) + " " + parameter;
            m_extraArgs += ", " + parameter;
        }
        params += m_extraParams;
        for (size_t k = 0; k < m_group->outputs.size(); ++k) {
            params += ", out ";
            params += graph::typeName(m_group->outputs[k].type);
            params += ' ';
            params += groupParameter(false, k);
        }
        const int owner = mapEntry(m_roots.front());
        m_shared.prototypes << "void " << name << "(" << params.view() << ");";
        m_shared.prototypes.endLine(owner);
        Emitter body;
        body << "void " << name << "(" << params.view() << ") {  // group ";
        appendQuoted(body.text(), m_group->name);
        body.endLine(owner);
        const Scope scope{"st"};
        for (size_t i : m_order) emitNode(body, i, scope);
        body.line("}", owner);
        emitFunctionInputs();
        m_shared.functions.append(body);
        collectCode();
    }

    // The GLSL function of group `group` (generated on first use), called by node `instance`.
    std::string groupFunction(const std::string& group, size_t instance) {
        auto it = m_shared.groupFunctions.find(group);
        if (it != m_shared.groupFunctions.end()) return it->second;
        m_base.clear();
        m_base += "g_";
        appendIdentifierPart(m_base, group);
        const std::string name = claimName(m_base.view());
        m_shared.groupFunctions.emplace(group, name);  // before its nodes: validation refused cycles
        const graph::Group* g = m_shared.file->findGroup(group);
        const graph::Graph body = graph::groupBody(*m_shared.file, *g);
        const graph::NodeRegistry types = graph::bodyRegistry(*g, *m_shared.types);
        Generator(body, types, m_options, m_shared, g, m_pathPrefix + m_graph.nodes[instance].id + "/").emitGroupFunction(name);
        return name;
    }

    // group_output's inputs, assigned to the group function's out parameters.
    void emitGroupOutput(Emitter& body, size_t i, const Scope& scope) {
        const NodeDefinition* d = def(i);
        const int node = mapEntry(i);
        for (size_t k = 0; k < d->inputs.size(); ++k) {
            Text value;
            appendArgument(value, i, k, scope);
            body << "    " << groupParameter(false, k) << " = " << value.view() << ";";
            body.endLine(node);
        }
    }

    void fail(const std::string& message, const std::string& node = "", const std::string& field = "") {
        Diagnostic d;
        d.message = message;
        d.node = node;
        d.field = field;
        m_diagnostics.push_back(std::move(d));
    }

    const NodeDefinition* def(size_t i) const { return m_typing.definitions[i]; }
    // Emitted nodes are typed: validation reported any node that is not, and codegen stops there.
    ValueType inputType(size_t i, size_t k) const { return m_typing.inputType(i, k); }
    ValueType outputType(size_t i, size_t k) const { return m_typing.outputType(i, k); }
    ValueType outputType(const graph::LinkTarget& t) const {
        return outputType(static_cast<size_t>(t.node), static_cast<size_t>(t.output));
    }

    // Node i's entry in the program's source map, which the lines it produces carry; its id goes
    // into the map's table on first use.
    int mapEntry(size_t i) {
        int& entry = m_mapEntries[i];
        if (entry == kNoNode) {
            entry = static_cast<int>(m_mapIds.size());
            m_mapIds.push_back(m_pathPrefix + m_graph.nodes[i].id);
        }
        return entry;
    }

    // Muted nodes and nodes whose outputs are aliases (reroute) have no code: each of their outputs
    // names the value of one of their inputs, or a zero of its type (m_passInput, per output).
    static constexpr int kComputed = -2;  // the output is computed: not a pass-through
    static constexpr int kZero = -1;      // a muted output with no input of its type

    void findPassThroughs() {
        m_passInput.assign(m_typing.outputTypes.size(), kComputed);
        m_passThrough.assign(m_graph.nodes.size(), false);
        m_aliases.assign(m_typing.outputTypes.size(), std::string());
        for (size_t i = 0; i < m_graph.nodes.size(); ++i) {
            const NodeDefinition* d = def(i);
            if (!d || !m_typing.typed[i] || d->outputs.empty()) continue;
            if (d->groupRole == GroupRole::Input) {  // its outputs are the group function's parameters
                m_passThrough[i] = true;
                for (size_t k = 0; k < d->outputs.size(); ++k)
                    m_aliases[m_typing.firstOutput[i] + k] = groupParameter(true, k);
                continue;
            }
            const bool muted = m_graph.nodes[i].mute && !d->isOutput;
            bool passes = true;
            for (size_t k = 0; k < d->outputs.size(); ++k) {
                int& source = m_passInput[m_typing.firstOutput[i] + k];
                if (muted) source = graph::mutedInput(m_typing, i, k);  // kZero if none
                else if (!d->outputs[k].alias.empty()) source = d->inputIndex(d->outputs[k].alias);
                else passes = false;
            }
            m_passThrough[i] = passes;
        }
    }


    // Input k of node i is read: always, unless the node is a pass-through whose outputs pass others.
    bool inputRead(size_t i, size_t k) const {
        if (!m_passThrough[i]) return true;
        for (size_t out = 0; out < def(i)->outputs.size(); ++out)
            if (m_passInput[m_typing.firstOutput[i] + out] == static_cast<int>(k)) return true;
        return false;
    }

    // The node outputs the program previews (Options::root, or each of Options::roots), or else
    // the graph's output node: m_roots, what main() starts from.
    bool findRoot() {
        std::vector<graph::Link> previews = m_group ? std::vector<graph::Link>() : m_options.roots;
        if (previews.empty() && m_options.root && !m_group) previews.push_back(*m_options.root);
        for (const graph::Link& link : previews) {
            const int root = m_typing.indexOf(link.node);
            const NodeDefinition* d = root < 0 ? nullptr : def(static_cast<size_t>(root));
            if (!d || !d->findOutput(link.output)) {
                fail("cannot preview \"" + link.node + "." + link.output + "\": no such node output", link.node);
                return false;
            }
            m_roots.push_back(static_cast<size_t>(root));
            m_previews.push_back(link);
        }
        if (!m_group && m_options.roots.empty() && m_options.root) return true;
        // The graph's output node: main() computes it first (with several roots, the default).
        for (size_t i = 0; i < m_graph.nodes.size(); ++i)
            if (const NodeDefinition* d = def(i); d && d->isOutput) {
                m_roots.insert(m_roots.begin(), i);
                return true;
            }
        return !m_roots.empty();  // else validation already reported the missing output node
    }

    // The node of m_previews[k]: the output node, when there is one in m_roots, comes first.
    size_t previewed(size_t k) const { return m_roots[m_roots.size() - m_previews.size() + k]; }

    // Post-order of the nodes `start` depends on (itself last), iteratively: graph depth never
    // becomes stack depth. Function inputs are not followed; they are queued in m_functions.
    std::vector<size_t> postOrder(size_t start) {
        std::vector<size_t> out;
        std::vector<bool> seen(m_graph.nodes.size(), false);
        appendPostOrder(start, seen, out);
        return out;
    }

    // The same, appended to `out`, skipping nodes already `seen` (several roots share one main()).
    void appendPostOrder(size_t start, std::vector<bool>& seen, std::vector<size_t>& out) {
        if (seen[start]) return;
        std::vector<std::pair<size_t, size_t>> stack{{start, 0}};
        seen[start] = true;
        while (!stack.empty()) {
            auto& [node, next] = stack.back();
            const NodeDefinition* d = def(node);
            if (d && next < d->inputs.size()) {
                const size_t k = next++;
                const graph::LinkTarget& link = m_typing.link(node, k);
                if (link.node < 0 || !inputRead(node, k)) continue;
                const size_t src = static_cast<size_t>(link.node);
                markUsed(src, link.output);
                if (d->inputs[k].isFunction()) {
                    queueFunction(node, k);
                    continue;
                }
                if (!seen[src]) {
                    seen[src] = true;
                    stack.emplace_back(src, 0);
                }
                continue;
            }
            out.push_back(node);
            stack.pop_back();
        }
    }

    void queueFunction(size_t node, size_t input) {
        for (const auto& f : m_functions)
            if (f.node == node && f.input == input) return;
        m_functions.push_back({node, input, {}, ""});
    }

    // The main body's nodes, then every function subgraph (which may queue further functions).
    void order() {
        std::vector<bool> seen(m_graph.nodes.size(), false);
        for (size_t root : m_roots) appendPostOrder(root, seen, m_order);
        for (size_t f = 0; f < m_functions.size(); ++f) {
            const graph::LinkTarget& source = m_typing.link(m_functions[f].node, m_functions[f].input);
            m_functions[f].order = postOrder(static_cast<size_t>(source.node));
        }
        for (size_t k = 0; k < m_previews.size(); ++k)
            markUsed(previewed(k), def(previewed(k))->outputIndex(m_previews[k].output));
        std::vector<bool> added(m_graph.nodes.size(), false);
        auto add = [&](size_t i) {
            if (!added[i]) m_allNodes.push_back(i);
            added[i] = true;
        };
        for (size_t i : m_order) add(i);
        for (const auto& f : m_functions)
            for (size_t i : f.order) add(i);
    }

    // A per-node preview only cares about problems in the part of the graph it compiles.
    void keepRelevantDiagnostics() {
        std::unordered_set<std::string> relevant;
        for (size_t i : m_allNodes) relevant.insert(m_graph.nodes[i].id);
        m_diagnostics.erase(std::remove_if(m_diagnostics.begin(), m_diagnostics.end(),
                                           [&](const Diagnostic& d) {
                                               // A group's problem always counts: any instance may reach it.
                                               if (d.path.rfind("/groups/", 0) == 0) return false;
                                               return !relevant.count(d.node);
                                           }),
                            m_diagnostics.end());
    }

    // Output k (indexed like the definition's outputs; -1: none) of `node` is read by some node.
    void markUsed(size_t node, int k) {
        if (def(node) && k >= 0) m_used[m_typing.firstOutput[node] + static_cast<size_t>(k)] = true;
    }

    bool outputUsed(size_t node, size_t k) const { return m_used[m_typing.firstOutput[node] + k]; }

    // Room for the most names, uniforms and map entries the emitted nodes can make: no growth by
    // doubling, whose abandoned buffers a 10,000-node graph would spread over megabytes.
    void reserve() {
        size_t unlinked = 0, samplers = 0;
        for (size_t i : m_allNodes) {
            samplers += def(i)->samplers.size();
            for (size_t k = 0; k < def(i)->inputs.size(); ++k) unlinked += m_typing.link(i, k).node < 0;
        }
        m_uniforms.reserve(unlinked);  // a uniform per unlinked input at most
        m_uniformEntries.reserve(unlinked);
        m_names.reserve(m_allNodes.size() + m_functions.size() + unlinked + samplers);
        m_mapIds.reserve(m_allNodes.size());
    }

    void nameEverything() {
        m_idents.resize(m_graph.nodes.size());
        for (size_t i : m_allNodes) {
            m_base.clear();
            m_base += "n_";
            m_base += m_namePrefix;
            appendIdentifierPart(m_base, m_graph.nodes[i].id);
            m_idents[i] = m_names.claim(m_base.view());
        }
        for (auto& f : m_functions) {
            m_base.clear();
            m_base += m_names[m_idents[f.node]];
            m_base += '_';
            m_base += def(f.node)->inputs[f.input].name;
            m_base += "_fn";
            f.name = claimName(m_base.view());
        }
    }

    // A unique name for a uniform, sampler or function (names that leave the generator as strings).
    std::string claimName(std::string_view base) { return std::string(m_names[m_names.claim(base)]); }

    // The node code this graph's nodes need, into the shared lists: modules, each definition's
    // GLSL once, the GLSL version. After the nodes are emitted, so that source-map entries are
    // numbered as lines appear.
    void collectCode() {
        auto addLib = [&](const std::string& lib) {
            if (std::find(m_shared.libs.begin(), m_shared.libs.end(), lib) == m_shared.libs.end()) m_shared.libs.push_back(lib);
        };
        for (size_t i : m_allNodes) {
            // No call, or no code of its own (a group's code is its function; its nodes collect theirs).
            if (m_passThrough[i] || role(i) != GroupRole::None) continue;
            const NodeDefinition* d = def(i);
            m_shared.version = std::max(m_shared.version, d->glslVersion);
            for (const auto& lib : d->uses) addLib(lib);
            for (size_t k = 0; k < d->outputs.size(); ++k)
                if (outputUsed(i, k)) {
                    m_shared.version = std::max(m_shared.version, d->outputs[k].glslVersion);
                    for (const auto& lib : d->outputs[k].uses) addLib(lib);
                }
            if (std::find(m_shared.defs.begin(), m_shared.defs.end(), d) == m_shared.defs.end()) {
                m_shared.defs.push_back(d);
                m_shared.defEntries.push_back(mapEntry(i));
            }
        }
    }

    void appendOutputVar(Text& out, size_t node, const std::string& output) const {
        if (m_passThrough[node]) {
            out += m_aliases[m_typing.firstOutput[node] + static_cast<size_t>(def(node)->outputIndex(output))];
            return;
        }
        out += m_names[m_idents[node]];
        out += '_';
        out += output;
    }

    // Appends the GLSL for input k of node i, coerced to the input's resolved type; declares
    // uniforms as needed.
    void appendArgument(Text& out, size_t i, size_t k, const Scope& scope) {
        const Node& n = m_graph.nodes[i];
        const InputDef& in = def(i)->inputs[k];
        const ValueType want = inputType(i, k);
        const graph::InputValue* v = n.input(in.name);
        if (v) {
            if (const graph::Link* link = graph::asLink(*v)) {
                const graph::LinkTarget& t = m_typing.link(i, k);
                const graph::Coercion c = graph::coercion(outputType(t), want);
                out += c.prefix;
                appendOutputVar(out, static_cast<size_t>(t.node), link->output);
                out += c.suffix;
                return;
            }
        } else if (!in.contextDefault.empty()) {
            const graph::ContextValue* ctx = graph::findContextValue(in.contextDefault);
            const graph::Coercion c = graph::coercion(ctx->type, want);
            out += c.prefix;
            out += contextExpression(*ctx, scope);
            out += c.suffix;
            return;
        }
        const UniformInfo& u = uniformFor(i, k, v, want);
        const graph::Coercion c = graph::coercion(u.type, want);
        out += c.prefix;
        out += u.name;
        out += c.suffix;
    }

    // The uniform holding the value of unconnected input k of node i, declared on first use.
    const UniformInfo& uniformFor(size_t i, size_t k, const graph::InputValue* v, ValueType want) {
        int& slot = m_uniformFor[m_typing.firstInput[i] + k];
        if (slot >= 0) return m_uniforms[static_cast<size_t>(slot)];
        const Node& n = m_graph.nodes[i];
        const InputDef& in = def(i)->inputs[k];
        graph::Value value = v ? *graph::asConstant(*v) : in.defaultValue;
        ValueType shape = *graph::typeWithComponents(value.size);
        if (!v && in.type.kind != PortType::Kind::Generic && shape != want) {  // broadcast a scalar default
            for (int c = 1; c < graph::componentCount(want); ++c) value.v[c] = value.v[0];
            value.size = graph::componentCount(want);
            shape = want;
        }
        UniformInfo u;
        u.name = claimName(prefixedName(n, in.name));
        u.type = shape;
        for (int c = 0; c < value.size; ++c) u.value[c] = static_cast<float>(value.v[c]);
        u.node = m_pathPrefix + n.id;
        u.input = in.name;
        slot = static_cast<int>(m_uniforms.size());
        m_uniforms.push_back(std::move(u));
        m_uniformEntries.push_back(mapEntry(i));
        return m_uniforms.back();
    }

    // "u_<node>_<name>", the base of a uniform's or sampler's GLSL name (in m_base).
    std::string_view prefixedName(const Node& n, const std::string& name) {
        m_base.clear();
        m_base += "u_";
        m_base += m_namePrefix;
        appendIdentifierPart(m_base, n.id);
        m_base += '_';
        m_base += name;
        return m_base.view();
    }

    const std::string& contextExpression(const graph::ContextValue& ctx, const Scope& scope) const {
        return ctx.name == "texcoord" ? scope.texcoord : ctx.glsl;
    }

    std::string samplerName(size_t i, const std::string& sampler) {
        const std::string key = std::to_string(i) + "/" + sampler;
        auto it = m_samplerNames.find(key);
        if (it != m_samplerNames.end()) return it->second;
        const Node& n = m_graph.nodes[i];
        const NodeDefinition* d = def(i);
        SamplerInfo s;
        s.name = claimName(prefixedName(n, sampler));
        s.node = m_pathPrefix + n.id;
        auto setting = [&](const char* name, std::string& into) {
            if (const graph::SettingDef* sd = d->findSetting(name)) into = graph::settingValue(n, *sd);
        };
        setting("file", s.file);
        setting("min_filter", s.minFilter);
        setting("mag_filter", s.magFilter);
        setting("wrap_s", s.wrapS);
        setting("wrap_t", s.wrapT);
        setting("colorspace", s.colorspace);
        setting("anisotropy", s.anisotropy);
        s.resolvedFile = s.file.empty() ? "" : graph::resolvePath(m_graph, s.file).string();
        s.environment = sampler == kEnvironmentSampler;
        s.unit = static_cast<int>(m_samplers.size());
        m_samplerNames[key] = s.name;
        m_samplers.push_back(std::move(s));
        m_samplerEntries.push_back(mapEntry(i));
        return m_samplers.back().name;
    }

    // A template of node i's definition, split once per generate(): every node of a type expands it.
    const Template& templateOf(const std::string& templ, size_t i) {
        auto it = m_templates.find(&templ);
        if (it == m_templates.end()) it = m_templates.emplace(&templ, parseTemplate(templ, *def(i))).first;
        return it->second;
    }

    // Appends `templ` (an expression or sample of node i's definition) with {{input}}, {{sampler}}
    // and {{@context}} expanded.
    void appendExpanded(Text& out, const std::string& templ, size_t i, const std::vector<Text>& args,
                        const Scope& scope) {
        using Kind = TemplatePiece::Kind;
        const NodeDefinition* d = def(i);
        for (const TemplatePiece& piece : templateOf(templ, i)) {
            switch (piece.kind) {
                case Kind::Text: out += piece.text; break;
                case Kind::Input: out += args[piece.input].view(); break;
                case Kind::Sampler: out += samplerName(i, std::string(piece.text)); break;
                case Kind::Context: out += contextExpression(*piece.context, scope); break;
                case Kind::UnknownContext:
                    fail("node definition \"" + d->type + "\": unknown context {{" + std::string(piece.text) + "}}",
                         m_graph.nodes[i].id);
                    break;
                case Kind::Unknown:
                    fail("node definition \"" + d->type + "\": unknown placeholder {{" + std::string(piece.text) + "}}",
                         m_graph.nodes[i].id);
                    break;
            }
        }
    }

    // A function input's arguments, each after `separator`: its subgraph's function (or its
    // constant) at each sample.
    void appendFunctionArguments(Text& out, const char*& separator, size_t i, size_t k, const std::vector<Text>& args,
                                 const Scope& scope) {
        const InputDef& in = def(i)->inputs[k];
        if (const std::vector<std::string>* given = givenSampleArguments(i, k)) {
            for (const std::string& argument : *given) {
                out += separator;
                separator = ", ";
                for (size_t at = 0, own; at < argument.size(); at = own + kOwn.size()) {
                    own = std::min(argument.find(kOwn, at), argument.size());
                    out += std::string_view(argument).substr(at, own - at);
                    if (own < argument.size()) out += args[k].view();
                }
            }
            return;
        }
        std::string function;
        for (const auto& f : m_functions)
            if (f.node == i && f.input == k) function = f.name;
        for (const auto& sample : in.samples) {
            out += separator;
            separator = ", ";
            if (function.empty()) {
                out += args[k].view();
                continue;
            }
            out += function;
            out += '(';
            appendExpanded(out, sample, i, args, scope);
            out += m_extraArgs;
            out += ')';
        }
    }

    static constexpr std::string_view kOwn = "{{own}}";  // in Options::sampleArguments

    // Options::sampleArguments for input k of node i, if it has one per sample.
    const std::vector<std::string>* givenSampleArguments(size_t i, size_t k) const {
        if (m_options.sampleArguments.empty()) return nullptr;
        const InputDef& in = def(i)->inputs[k];
        auto it = m_options.sampleArguments.find(m_graph.nodes[i].id + "." + in.name);
        return it != m_options.sampleArguments.end() && it->second.size() == in.samples.size() ? &it->second : nullptr;
    }

    // A pass-through node's outputs become names for what they pass, in this scope (a function
    // subgraph has its own texture coordinate); no code, only a comment for a muted node.
    void emitPassThrough(Emitter& body, size_t i, const Scope& scope) {
        const NodeDefinition* d = def(i);
        if (d->groupRole == GroupRole::Input) return;  // names its parameters, in every scope
        if (m_graph.nodes[i].mute) {
            body << "    // node ";
            appendQuoted(body.text(), m_graph.nodes[i].id);
            body << " (" << d->type << ") is muted: it passes its inputs on";
            body.endLine(mapEntry(i));
        }
        for (size_t k = 0; k < d->outputs.size(); ++k) {
            if (!outputUsed(i, k)) continue;
            const int source = m_passInput[m_typing.firstOutput[i] + k];
            Text alias;
            if (source >= 0) {
                appendArgument(alias, i, static_cast<size_t>(source), scope);
            } else {
                alias += graph::typeName(outputType(i, k));
                alias += "(0.0)";
            }
            m_aliases[m_typing.firstOutput[i] + k] = alias.str();
        }
    }

    void emitNode(Emitter& body, size_t i, const Scope& scope) {
        if (m_passThrough[i]) return emitPassThrough(body, i, scope);
        if (role(i) == GroupRole::Output) return emitGroupOutput(body, i, scope);
        const Node& n = m_graph.nodes[i];
        const NodeDefinition* d = def(i);
        const int node = mapEntry(i);
        body << "    // node ";
        appendQuoted(body.text(), n.id);
        body << " (" << d->type << ")";
        body.endLine(node);
        // The arguments first: they declare the node's uniforms. m_args only grows, so its texts
        // keep their capacity from node to node (no allocation per argument).
        std::vector<Text>& args = m_args;
        if (args.size() < d->inputs.size()) args.resize(d->inputs.size());
        for (size_t k = 0; k < d->inputs.size(); ++k) {
            args[k].clear();
            // A function input's own value is an argument only where no subgraph or given
            // argument replaces it.
            const bool linked = n.input(d->inputs[k].name) && graph::asLink(*n.input(d->inputs[k].name));
            const std::vector<std::string>* given = d->inputs[k].isFunction() ? givenSampleArguments(i, k) : nullptr;
            const bool ownUsed = !given || std::any_of(given->begin(), given->end(), [](const std::string& a) {
                                     return a.find(kOwn) != std::string::npos;
                                 });
            if (!(d->inputs[k].isFunction() && linked) && ownUsed) appendArgument(args[k], i, k, scope);
        }
        if (!d->function.empty() || d->groupRole == GroupRole::Instance) emitCall(body, i, scope);
        for (size_t k = 0; k < d->outputs.size(); ++k) {
            const OutputDef& out = d->outputs[k];
            if (out.expr.empty() || !outputUsed(i, k)) continue;
            body << "    " << graph::typeName(outputType(i, k)) << " ";
            appendOutputVar(body.text(), i, out.name);
            body << " = ";
            const graph::Coercion c =
                out.exprType ? graph::coercion(*out.exprType, outputType(i, k)) : graph::Coercion{};
            body << c.prefix;
            appendExpanded(body.text(), out.expr, i, args, scope);
            body << c.suffix << ";";
            body.endLine(node);
        }
    }

    // `function(samplers, inputs, outputs)`, after a declaration of each output it writes.
    void emitCall(Emitter& body, size_t i, const Scope& scope) {
        const NodeDefinition* d = def(i);
        const int node = mapEntry(i);
        for (size_t k = 0; k < d->outputs.size(); ++k) {
            if (!d->outputs[k].expr.empty()) continue;
            body << "    " << graph::typeName(outputType(i, k)) << " ";
            appendOutputVar(body.text(), i, d->outputs[k].name);
            body << ";";
            body.endLine(node);
        }
        const char* separator = "";
        if (d->groupRole == GroupRole::Instance) {  // a group's function takes the texture coordinate first
            const std::string function = groupFunction(d->type, i);
            body << "    " << function << "(" << scope.texcoord;
            separator = ", ";
        } else {
            body << "    " << d->function << "(";
        }
        auto separate = [&] {
            body << separator;
            separator = ", ";
        };
        for (const auto& s : d->samplers) {
            const std::string name = samplerName(i, s);
            separate();
            body << name;
        }
        for (size_t k = 0; k < d->inputs.size(); ++k) {
            if (d->inputs[k].isFunction()) {
                appendFunctionArguments(body.text(), separator, i, k, m_args, scope);
                continue;
            }
            separate();
            body << m_args[k].view();
        }
        for (size_t k = 0; k < d->outputs.size(); ++k) {
            if (!d->outputs[k].expr.empty()) continue;
            separate();
            appendOutputVar(body.text(), i, d->outputs[k].name);
        }
        body << ");";
        body.endLine(node);
    }

    // Each function input's subgraph as a function of the texture coordinate (and in a group, of
    // the group's inputs), into the shared functions.
    void emitFunctionInputs() {
        for (const auto& f : m_functions) {
            m_shared.prototypes << graph::typeName(def(f.node)->inputs[f.input].type.fixed) << " " << f.name << "(vec2 st"
                                << m_extraParams << ");";
            m_shared.prototypes.endLine(mapEntry(f.node));
        }
        const Scope functionScope{"st"};
        for (const auto& f : m_functions) {
            Emitter functions;  // whole: a group called in it appends its own function meanwhile
            const InputDef& in = def(f.node)->inputs[f.input];
            const int owner = mapEntry(f.node);
            functions << graph::typeName(in.type.fixed) << " " << f.name << "(vec2 st" << m_extraParams << ") {  // input ";
            appendQuoted(functions.text(), in.name);
            functions << " of node ";
            appendQuoted(functions.text(), m_pathPrefix + m_graph.nodes[f.node].id);
            functions << " as a function of (s, t)";
            functions.endLine(owner);
            for (size_t i : f.order) emitNode(functions, i, functionScope);
            const graph::LinkTarget& t = m_typing.link(f.node, f.input);
            const size_t src = static_cast<size_t>(t.node);
            const graph::Coercion c = graph::coercion(outputType(t), in.type.fixed);
            functions << "    return " << c.prefix;
            appendOutputVar(functions.text(), src, def(src)->outputs[static_cast<size_t>(t.output)].name);
            functions << c.suffix << ";";
            functions.endLine(owner);
            functions.line("}", owner);
            m_shared.functions.append(functions);
        }
    }

    StageCode emitGraphStage(Stage stage) {
        // Body first: it decides which uniforms and samplers exist.
        Emitter body;
        // About what a math node takes (two lines, 100 bytes): an estimate against growth by
        // doubling, whose abandoned copies a 10,000-node body would spread over megabytes.
        body.reserve(128 * m_order.size(), 2 * m_order.size());
        const Scope mainScope{"sg_texcoord"};
        for (size_t i : m_order) emitNode(body, i, mainScope);
        // Before the functions: a pass-through root's alias is main's, not a function's.
        const bool selector = !m_options.roots.empty();
        if (selector) body.line("    switch (sg_preview_root) {");
        for (size_t k = 0; k < m_previews.size(); ++k) {
            const size_t root = previewed(k);
            const graph::Link& preview = m_previews[k];
            const ValueType t = outputType(root, static_cast<size_t>(def(root)->outputIndex(preview.output)));
            const graph::Coercion c = graph::coercion(t, ValueType::Vec3);
            if (selector) {
                body << "    case ";
                appendInt(body.text(), k);
                body << ": ";
            }
            body << "    sg_emit(vec4(" << c.prefix;
            appendOutputVar(body.text(), root, preview.output);
            body << c.suffix << ", 1.0));";
            if (selector) body << " break;";
            body << "  // preview of ";
            appendQuoted(body.text(), preview.node + "." + preview.output);
            body.endLine(mapEntry(root));
        }
        if (selector) body.line("    }");
        emitFunctionInputs();
        collectCode();

        Emitter e;  // the header
        e.reserve(64 * 1024 + 96 * m_uniforms.size(), 1024 + m_uniforms.size());  // shared code, a line per uniform
        e.line("#version " + std::to_string(m_shared.version) + " core");
        e.line("// generated by shadegraph from " + quoted(m_graph.name) + " - do not edit");
        e.block(*shaders::findEmbedded("lib/scene.glsl"));
        e.block(*libText("context", stage, m_options.pass));

        for (const auto& lib : m_shared.libs) {
            if (auto t = libText(lib, stage, m_options.pass)) e.block(*t);
            else fail("node definitions use missing shader module \"" + lib + "\" (shaders/lib/" + lib + ".glsl)");
        }
        for (size_t k = 0; k < m_shared.defs.size(); ++k)
            if (!m_shared.defs[k]->glsl.empty()) e.block(m_shared.defs[k]->glsl, m_shared.defEntries[k]);

        if (m_uniforms.size() > kPlainUniformLimit) declarePackedUniforms(e);
        else declarePlainUniforms(e);
        if (selector) e.line(m_options.initializeUniforms ? "uniform int sg_preview_root = -1;" : "uniform int sg_preview_root;");
        for (size_t k = 0; k < m_samplers.size(); ++k) {
            e << "uniform sampler2D " << m_samplers[k].name << ";";
            e.endLine(m_samplerEntries[k]);
        }

        Emitter mainBegin, mainEnd;
        mainBegin.line("void main() {");
        mainBegin.line("    sg_init_context();");
        mainEnd.line("}");
        return join({&e, &m_shared.prototypes, &m_shared.functions, &mainBegin, &body, &mainEnd});
    }

    static void appendLiteral(Text& out, const UniformInfo& u) {
        if (u.type == ValueType::Float) return appendGlslFloat(out, u.value[0]);
        out += graph::typeName(u.type);
        out += '(';
        for (int c = 0; c < graph::componentCount(u.type); ++c) {
            if (c) out += ", ";
            appendGlslFloat(out, u.value[c]);
        }
        out += ')';
    }

    void declarePlainUniforms(Emitter& e) const {
        for (size_t k = 0; k < m_uniforms.size(); ++k) {
            const UniformInfo& u = m_uniforms[k];
            e << "uniform " << graph::typeName(u.type) << " " << u.name;
            if (m_options.initializeUniforms) {
                e << " = ";
                appendLiteral(e.text(), u);
            }
            e << ";";
            e.endLine(m_uniformEntries[k]);
        }
    }

    // Past kPlainUniformLimit uniforms, drivers run out of uniform slots (llvmpipe: 16,384 components,
    // and a lone float may take a whole vec4): every value goes into one vec4 array instead, packed
    // without straddling a vec4, and each uniform's name becomes a #define of its components there.
    void declarePackedUniforms(Emitter& e) {
        int offset = 0;
        for (auto& u : m_uniforms) {
            const int n = graph::componentCount(u.type);
            if (offset % 4 + n > 4) offset += 4 - offset % 4;
            u.packedOffset = offset;
            offset += n;
        }
        const size_t slots = static_cast<size_t>(offset + 3) / 4;
        m_packedSlots = static_cast<int>(slots);
        Text& out = e.text();
        out += "uniform vec4 ";
        out += kPackedArray;
        out += '[';
        appendInt(out, slots);
        out += ']';
        if (m_options.initializeUniforms) {
            std::vector<float> values(slots * 4, 0.0f);
            for (const auto& u : m_uniforms)
                for (int c = 0; c < graph::componentCount(u.type); ++c)
                    values[static_cast<size_t>(u.packedOffset + c)] = u.value[c];
            out += " = vec4[";
            appendInt(out, slots);
            out += "](";
            for (size_t k = 0; k < slots; ++k) {
                out += k ? ", vec4(" : "vec4(";
                for (size_t c = 0; c < 4; ++c) {
                    if (c) out += ", ";
                    appendGlslFloat(out, values[k * 4 + c]);
                }
                out += ')';
            }
            out += ')';
        }
        e << ";";
        e.endLine();
        for (size_t k = 0; k < m_uniforms.size(); ++k) {
            const UniformInfo& u = m_uniforms[k];
            const size_t packed = static_cast<size_t>(u.packedOffset);
            e << "#define " << u.name << " " << kPackedArray << "[";
            appendInt(e.text(), packed / 4);
            const size_t components = static_cast<size_t>(graph::componentCount(u.type));
            e << "]." << std::string_view("xyzw").substr(packed % 4, components);
            e.endLine(m_uniformEntries[k]);
        }
    }

    StageCode emitFixedStage(Stage graphStage) const {
        Emitter e;
        e.line("#version 330 core");
        if (graphStage == Stage::Fragment) {
            e.block(*shaders::findEmbedded("lib/scene.glsl"));
            e.block(*shaders::findEmbedded(m_options.pass   ? "stages/pass.vert"
                                           : m_options.bake ? "stages/bake.vert"
                                                            : "stages/standard.vert"));
        } else {
            e.block(*shaders::findEmbedded("stages/gouraud.frag"));
        }
        return join({&e});
    }

    const graph::Graph& m_graph;
    const graph::NodeRegistry& m_registry;
    const Options& m_options;
    Shared& m_shared;
    const graph::Group* m_group;  // the group whose nodes these are; null for the main graph
    std::string m_pathPrefix;     // "skin/" inside the group reached through instance "skin"
    std::string m_namePrefix;     // a group's identifier and "_", before its nodes' GLSL names
    std::string m_extraParams;    // in a group: its inputs, which function inputs' functions take too
    std::string m_extraArgs;      // and pass on
    std::vector<Diagnostic>& m_diagnostics;
    graph::GraphTyping m_typing;  // also the id index, definitions and resolved links
    std::vector<size_t> m_roots;         // main()'s starting nodes: the previewed ones, or the output node
    std::vector<graph::Link> m_previews;  // per previewed root: its output (empty: the graph's output node)
    std::vector<size_t> m_order;     // main()'s nodes, dependencies first
    std::vector<size_t> m_allNodes;  // main's and every function subgraph's
    std::vector<FunctionInput> m_functions;
    std::vector<bool> m_used;           // per output of every node (laid out like m_typing's): read by some node
    std::vector<int> m_passInput;       // per output: the input a pass-through passes, kZero, or kComputed
    std::vector<bool> m_passThrough;    // per node: muted, or all its outputs are aliases
    std::vector<std::string> m_aliases; // per output of a pass-through: the GLSL it names, in the current scope
    std::vector<int> m_uniformFor;      // per input (laid out like m_typing.links): index in m_uniforms, or -1
    std::vector<size_t> m_idents;       // per node: its GLSL name ("n_<id>"), a number in m_names
    std::vector<Text> m_args;           // the current node's argument expressions
    Text m_base;                        // the name being built for a claim
    NameTable& m_names;
    std::vector<UniformInfo>& m_uniforms;
    std::vector<int>& m_uniformEntries;
    int m_packedSlots = 0;
    std::vector<SamplerInfo>& m_samplers;
    std::vector<int>& m_samplerEntries;
    std::vector<int> m_mapEntries;       // per node: its source-map entry, or kNoNode before its first line
    std::vector<std::string>& m_mapIds;
    std::unordered_map<std::string, std::string> m_samplerNames;
    std::unordered_map<const std::string*, Template>& m_templates;
};

}  // namespace

Result generate(const graph::Graph& graph, const graph::NodeRegistry& registry, const Options& options) {
    Shared shared;
    Result result = Generator(graph, registry, options, shared).run();
    if (!result.ok()) return result;
    if (result.program.samplers.size() > kMaxTextureUnits) {
        graph::Diagnostic d;
        d.message = "the graph samples " + std::to_string(result.program.samplers.size()) + " textures, more than the " +
                    std::to_string(kMaxTextureUnits) + " texture units a fragment shader has (texture nodes: " +
                    quotedSamplerNodes(result.program.samplers) + ")";
        result.diagnostics.push_back(std::move(d));
        return result;
    }
    // Custom code that would exhaust the driver's compile never leaves here (code_cost.h).
    for (const std::string& id : result.program.sourceMap.nodes) {
        const graph::Node* node = graph.find(id);
        const graph::NodeDefinition* def = node ? registry.resolve(*node) : nullptr;
        if (!def || !def->portsFromCode || node->mute) continue;
        std::vector<graph::Diagnostic> cost = checkCustomCodeCost(id, node->type, def->glsl);
        result.diagnostics.insert(result.diagnostics.end(), cost.begin(), cost.end());
    }
    return result;
}

}  // namespace codegen
