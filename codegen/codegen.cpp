// The GLSL code generator. Node code generation sees only the definition and variable names.
#include "codegen/codegen.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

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

std::string glslFloat(double x) {
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, static_cast<float>(x));
    std::string s(buf, ec == std::errc() ? end : buf);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

namespace {

// The embedded text of a shared module, stage-specific if there is such a version.
std::optional<std::string_view> libText(const std::string& name, Stage stage) {
    const std::string stageDir = stage == Stage::Vertex ? "vertex" : "fragment";
    if (auto t = shaders::findEmbedded("lib/" + stageDir + "/" + name + ".glsl")) return t;
    return shaders::findEmbedded("lib/" + name + ".glsl");
}

// A node id as a GLSL identifier fragment: letters and digits kept, anything else one '_'.
// GLSL reserves "gl_" prefixes and "__" anywhere; callers add a prefix and uniqueness.
std::string identifierPart(const std::string& id) {
    std::string out;
    for (unsigned char c : id) {
        if (std::isalnum(c) && c < 128) out += static_cast<char>(c);
        else if (!out.empty() && out.back() != '_') out += '_';
        if (out.size() == 48) break;  // a readable prefix: glslang refuses names past 1024 characters
    }
    while (!out.empty() && out.back() == '_') out.pop_back();
    return out.empty() ? "x" : out;
}

// A comment-safe, ASCII, one-line rendering of user text.
std::string quoted(const std::string& s) {
    const bool plain = std::all_of(s.begin(), s.end(), [](char c) { return c >= 0x20 && c < 0x7f && c != '"' && c != '\\'; });
    if (plain) return "\"" + s + "\"";
    return graph::Json(s).dump(-1, ' ', true, graph::Json::error_handler_t::replace);
}

class NameTable {
public:
    std::string claim(const std::string& base) {
        std::string name = base;
        for (int k = 2; !m_used.insert(name).second; ++k) name = base + "_" + std::to_string(k);
        return name;
    }

private:
    std::unordered_set<std::string> m_used;
};

// Generated source as lines, each remembering the node it came from.
class Emitter {
public:
    void line(std::string_view text, const std::string& node = "") {
        m_text.append(text.data(), text.size());
        m_text += '\n';
        const size_t lines = 1 + static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
        m_nodes.insert(m_nodes.end(), lines, node);
    }
    void block(std::string_view text, const std::string& node = "") {
        while (!text.empty() && text.back() == '\n') text.remove_suffix(1);
        line(text, node);
    }
    void append(const Emitter& other) {
        m_text += other.m_text;
        m_nodes.insert(m_nodes.end(), other.m_nodes.begin(), other.m_nodes.end());
    }
    const std::string& source() const { return m_text; }
    const std::vector<std::string>& nodes() const { return m_nodes; }

private:
    std::string m_text;
    std::vector<std::string> m_nodes;  // per line
};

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

class Generator {
public:
    Generator(const graph::Graph& g, const graph::NodeRegistry& r, const Options& o) : m_graph(g), m_registry(r), m_options(o) {}

