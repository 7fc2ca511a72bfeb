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
    }
    while (!out.empty() && out.back() == '_') out.pop_back();
    return out.empty() ? "x" : out;
}

// A comment-safe, ASCII, one-line rendering of user text.
std::string quoted(const std::string& s) { return graph::Json(s).dump(-1, ' ', true, graph::Json::error_handler_t::replace); }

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
    void line(const std::string& text, const std::string& node = "") {
        size_t start = 0;
        while (true) {
            const size_t end = text.find('\n', start);
            m_lines.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
            m_nodes.push_back(node);
            if (end == std::string::npos) break;
            start = end + 1;
        }
    }
    void block(std::string_view text, const std::string& node = "") {
        std::string t(text);
        while (!t.empty() && t.back() == '\n') t.pop_back();
        line(t, node);
    }
    std::string source() const {
        std::string out;
        for (const auto& l : m_lines) out += l + "\n";
        return out;
    }
    const std::vector<std::string>& nodes() const { return m_nodes; }

private:
    std::vector<std::string> m_lines;
    std::vector<std::string> m_nodes;
};

class Generator {
public:
    Generator(const graph::Graph& g, const graph::NodeRegistry& r, const Options& o) : m_graph(g), m_registry(r), m_options(o) {}

    Result run() {
        Result result;
        m_diagnostics = graph::validateGraph(m_graph, m_registry, &m_typing, /*checkFiles=*/false);
        for (size_t i = 0; i < m_graph.nodes.size(); ++i) m_index.emplace(m_graph.nodes[i].id, i);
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

    const NodeDefinition* def(size_t i) const { return m_registry.find(m_graph.nodes[i].type); }

    bool findRoot() {
        if (m_options.root) {
            auto it = m_index.find(m_options.root->node);
            const NodeDefinition* d = it == m_index.end() ? nullptr : def(it->second);
            if (!d || !d->findOutput(m_options.root->output)) {
                fail("cannot preview \"" + m_options.root->node + "." + m_options.root->output + "\": no such node output",
                     m_options.root->node);
                return false;
            }
            m_root = it->second;
            return true;
        }
        for (size_t i = 0; i < m_graph.nodes.size(); ++i)
            if (const NodeDefinition* d = def(i); d && d->isOutput) {
                m_root = i;
                return true;
            }
        return false;  // validation already reported the missing output node
    }

    // Post-order from the root, iteratively (graph depth never becomes stack depth).
    void order() {
        std::vector<int> state(m_graph.nodes.size(), 0);  // 0 new, 1 open, 2 done
        std::vector<std::pair<size_t, size_t>> stack{{m_root, 0}};
        state[m_root] = 1;
        while (!stack.empty()) {
            auto& [node, next] = stack.back();
            const NodeDefinition* d = def(node);
            if (d && next < d->inputs.size()) {
                const graph::InputValue* v = m_graph.nodes[node].input(d->inputs[next++].name);
                const graph::Link* link = v ? graph::asLink(*v) : nullptr;
                if (!link) continue;
                auto it = m_index.find(link->node);
                if (it == m_index.end()) continue;
                m_usedOutputs.insert(link->node + "." + link->output);
                if (state[it->second] == 0) {
                    state[it->second] = 1;
                    stack.emplace_back(it->second, 0);
                }
                continue;
            }
            state[node] = 2;
            m_order.push_back(node);
            stack.pop_back();
        }
        if (m_options.root) m_usedOutputs.insert(m_options.root->node + "." + m_options.root->output);
        for (size_t i : m_order) m_inOrder.insert(m_graph.nodes[i].id);
    }

    // A per-node preview only cares about problems in the part of the graph it compiles.
    void keepRelevantDiagnostics() {
        m_diagnostics.erase(std::remove_if(m_diagnostics.begin(), m_diagnostics.end(),
                                           [&](const Diagnostic& d) { return !m_inOrder.count(d.node); }),
                            m_diagnostics.end());
    }

    bool outputUsed(const Node& n, const OutputDef& out) const { return m_usedOutputs.count(n.id + "." + out.name) > 0; }

    void nameEverything() {
        for (size_t i : m_order) m_idents[i] = m_names.claim("n_" + identifierPart(m_graph.nodes[i].id));
    }

    int version() const {
        int v = 330;
        for (size_t i : m_order) {
            const NodeDefinition* d = def(i);
            v = std::max(v, d->glslVersion);
            for (const auto& out : d->outputs)
                if (outputUsed(m_graph.nodes[i], out)) v = std::max(v, out.glslVersion);
        }
        return v;
    }

    std::string outputVar(size_t node, const std::string& output) const { return m_idents.at(node) + "_" + output; }

    // The GLSL for input k of node i, coerced to the input's resolved type; declares uniforms as needed.
    std::string argument(size_t i, size_t k, const graph::NodeTyping& types, Stage stage) {
        const Node& n = m_graph.nodes[i];
        const NodeDefinition* d = def(i);
        const InputDef& in = d->inputs[k];
        const ValueType want = types.inputs[k];
        const graph::InputValue* v = n.input(in.name);
        if (v) {
            if (const graph::Link* link = graph::asLink(*v)) {
                const size_t src = m_index.at(link->node);
                const NodeDefinition* sd = def(src);
                const ValueType have = m_typing.find(link->node)->outputs[sd->outputIndex(link->output)];
                return graph::coerceExpression(outputVar(src, link->output), have, want);
            }
        } else if (!in.contextDefault.empty()) {
            const graph::ContextValue* ctx = graph::findContextValue(in.contextDefault);
            return graph::coerceExpression(contextExpression(*ctx, stage), ctx->type, want);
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
        m_uniforms.push_back(u);
        return graph::coerceExpression(u.name, shape, want);
    }

    std::string contextExpression(const graph::ContextValue& ctx, Stage) const { return ctx.glsl; }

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
    std::string expand(const std::string& templ, size_t i, const std::vector<std::string>& args, Stage stage) {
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
                if (ctx) out += contextExpression(*ctx, stage);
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

    void emitNode(Emitter& body, size_t i, Stage stage) {
        const Node& n = m_graph.nodes[i];
        const NodeDefinition* d = def(i);
        const graph::NodeTyping& types = *m_typing.find(n.id);
        body.line("    // node " + quoted(n.id) + " (" + d->type + ")", n.id);
        std::vector<std::string> args;
        for (size_t k = 0; k < d->inputs.size(); ++k) args.push_back(argument(i, k, types, stage));
        if (!d->function.empty()) {
            std::string call = d->function + "(";
            for (const auto& s : d->samplers) call += samplerName(i, s) + ", ";
            for (const auto& a : args) call += a + ", ";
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
            std::string value = expand(out.expr, i, args, stage);
            if (out.exprType) value = graph::coerceExpression(value, *out.exprType, types.outputs[k]);
            body.line("    " + std::string(graph::typeName(types.outputs[k])) + " " + outputVar(i, out.name) + " = " +
                          value + ";", n.id);
        }
    }

    Emitter emitGraphStage(Stage stage, int glslVersion) {
        // Body first: it decides which uniforms and samplers exist.
        Emitter body;
        for (size_t i : m_order) emitNode(body, i, stage);
        if (m_options.root) {
            const size_t i = m_index.at(m_options.root->node);
            const NodeDefinition* d = def(i);
            const ValueType t = m_typing.find(m_options.root->node)->outputs[d->outputIndex(m_options.root->output)];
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
        for (size_t i : m_order) {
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

        for (const auto& u : m_uniforms) {
            std::string init = std::string(graph::typeName(u.type)) + "(";
            for (int c = 0; c < graph::componentCount(u.type); ++c) init += (c ? ", " : "") + glslFloat(u.value[c]);
            init += ")";
            if (u.type == ValueType::Float) init = glslFloat(u.value[0]);
            e.line("uniform " + std::string(graph::typeName(u.type)) + " " + u.name + " = " + init + ";", u.node);
        }
        for (const auto& s : m_samplers) e.line("uniform sampler2D " + s.name + ";", s.node);

        e.line("void main() {");
        e.line("    sg_init_context();");
        std::string bodyText = body.source();
        bodyText.pop_back();
        const auto& bodyNodes = body.nodes();
        size_t start = 0, line = 0;
        while (start <= bodyText.size()) {
            const size_t end = bodyText.find('\n', start);
            e.line(bodyText.substr(start, end == std::string::npos ? std::string::npos : end - start), bodyNodes[line++]);
            if (end == std::string::npos) break;
            start = end + 1;
        }
        e.line("}");
        return e;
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
    std::unordered_map<std::string, size_t> m_index;
    size_t m_root = 0;
    std::vector<size_t> m_order;
    std::unordered_set<std::string> m_inOrder;
    std::unordered_set<std::string> m_usedOutputs;
    std::unordered_map<size_t, std::string> m_idents;
    NameTable m_names;
    std::vector<UniformInfo> m_uniforms;
    std::vector<SamplerInfo> m_samplers;
    std::unordered_map<std::string, std::string> m_samplerNames;
};

}  // namespace

Result generate(const graph::Graph& graph, const graph::NodeRegistry& registry, const Options& options) {
    return Generator(graph, registry, options).run();
}

}  // namespace codegen