    Result run() {
        Result result;
        m_diagnostics = graph::validateGraph(m_graph, m_registry, &m_typing, /*checkFiles=*/false);
        m_usedOutputs.resize(m_graph.nodes.size());
        if (!findRoot()) {
            result.diagnostics = std::move(m_diagnostics);
            return result;
        }
        order();
        if (m_options.root) keepRelevantDiagnostics();
        if (graph::hasErrors(m_diagnostics)) {
            result.diagnostics = std::move(m_diagnostics);
            return result;
        }
        Program& p = result.program;
        p.graphStage = m_graph.shading == graph::Shading::Vertex ? Stage::Vertex : Stage::Fragment;
        nameEverything();
        p.glslVersion = version();
        Emitter graphStage = emitGraphStage(p.graphStage, p.glslVersion);
        Emitter fixedStage = emitFixedStage(p.graphStage);
        p.uniforms = m_uniforms;
        p.samplers = m_samplers;
        if (m_packedSlots > 0) {
            p.packedArray = kPackedArray;
            p.packedSlots = m_packedSlots;
        }
        if (p.graphStage == Stage::Fragment) {
            p.fragmentSource = graphStage.source();
            p.sourceMap.fragmentLines = graphStage.nodes();
            p.vertexSource = fixedStage.source();
            p.sourceMap.vertexLines = fixedStage.nodes();
        } else {
            p.vertexSource = graphStage.source();
            p.sourceMap.vertexLines = graphStage.nodes();
            p.fragmentSource = fixedStage.source();
            p.sourceMap.fragmentLines = fixedStage.nodes();
        }
        result.diagnostics = std::move(m_diagnostics);
        return result;
    }

private:
    void fail(const std::string& message, const std::string& node = "", const std::string& field = "") {
        Diagnostic d;
        d.message = message;
        d.node = node;
        d.field = field;
        m_diagnostics.push_back(std::move(d));
    }

    const NodeDefinition* def(size_t i) const { return m_typing.definitions[i]; }
    const graph::NodeTyping& typesOf(size_t i) const { return *m_typing.at(i); }  // emitted nodes are typed

    bool findRoot() {
        if (m_options.root) {
            const int root = m_typing.indexOf(m_options.root->node);
            const NodeDefinition* d = root < 0 ? nullptr : def(static_cast<size_t>(root));
            if (!d || !d->findOutput(m_options.root->output)) {
                fail("cannot preview \"" + m_options.root->node + "." + m_options.root->output + "\": no such node output",
                     m_options.root->node);
                return false;
            }
            m_root = static_cast<size_t>(root);
            return true;
        }
        for (size_t i = 0; i < m_graph.nodes.size(); ++i)
            if (const NodeDefinition* d = def(i); d && d->isOutput) {
                m_root = i;
                return true;
            }
        return false;  // validation already reported the missing output node
    }

    // Post-order of the nodes `start` depends on (itself last), iteratively: graph depth never
    // becomes stack depth. Function inputs are not followed; they are queued in m_functions.
    std::vector<size_t> postOrder(size_t start) {
        std::vector<size_t> out;
        std::vector<std::pair<size_t, size_t>> stack{{start, 0}};
        std::vector<bool> seen(m_graph.nodes.size(), false);
        seen[start] = true;
        while (!stack.empty()) {
            auto& [node, next] = stack.back();
            const NodeDefinition* d = def(node);
            if (d && next < d->inputs.size()) {
                const size_t k = next++;
                const graph::LinkTarget& link = m_typing.link(node, k);
                if (link.node < 0) continue;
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
        return out;
    }

    void queueFunction(size_t node, size_t input) {
        for (const auto& f : m_functions)
            if (f.node == node && f.input == input) return;
        m_functions.push_back({node, input, {}, ""});
    }

    // The main body's nodes, then every function subgraph (which may queue further functions).
    void order() {
        m_order = postOrder(m_root);
        for (size_t f = 0; f < m_functions.size(); ++f) {
            std::vector<size_t> sub = postOrder(static_cast<size_t>(m_typing.link(m_functions[f].node, m_functions[f].input).node));
            m_functions[f].order = std::move(sub);
        }
        if (m_options.root) markUsed(m_root, def(m_root)->outputIndex(m_options.root->output));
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
                                           [&](const Diagnostic& d) { return !relevant.count(d.node); }),
                            m_diagnostics.end());
    }

    // Output k (indexed like the definition's outputs; -1: none) of `node` is read by some node.
    void markUsed(size_t node, int k) {
        const NodeDefinition* d = def(node);
        if (!d || k < 0) return;
        auto& used = m_usedOutputs[node];
        if (used.size() < d->outputs.size()) used.resize(d->outputs.size(), false);
        used[k] = true;
    }

    bool outputUsed(const Node& n, const OutputDef& out) const {
        const size_t node = static_cast<size_t>(&n - m_graph.nodes.data());
        const NodeDefinition* d = def(node);
        const auto& used = m_usedOutputs[node];
        const size_t k = static_cast<size_t>(&out - d->outputs.data());
        return k < used.size() && used[k];
    }

    void nameEverything() {
        for (size_t i : m_allNodes) m_idents[i] = m_names.claim("n_" + identifierPart(m_graph.nodes[i].id));
        for (auto& f : m_functions)
            f.name = m_names.claim(m_idents[f.node] + "_" + def(f.node)->inputs[f.input].name + "_fn");
    }

    int version() const {
        int v = 330;
        for (size_t i : m_allNodes) {
            const NodeDefinition* d = def(i);
            v = std::max(v, d->glslVersion);
            for (const auto& out : d->outputs)
                if (outputUsed(m_graph.nodes[i], out)) v = std::max(v, out.glslVersion);
        }
        return v;
    }

    std::string outputVar(size_t node, const std::string& output) const { return m_idents.at(node) + "_" + output; }

    // The GLSL for input k of node i, coerced to the input's resolved type; declares uniforms as needed.
    std::string argument(size_t i, size_t k, const graph::NodeTyping& types, const Scope& scope) {
        const Node& n = m_graph.nodes[i];
        const NodeDefinition* d = def(i);
        const InputDef& in = d->inputs[k];
        const ValueType want = types.inputs[k];
        const graph::InputValue* v = n.input(in.name);
        if (v) {
            if (const graph::Link* link = graph::asLink(*v)) {
                const graph::LinkTarget& t = m_typing.link(i, k);
                const ValueType have = typesOf(static_cast<size_t>(t.node)).outputs[static_cast<size_t>(t.output)];
                return graph::coerceExpression(outputVar(static_cast<size_t>(t.node), link->output), have, want);
            }
        } else if (!in.contextDefault.empty()) {
            const graph::ContextValue* ctx = graph::findContextValue(in.contextDefault);
            return graph::coerceExpression(contextExpression(*ctx, scope), ctx->type, want);
        }
        const uint64_t key = (static_cast<uint64_t>(i) << 16) | k;
        if (auto it = m_uniformFor.find(key); it != m_uniformFor.end()) {
            const UniformInfo& u = m_uniforms[it->second];
            return graph::coerceExpression(u.name, u.type, want);
        }
        graph::Value value = v ? *graph::asConstant(*v) : in.defaultValue;
        ValueType shape = *graph::typeWithComponents(value.size);
        if (!v && in.type.kind != PortType::Kind::Generic && shape != want) {  // broadcast a scalar default
            for (int c = 1; c < graph::componentCount(want); ++c) value.v[c] = value.v[0];
            value.size = graph::componentCount(want);
            shape = want;
        }
        UniformInfo u;
        u.name = m_names.claim("u_" + identifierPart(n.id) + "_" + in.name);
        u.type = shape;
        for (int c = 0; c < value.size; ++c) u.value[c] = static_cast<float>(value.v[c]);
        u.node = n.id;
        u.input = in.name;
        m_uniformFor[key] = m_uniforms.size();
        m_uniforms.push_back(u);
        return graph::coerceExpression(u.name, shape, want);
    }

    std::string contextExpression(const graph::ContextValue& ctx, const Scope& scope) const {
        return ctx.name == "texcoord" ? scope.texcoord : ctx.glsl;
    }

    std::string samplerName(size_t i, const std::string& sampler) {
        const std::string key = std::to_string(i) + "/" + sampler;
        auto it = m_samplerNames.find(key);
        if (it != m_samplerNames.end()) return it->second;
        const Node& n = m_graph.nodes[i];
        const NodeDefinition* d = def(i);
        SamplerInfo s;
        s.name = m_names.claim("u_" + identifierPart(n.id) + "_" + sampler);
        s.node = n.id;
        auto setting = [&](const char* name, std::string& into) {
            if (const graph::SettingDef* sd = d->findSetting(name)) into = graph::settingValue(n, *sd);
        };
        setting("file", s.file);
        setting("min_filter", s.minFilter);
        setting("mag_filter", s.magFilter);
        setting("wrap_s", s.wrapS);
        setting("wrap_t", s.wrapT);
        setting("colorspace", s.colorspace);
        s.resolvedFile = s.file.empty() ? "" : graph::resolvePath(m_graph, s.file).string();
        s.unit = static_cast<int>(m_samplers.size());
        m_samplers.push_back(s);
        m_samplerNames[key] = s.name;
        return s.name;
    }

    // Expands {{input}}, {{sampler}} and {{@context}} in a definition's expression.
    std::string expand(const std::string& templ, size_t i, const std::vector<std::string>& args, const Scope& scope) {
        const NodeDefinition* d = def(i);
        std::string out;
        size_t pos = 0;
        while (true) {
            const size_t open = templ.find("{{", pos);
            if (open == std::string::npos) break;
            const size_t close = templ.find("}}", open);
            if (close == std::string::npos) break;
            out += templ.substr(pos, open - pos);
            const std::string name = templ.substr(open + 2, close - open - 2);
            if (!name.empty() && name[0] == '@') {
                const graph::ContextValue* ctx = graph::findContextValue(name.substr(1));
                if (ctx) out += contextExpression(*ctx, scope);
                else fail("node definition \"" + d->type + "\": unknown context {{" + name + "}}", m_graph.nodes[i].id);
            } else if (int k = d->inputIndex(name); k >= 0) {
                out += args[k];
            } else if (std::find(d->samplers.begin(), d->samplers.end(), name) != d->samplers.end()) {
                out += samplerName(i, name);
            } else {
                fail("node definition \"" + d->type + "\": unknown placeholder {{" + name + "}}", m_graph.nodes[i].id);
            }
            pos = close + 2;
        }
        return out + templ.substr(pos);
    }

    // A function input's arguments: its subgraph's function (or its constant) at each sample.
    std::vector<std::string> functionArguments(size_t i, size_t k, const std::vector<std::string>& args, const Scope& scope) {
        const InputDef& in = def(i)->inputs[k];
        std::string function;
        for (const auto& f : m_functions)
            if (f.node == i && f.input == k) function = f.name;
        std::vector<std::string> out;
        for (const auto& sample : in.samples)
            out.push_back(function.empty() ? args[k] : function + "(" + expand(sample, i, args, scope) + ")");
        return out;
    }

    void emitNode(Emitter& body, size_t i, const Scope& scope) {
        const Node& n = m_graph.nodes[i];
        const NodeDefinition* d = def(i);
        const graph::NodeTyping& types = typesOf(i);
        body.line("    // node " + quoted(n.id) + " (" + d->type + ")", n.id);
        std::vector<std::string> args;
        for (size_t k = 0; k < d->inputs.size(); ++k) {
            const bool linkedFunction = d->inputs[k].isFunction() && n.input(d->inputs[k].name) &&
                                        graph::asLink(*n.input(d->inputs[k].name));
            args.push_back(linkedFunction ? "" : argument(i, k, types, scope));
        }
        if (!d->function.empty()) {
            std::string call = d->function + "(";
            for (const auto& s : d->samplers) call += samplerName(i, s) + ", ";
            for (size_t k = 0; k < args.size(); ++k) {
                if (!d->inputs[k].isFunction()) {
                    call += args[k] + ", ";
                    continue;
                }
                for (const auto& a : functionArguments(i, k, args, scope)) call += a + ", ";
            }
            for (size_t k = 0; k < d->outputs.size(); ++k) {
                if (!d->outputs[k].expr.empty()) continue;
                const std::string var = outputVar(i, d->outputs[k].name);
                body.line("    " + std::string(graph::typeName(types.outputs[k])) + " " + var + ";", n.id);
                call += var + ", ";
            }
            if (call.back() == ' ') call.resize(call.size() - 2);
            body.line("    " + call + ");", n.id);
        }
        for (size_t k = 0; k < d->outputs.size(); ++k) {
            const OutputDef& out = d->outputs[k];
            if (out.expr.empty() || !outputUsed(n, out)) continue;
            std::string value = expand(out.expr, i, args, scope);
            if (out.exprType) value = graph::coerceExpression(value, *out.exprType, types.outputs[k]);
            body.line("    " + std::string(graph::typeName(types.outputs[k])) + " " + outputVar(i, out.name) + " = " +
                          value + ";", n.id);
        }
    }

    Emitter emitGraphStage(Stage stage, int glslVersion) {
        // Body first: it decides which uniforms and samplers exist.
        Emitter body;
        for (size_t i : m_order) emitNode(body, i, Scope{"sg_texcoord"});
        // Each function input's subgraph, with the texture coordinate as its parameter.
        Emitter functions;
        for (const auto& f : m_functions)  // prototypes: a function's subgraph may call another's
            functions.line(std::string(graph::typeName(def(f.node)->inputs[f.input].type.fixed)) + " " + f.name + "(vec2 st);",
                           m_graph.nodes[f.node].id);
        for (const auto& f : m_functions) {
            const InputDef& in = def(f.node)->inputs[f.input];
            const std::string type(graph::typeName(in.type.fixed));
            const std::string& owner = m_graph.nodes[f.node].id;
            functions.line(type + " " + f.name + "(vec2 st) {  // input " + quoted(in.name) + " of node " + quoted(owner) +
                               " as a function of (s, t)", owner);
            for (size_t i : f.order) emitNode(functions, i, Scope{"st"});
            const graph::LinkTarget& t = m_typing.link(f.node, f.input);
            const size_t src = static_cast<size_t>(t.node);
            const ValueType have = typesOf(src).outputs[static_cast<size_t>(t.output)];
            const std::string& output = def(src)->outputs[static_cast<size_t>(t.output)].name;
            functions.line("    return " + graph::coerceExpression(outputVar(src, output), have, in.type.fixed) + ";", owner);
            functions.line("}", owner);
        }
        if (m_options.root) {
            const size_t i = m_root;
            const NodeDefinition* d = def(i);
            const ValueType t = typesOf(i).outputs[static_cast<size_t>(d->outputIndex(m_options.root->output))];
            const std::string color = graph::coerceExpression(outputVar(i, m_options.root->output), t, ValueType::Vec3);
            body.line("    sg_emit(vec4(" + color + ", 1.0));  // preview of " + quoted(m_options.root->node + "." + m_options.root->output),
                      m_options.root->node);
        }

        Emitter e;
        e.line("#version " + std::to_string(glslVersion) + " core");
        e.line("// generated by shadegraph from " + quoted(m_graph.name) + " - do not edit");
        e.block(*shaders::findEmbedded("lib/scene.glsl"));
        e.block(*libText("context", stage));

        std::vector<std::string> libs;
        std::vector<const NodeDefinition*> defs;
        std::vector<size_t> firstUse;
        for (size_t i : m_allNodes) {
            const NodeDefinition* d = def(i);
            for (const auto& lib : d->uses)
                if (std::find(libs.begin(), libs.end(), lib) == libs.end()) libs.push_back(lib);
            for (const auto& out : d->outputs)
                if (outputUsed(m_graph.nodes[i], out))
                    for (const auto& lib : out.uses)
                        if (std::find(libs.begin(), libs.end(), lib) == libs.end()) libs.push_back(lib);
            if (std::find(defs.begin(), defs.end(), d) == defs.end()) {
                defs.push_back(d);
                firstUse.push_back(i);
            }
        }
        for (const auto& lib : libs) {
            if (auto t = libText(lib, stage)) e.block(*t);
            else fail("node definitions use missing shader module \"" + lib + "\" (shaders/lib/" + lib + ".glsl)");
        }
        for (size_t k = 0; k < defs.size(); ++k)
            if (!defs[k]->glsl.empty()) e.block(defs[k]->glsl, m_graph.nodes[firstUse[k]].id);

        if (m_uniforms.size() > kPlainUniformLimit) declarePackedUniforms(e);
        else declarePlainUniforms(e);
        for (const auto& s : m_samplers) e.line("uniform sampler2D " + s.name + ";", s.node);
        e.append(functions);

        e.line("void main() {");
        e.line("    sg_init_context();");
        e.append(body);
        e.line("}");
        return e;
    }

    static std::string literal(const UniformInfo& u) {
        if (u.type == ValueType::Float) return glslFloat(u.value[0]);
        std::string init = std::string(graph::typeName(u.type)) + "(";
        for (int c = 0; c < graph::componentCount(u.type); ++c) init += (c ? ", " : "") + glslFloat(u.value[c]);
        return init + ")";
    }

    void declarePlainUniforms(Emitter& e) const {
        for (const auto& u : m_uniforms) {
            const std::string head = "uniform " + std::string(graph::typeName(u.type)) + " " + u.name;
            e.line(m_options.initializeUniforms ? head + " = " + literal(u) + ";" : head + ";", u.node);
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
        const int slots = (offset + 3) / 4;
        m_packedSlots = slots;
        std::string head = "uniform vec4 " + std::string(kPackedArray) + "[" + std::to_string(slots) + "]";
        if (m_options.initializeUniforms) {
            std::vector<float> values(static_cast<size_t>(slots) * 4, 0.0f);
            for (const auto& u : m_uniforms)
                for (int c = 0; c < graph::componentCount(u.type); ++c) values[u.packedOffset + c] = u.value[c];
            head += " = vec4[" + std::to_string(slots) + "](";
            for (int k = 0; k < slots; ++k) {
                head += k ? ", vec4(" : "vec4(";
                for (int c = 0; c < 4; ++c) head += (c ? ", " : "") + glslFloat(values[k * 4 + c]);
                head += ")";
            }
            head += ")";
        }
        e.line(head + ";");
        for (const auto& u : m_uniforms) {
            const int n = graph::componentCount(u.type);
            e.line("#define " + u.name + " " + kPackedArray + "[" + std::to_string(u.packedOffset / 4) + "]." +
                       std::string("xyzw").substr(u.packedOffset % 4, n),
                   u.node);
        }
    }

    Emitter emitFixedStage(Stage graphStage) const {
        Emitter e;
        e.line("#version 330 core");
        if (graphStage == Stage::Fragment) {
            e.block(*shaders::findEmbedded("lib/scene.glsl"));
            e.block(*shaders::findEmbedded("stages/standard.vert"));
        } else {
            e.block(*shaders::findEmbedded("stages/gouraud.frag"));
        }
        return e;
    }

    const graph::Graph& m_graph;
    const graph::NodeRegistry& m_registry;
    const Options& m_options;
    std::vector<Diagnostic> m_diagnostics;
    graph::GraphTyping m_typing;
    size_t m_root = 0;
    std::vector<size_t> m_order;     // main()'s nodes, dependencies first
    std::vector<size_t> m_allNodes;  // main's and every function subgraph's
    std::vector<FunctionInput> m_functions;
    std::unordered_map<uint64_t, size_t> m_uniformFor;  // (node << 16 | input) -> index in m_uniforms
    std::vector<std::vector<bool>> m_usedOutputs;  // per node, per output of its definition
    std::unordered_map<size_t, std::string> m_idents;
    NameTable m_names;
    std::vector<UniformInfo> m_uniforms;
    int m_packedSlots = 0;
    std::vector<SamplerInfo> m_samplers;
    std::unordered_map<std::string, std::string> m_samplerNames;
};

}  // namespace

Result generate(const graph::Graph& graph, const graph::NodeRegistry& registry, const Options& options) {
    return Generator(graph, registry, options).run();
}

}  // namespace codegen
