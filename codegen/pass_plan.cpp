// Each pass is the code generator's own output for a small graph: the node (as "n"), a source
// node per linked input that reads its texture, and a sink that writes the chosen output. So a
// pass computes exactly what the node computes in the compiled program, coercions and custom
// code included, from the one definition. A muted node or a reroute has no pass of its own: its
// output is the value it passes on (passedInput), as in the compiled program.
#include "codegen/pass_plan.h"

#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "codegen/codegen.h"
#include "graph/group_edit.h"
#include "graph/groups.h"
#include "graph/validate.h"

namespace codegen {

namespace {

using graph::NodeDefinition;
using graph::ValueType;

constexpr ValueType kTypes[] = {ValueType::Float, ValueType::Vec2, ValueType::Vec3, ValueType::Vec4};

// How a value texture holds a value of type t.
std::string swizzle(ValueType t) {
    switch (t) {
        case ValueType::Float: return ".x";
        case ValueType::Vec2: return ".xy";
        case ValueType::Vec3: return ".xyz";
        case ValueType::Vec4: return "";
    }
    return "";
}

std::string fetch(size_t slot, ValueType t) {
    return "texelFetch(sg_pass_in" + std::to_string(slot) + ", sg_pixel, 0)" + swizzle(t);
}

std::string inputType(ValueType t, size_t slot) {
    return "sg_pass_in_" + std::string(graph::typeName(t)) + "_" + std::to_string(slot);
}
std::string outputType(ValueType t) { return "sg_pass_out_" + std::string(graph::typeName(t)); }
std::string sampleType(const std::string& type, const std::string& input, size_t sample) {
    return "sg_pass_sample_" + type + "_" + input + "_" + std::to_string(sample);
}

// A node with no inputs whose one output reads texture slot `slot`.
NodeDefinition passInput(ValueType t, size_t slot) {
    NodeDefinition d;
    d.type = inputType(t, slot);
    graph::OutputDef out;
    out.name = "value";
    out.type.fixed = t;
    out.expr = fetch(slot, t);
    d.outputs.push_back(out);
    return d;
}

// Value `own` of type t, read through slot `slot`'s choice: the slot's value if the pass's bits
// say it is linked (GLSL, of type t).
std::string choice(ValueType t, size_t slot, const std::string& own) {
    const std::string widened = t == ValueType::Vec4   ? own
                                : t == ValueType::Vec3 ? "vec4(" + own + ", 0.0)"
                                : t == ValueType::Vec2 ? "vec4(" + own + ", 0.0, 0.0)"
                                                       : "vec4(" + own + ")";
    const std::string k = std::to_string(slot);
    return "sg_pass_input(sg_pass_in" + k + ", " + k + ", " + widened + ")" + swizzle(t);
}

std::string choiceType(ValueType t, size_t slot, const std::string& context) {
    return "sg_pass_choice_" + std::string(graph::typeName(t)) + "_" + std::to_string(slot) +
           (context.empty() ? "" : "_" + context);
}

// Input `slot` of a node whose pass does not depend on which inputs are linked: the value in
// texture slot `slot` if the pass's uniform bits say it is linked, else the node's own value: its
// "value" uniform, or for an input with a context default (`context`, the normal say) that
// context value unless the bits say a constant was typed in, so that typing one needs no new
// program either.
NodeDefinition passChoice(ValueType t, size_t slot, const std::string& context) {
    NodeDefinition d;
    d.type = choiceType(t, slot, context);
    graph::InputDef in;
    in.name = "value";
    in.type.fixed = t;
    in.defaultValue.size = graph::componentCount(t);
    d.inputs.push_back(in);
    std::string own = "{{value}}";
    if (!context.empty()) {
        in.name = "context";
        in.contextDefault = context;
        d.inputs.push_back(in);
        own = "(sg_pass_constant(" + std::to_string(slot) + ") ? {{value}} : {{context}})";
    }
    graph::OutputDef out;
    out.name = "value";
    out.type.fixed = t;
    out.expr = choice(t, slot, own);
    d.outputs.push_back(out);
    return d;
}

// `v` as a value of type `to`, converted as graph::coercion() converts it in GLSL: a choice's
// uniform has its input's type whatever the constant's shape, so that the shape is not part of
// the kind either.
graph::Value coerced(graph::Value v, ValueType to) {
    const int n = graph::componentCount(to);
    for (int c = v.size; c < n; ++c) v.v[c] = v.size == 1 ? v.v[0] : c == 3 ? 1.0 : 0.0;
    for (int c = n; c < 4; ++c) v.v[c] = 0.0;
    v.size = n;
    return v;
}

// Whether node `node`'s pass reads every input through a choice (its kind independent of which
// inputs are linked): not a muted node, which has no pass of its own (passedInput), nor one with
// more inputs and samples than texture slots.
bool readsThroughChoices(const graph::Node& node, const NodeDefinition& def) {
    if (node.mute && !def.isOutput) return false;
    size_t slots = def.inputs.size();
    for (const graph::InputDef& in : def.inputs) slots += in.samples.size();
    return slots <= kPassInputSlots;
}

constexpr int kComputed = -2;  // passedInput(): an output the node computes
constexpr int kZero = -1;      // passedInput(): a muted output with no input of its type, a zero

// What output `output` of node `i` passes on instead of computing it, as the compiled program does
// (codegen's pass-throughs): a muted node's first input of the output's type, a linked one first
// (kZero if none; never a function input), an alias output's input (reroute's); else kComputed.
int passedInput(const graph::Graph& g, const graph::GraphTyping& typing, size_t i, int output) {
    const NodeDefinition* d = typing.definitions[i];
    if (output < 0 || !d || d->isOutput) return kComputed;
    const size_t k = static_cast<size_t>(output);
    if (!g.nodes[i].mute) return d->outputs[k].alias.empty() ? kComputed : d->inputIndex(d->outputs[k].alias);
    return graph::mutedInput(typing, i, k);  // kZero if none
}

// The root of a pass: writes its input as the pixel's value.
NodeDefinition passOutput(ValueType t) {
    NodeDefinition d;
    d.type = outputType(t);
    d.function = "sg_pass_out_" + std::string(graph::typeName(t));
    d.isOutput = true;
    graph::InputDef in;
    in.name = "value";
    in.type.fixed = t;
    in.defaultValue.size = graph::componentCount(t);
    d.inputs.push_back(in);
    const std::string widened = t == ValueType::Vec4   ? "v"
                                : t == ValueType::Vec3 ? "vec4(v, 1.0)"
                                : t == ValueType::Vec2 ? "vec4(v, 0.0, 1.0)"
                                                       : "vec4(v, 0.0, 0.0, 1.0)";
    d.glsl = "void " + d.function + "(" + std::string(graph::typeName(t)) + " v) { sg_emit(" + widened + "); }\n";
    return d;
}

// Node type `def`'s sample `sample` of function input `input` as a node of its own: the same
// inputs, one vec2 output, the sample's expression (e.g. bump's "{{@texcoord}} + vec2({{delta}}, 0.0)").
NodeDefinition sampleCoordinate(const NodeDefinition& def, size_t input, size_t sample) {
    NodeDefinition d;
    d.type = sampleType(def.type, def.inputs[input].name, sample);
    d.inputs = def.inputs;
    for (graph::InputDef& in : d.inputs) in.samples.clear();
    d.settings = def.settings;
    d.glsl = def.glsl;  // the expression may call the node's helpers
    d.uses = def.uses;
    d.samplers = def.samplers;
    d.glslVersion = def.glslVersion;
    graph::OutputDef out;
    out.name = "st";
    out.type.fixed = ValueType::Vec2;
    out.expr = def.inputs[input].samples[sample];
    d.outputs.push_back(out);
    return d;
}

// Uniforms without initializers: a pass's source is the same whatever the node's values.
Options passOptions() {
    Options o;
    o.pass = true;
    o.initializeUniforms = false;
    return o;
}

// The graph with every group instance but the muted ones replaced by its group's nodes, deepest last.
bool dissolveGroups(graph::Graph& graph, std::string* error) {
    for (graph::Group& group : graph.groups)
        if (!group.library.empty()) graph::makeGroupLocal(group, graph);  // its textures' paths, made absolute
    for (size_t guard = 0; guard < 100000; ++guard) {
        const graph::Node* instance = nullptr;
        // A muted instance stays: it passes an input on, as a muted node does (passedInput).
        for (const graph::Node& n : graph.nodes)
            if (!n.mute && graph.findGroup(n.type)) instance = &n;
        if (!instance) return true;
        graph::CommandPtr ungroup = graph::ungroupNode(graph, instance->id, nullptr, error);
        if (!ungroup) return false;
        ungroup->apply(graph);
    }
    *error = "groups nest too deep to evaluate";
    return false;
}

class Planner {
public:
    Planner(const graph::Graph& flat, const graph::GraphTyping& typing, const graph::NodeRegistry& passTypes,
            PassPlanResult& result)
        : m_graph(flat), m_typing(typing), m_types(passTypes), m_result(result) {}

    // The value of output `output` of node `node` (-1: the output node's colour) with texture
    // coordinate `texcoord`; its pass and those it needs are scheduled first. Depth-first with a
    // stack of its own: a chain of 100,000 nodes must not exhaust the thread's.
    int value(size_t node, int output, int texcoord) {
        const Key root{node, output, texcoord};
        std::vector<Key> stack{root};
        while (!stack.empty() && m_result.fallback.empty()) {
            const Key request = stack.back();
            if (m_values.count(request)) {
                stack.pop_back();
            } else if (std::optional<Key> needed = missing(request)) {
                stack.push_back(*needed);
            } else {
                m_values[request] = std::get<1>(request) <= -2 ? buildSample(request) : buildValue(request);
                stack.pop_back();
            }
        }
        auto found = m_values.find(root);
        return m_result.fallback.empty() && found != m_values.end() ? found->second : -1;
    }

private:
    // (node, output or sampleCode(), texture coordinate's value or -1): what a pass computes.
    using Key = std::tuple<size_t, int, int>;
    static int sampleCode(size_t input, size_t sample) { return -2 - static_cast<int>(input * 64 + sample); }

    // The first value `request` reads that is not scheduled yet, if any.
    std::optional<Key> missing(const Key& request) const {
        const auto [node, slot, texcoord] = request;
        const NodeDefinition* def = m_typing.definitions[node];
        const graph::Node& source = m_graph.nodes[node];
        if (const int in = slot <= -2 ? kComputed : passedInput(m_graph, m_typing, node, slot); in != kComputed) {
            const graph::LinkTarget* t = in >= 0 ? &m_typing.link(node, static_cast<size_t>(in)) : nullptr;
            if (t && t->node >= 0 && !m_values.count(Key{static_cast<size_t>(t->node), t->output, texcoord}))
                return Key{static_cast<size_t>(t->node), t->output, texcoord};
            return std::nullopt;
        }
        for (size_t k = 0; k < def->inputs.size(); ++k) {
            const graph::InputDef& in = def->inputs[k];
            const graph::InputValue* v = source.input(in.name);
            if (!v || !graph::asLink(*v)) continue;
            const graph::LinkTarget& t = m_typing.link(node, k);
            if (!in.isFunction()) {
                const Key read{static_cast<size_t>(t.node), t.output, texcoord};
                if (!m_values.count(read)) return read;
                continue;
            }
            if (slot <= -2) continue;  // a sample's coordinate reads no function input
            for (size_t s = 0; s < in.samples.size(); ++s) {
                const Key coordinate{node, sampleCode(k, s), texcoord};
                auto at = m_values.find(coordinate);
                if (at == m_values.end()) return coordinate;
                const Key read{static_cast<size_t>(t.node), t.output, at->second};
                if (!m_values.count(read)) return read;
            }
        }
        return std::nullopt;
    }

    // A value `missing()` found scheduled.
    int known(size_t node, int slot, int texcoord) const { return m_values.at(Key{node, slot, texcoord}); }

    // The pass of a node output whose inputs are all scheduled.
    int buildValue(const Key& key) {
        const auto [node, output, texcoord] = key;
        if (const int in = passedInput(m_graph, m_typing, node, output); in != kComputed) return passOn(key, in);
        const graph::Node& source = m_graph.nodes[node];
        const NodeDefinition* def = m_typing.definitions[node];
        Pass pass;
        pass.texcoord = texcoord;
        pass.node = source.id;
        pass.output = output >= 0 ? def->outputs[static_cast<size_t>(output)].name : "";
        if (output >= 0) pass.type = m_typing.outputType(node, static_cast<size_t>(output));

        graph::Graph g = frame();
        graph::Node n = source;
        n.id = "n";
        Options options = passOptions(), genericOptions = passOptions();
        // Two programs for a node that reads through choices: `g` with its linked inputs read from
        // their slots (the kind of these links), `generic` through choices (the kind of any links).
        const bool choices = readsThroughChoices(source, *def);
        if (choices) pass.inputs.assign(def->inputs.size(), -1);  // slot k for input k
        graph::Graph generic = frame();
        graph::Node viaChoices = n;
        for (size_t k = 0; k < def->inputs.size(); ++k) {
            const graph::InputDef& in = def->inputs[k];
            const graph::InputValue* v = source.input(in.name);
            const bool linked = v && graph::asLink(*v);
            if (choices && !in.isFunction()) {
                generic.nodes.push_back(choiceNode(pass, node, k, linked ? nullptr : v, texcoord));
                viaChoices.setInput(in.name, graph::Link{generic.nodes.back().id, "value"});
            }
            // A function input's samples: a slot each, after the inputs', linked or not; the
            // generic program reads each through a choice of it and the input's own value.
            std::vector<size_t> sampleSlots;
            if (choices && in.isFunction()) {
                std::vector<std::string>& arguments = genericOptions.sampleArguments["n." + in.name];
                for (size_t s = 0; s < in.samples.size(); ++s) {
                    sampleSlots.push_back(bind(pass, -1));
                    arguments.push_back(choice(in.type.fixed, sampleSlots.back(), "{{own}}"));
                }
                viaChoices.clearInput(in.name);
                if (v && !linked) viaChoices.setInput(in.name, *v);
            }
            if (!linked) continue;
            const graph::LinkTarget& t = m_typing.link(node, k);
            const ValueType type = m_typing.outputType(static_cast<size_t>(t.node), static_cast<size_t>(t.output));
            if (!in.isFunction()) {
                const size_t slot = choices ? k : bind(pass, known(static_cast<size_t>(t.node), t.output, texcoord));
                g.nodes.push_back(sourceNode(type, slot));
                n.setInput(in.name, graph::Link{g.nodes.back().id, "value"});
                continue;
            }
            // A function input: its subgraph drawn once per sample, at the sample's coordinate.
            std::vector<std::string>& arguments = options.sampleArguments["n." + in.name];
            for (size_t s = 0; s < in.samples.size(); ++s) {
                const int at = known(node, sampleCode(k, s), texcoord);
                const int value = known(static_cast<size_t>(t.node), t.output, at);
                size_t slot = 0;
                if (choices) {
                    slot = sampleSlots[s];
                    pass.inputs[slot] = value;
                    if (type == ValueType::Float) pass.scalarInputs |= 1u << slot;
                } else {
                    slot = bind(pass, value);
                }
                const graph::Coercion c = graph::coercion(type, in.type.fixed);
                arguments.push_back(std::string(c.prefix) + fetch(slot, type) + std::string(c.suffix));
            }
            n.clearInput(in.name);
        }
        g.nodes.insert(g.nodes.begin(), std::move(n));
        generic.nodes.insert(generic.nodes.begin(), std::move(viaChoices));
        if (output >= 0) {
            const graph::Node sink = sinkNode(m_typing.outputType(node, static_cast<size_t>(output)), pass.output);
            g.nodes.push_back(sink);
            generic.nodes.push_back(sink);
        }
        const int target = schedule(std::move(pass), g, options, choices ? &generic : nullptr, &genericOptions);
        if (target >= 0 && choices) relabelChoices(*def);
        return target;
    }

    // A choice's uniform in the last pass's generic program holds the node's input's value: named
    // so, as the node's own are.
    void relabelChoices(const NodeDefinition& def) {
        for (UniformInfo& u : m_result.plan.passes.back().generic.uniforms)
            if (u.input == "value" && u.node.size() > 1 && u.node[0] == 'c') {
                u.input = def.inputs[std::stoul(u.node.substr(1))].name;
                u.node = "n";
            }
    }

    // Output `output` of a node that passes input `in` on (or kZero): the linked value itself where
    // it has the output's type, else a pass of one choice (the linked value coerced, or the input's
    // own value): a program per type and context default, whatever the node, so muting draws at once.
    int passOn(const Key& key, int in) {
        const auto [node, output, texcoord] = key;
        const graph::Node& source = m_graph.nodes[node];
        const NodeDefinition* def = m_typing.definitions[node];
        const ValueType type = m_typing.outputType(node, static_cast<size_t>(output));
        const graph::InputDef* input = in >= 0 ? &def->inputs[static_cast<size_t>(in)] : nullptr;
        Pass pass;
        pass.texcoord = texcoord;
        pass.node = source.id;
        pass.output = def->outputs[static_cast<size_t>(output)].name;
        pass.type = type;
        pass.inputs = {-1};
        graph::Node choice;
        choice.id = "n";
        choice.type = choiceType(type, 0, input ? input->contextDefault : "");
        const graph::LinkTarget* t = input ? &m_typing.link(node, static_cast<size_t>(in)) : nullptr;
        const graph::InputValue* v = input ? source.input(input->name) : nullptr;
        if (t && t->node >= 0) {
            const int value = known(static_cast<size_t>(t->node), t->output, texcoord);
            const ValueType from = m_typing.outputType(static_cast<size_t>(t->node), static_cast<size_t>(t->output));
            if (from == type) return value;  // the same value: no pass
            pass.inputs[0] = value;
            if (from == ValueType::Float) pass.scalarInputs = 1;
        } else if (const graph::Value* constant = v ? graph::asConstant(*v) : nullptr) {
            choice.setInput("value", coerced(*constant, type));
            if (!input->contextDefault.empty()) pass.constantInputs = 1;
        } else {
            graph::Value zero;
            choice.setInput("value", coerced(input ? input->defaultValue : zero, type));
        }
        graph::Graph g = frame();
        g.nodes = {choice, sinkNode(type, "value")};
        const int target = schedule(std::move(pass), g, passOptions());
        if (target >= 0 && input)  // the choice's uniform holds the node's input's value: named so
            for (UniformInfo& u : m_result.plan.passes.back().program.uniforms)
                if (u.node == "n" && u.input == "value") u.input = input->name;
        return target;
    }

    // The choice that input k of `node` reads through in its pass: the linked value bound to slot
    // k, or (`constant` or the input's default) the node's own value.
    graph::Node choiceNode(Pass& pass, size_t node, size_t k, const graph::InputValue* constant, int texcoord) {
        const graph::InputDef& in = m_typing.definitions[node]->inputs[k];
        const ValueType want = m_typing.inputType(node, k);
        graph::Node c;
        c.id = "c" + std::to_string(k);
        c.type = choiceType(want, k, in.contextDefault);
        if (const graph::LinkTarget& t = m_typing.link(node, k); t.node >= 0) {
            pass.inputs[k] = known(static_cast<size_t>(t.node), t.output, texcoord);
            if (m_typing.outputType(static_cast<size_t>(t.node), static_cast<size_t>(t.output)) == ValueType::Float)
                pass.scalarInputs |= 1u << k;
        } else if (constant) {
            c.setInput("value", coerced(*graph::asConstant(*constant), want));
            if (!in.contextDefault.empty()) pass.constantInputs |= 1u << k;
        } else {
            c.setInput("value", coerced(in.defaultValue, want));
        }
        return c;
    }

    // A sample's coordinate (sample `code % 64` of function input `code / 64`, code = -2 - slot):
    // what the function input's subgraph runs at.
    int buildSample(const Key& key) {
        const auto [node, slot, texcoord] = key;
        const size_t input = static_cast<size_t>(-2 - slot) / 64, sample = static_cast<size_t>(-2 - slot) % 64;
        const graph::Node& source = m_graph.nodes[node];
        const NodeDefinition* def = m_typing.definitions[node];
        Pass pass;
        pass.texcoord = texcoord;
        pass.node = source.id;
        pass.output = def->inputs[input].name + "#" + std::to_string(sample);
        pass.type = ValueType::Vec2;
        graph::Graph g = frame();
        graph::Node n = source;
        n.id = "n";
        n.type = sampleType(def->type, def->inputs[input].name, sample);
        n.mute = false;
        // As buildValue(): slot k for input k, and a generic program reading through choices.
        const bool choices = readsThroughChoices(source, *def);
        if (choices) pass.inputs.assign(def->inputs.size(), -1);
        graph::Graph generic = frame();
        graph::Node viaChoices = n;
        for (size_t k = 0; k < def->inputs.size(); ++k) {
            const graph::InputDef& in = def->inputs[k];
            const graph::InputValue* v = source.input(in.name);
            const bool linked = v && graph::asLink(*v);
            if (in.isFunction()) {  // the coordinate does not read it
                if (linked) n.clearInput(in.name), viaChoices.clearInput(in.name);
                continue;
            }
            if (choices) {
                generic.nodes.push_back(choiceNode(pass, node, k, linked ? nullptr : v, texcoord));
                viaChoices.setInput(in.name, graph::Link{generic.nodes.back().id, "value"});
            }
            if (!linked) continue;
            const graph::LinkTarget& t = m_typing.link(node, k);
            const ValueType type = m_typing.outputType(static_cast<size_t>(t.node), static_cast<size_t>(t.output));
            const size_t bound = choices ? k : bind(pass, known(static_cast<size_t>(t.node), t.output, texcoord));
            g.nodes.push_back(sourceNode(type, bound));
            n.setInput(in.name, graph::Link{g.nodes.back().id, "value"});
        }
        g.nodes.insert(g.nodes.begin(), std::move(n));
        g.nodes.push_back(sinkNode(ValueType::Vec2, "st"));
        generic.nodes.insert(generic.nodes.begin(), std::move(viaChoices));
        generic.nodes.push_back(g.nodes.back());
        const int target = schedule(std::move(pass), g, passOptions(), choices ? &generic : nullptr);
        if (target >= 0 && choices) relabelChoices(*def);
        return target;
    }

    // A pass's graph before its nodes: the scene and the folder its textures are relative to.
    graph::Graph frame() const {
        graph::Graph g;
        g.name = "pass";  // not the graph's: a rename must not change every pass's source
        g.preview = m_graph.preview;
        g.baseDir = m_graph.baseDir;
        return g;
    }

    size_t bind(Pass& pass, int value) {
        pass.inputs.push_back(value);
        return pass.inputs.size() - 1;
    }

    static graph::Node sourceNode(ValueType type, size_t slot) {
        graph::Node s;
        s.id = "in" + std::to_string(slot);
        s.type = inputType(type, slot);
        return s;
    }

    static graph::Node sinkNode(ValueType type, const std::string& output) {
        graph::Node s;
        s.id = "out";
        s.type = outputType(type);
        s.setInput("value", graph::Link{"n", output});
        return s;
    }

    int schedule(Pass pass, const graph::Graph& g, const Options& options, const graph::Graph* generic = nullptr,
                 const Options* genericOptions = nullptr) {
        if (m_result.plan.passes.size() >= kMaxPasses) {
            fallback("more than " + std::to_string(kMaxPasses) + " passes");
            return -1;
        }
        if (pass.inputs.size() > kPassInputSlots) {
            fallback("node \"" + pass.node + "\" reads " + std::to_string(pass.inputs.size()) +
                     " linked values, more than an evaluator pass's " + std::to_string(kPassInputSlots));
            return -1;
        }
        Result generated = generate(g, m_types, options);
        if (!generated.ok()) {
            std::string why;
            for (const graph::Diagnostic& d : generated.diagnostics)
                if (d.severity == graph::Severity::Error) why = d.message;
            fallback("node \"" + pass.node + "\" has no pass: " + why);
            return -1;
        }
        pass.program = std::move(generated.program);
        if (generic) {
            Result viaChoices = generate(*generic, m_types, genericOptions ? *genericOptions : options);
            if (viaChoices.ok()) pass.generic = std::move(viaChoices.program);
        }
        pass.target = m_result.plan.valueCount++;
        m_result.plan.passes.push_back(std::move(pass));
        return m_result.plan.passes.back().target;
    }

    void fallback(const std::string& why) {
        if (m_result.fallback.empty()) m_result.fallback = why;
    }

    const graph::Graph& m_graph;
    const graph::GraphTyping& m_typing;
    const graph::NodeRegistry& m_types;
    PassPlanResult& m_result;
    std::map<Key, int> m_values;  // scheduled values (-1 where a pass could not be made)
};

}  // namespace

PassPlanResult planPasses(const graph::Graph& graph, const graph::NodeRegistry& registry,
                          const std::vector<std::string>& shownNodes) {
    PassPlanResult result;
    if (graph.shading == graph::Shading::Vertex) {
        result.fallback = "per-vertex shading is evaluated by the compiled program only";
        return result;
    }
    graph::Graph flat = graph;
    std::string error;
    const auto types = graph::registryWithGroups(graph, registry);
    if (!dissolveGroups(flat, &error)) {
        result.fallback = error;
        return result;
    }
    graph::GraphTyping typing;
    result.diagnostics = graph::validateGraph(flat, *types, &typing, false);
    if (graph::hasErrors(result.diagnostics)) return result;

    std::vector<NodeDefinition> passDefinitions;
    for (ValueType t : kTypes) {
        passDefinitions.push_back(passOutput(t));
        for (size_t slot = 0; slot < kPassInputSlots; ++slot) passDefinitions.push_back(passInput(t, slot));
    }
    std::map<std::string, bool> sampled;
    for (const NodeDefinition* def : typing.definitions) {
        if (!def || sampled[def->type]) continue;
        sampled[def->type] = true;
        for (size_t k = 0; k < def->inputs.size(); ++k)
            for (size_t s = 0; s < def->inputs[k].samples.size(); ++s)
                passDefinitions.push_back(sampleCoordinate(*def, k, s));
    }
    std::set<std::string> chosen;
    auto choose = [&](ValueType t, size_t slot, const std::string& context) {
        if (chosen.insert(choiceType(t, slot, context)).second) passDefinitions.push_back(passChoice(t, slot, context));
    };
    for (size_t i = 0; i < flat.nodes.size(); ++i) {
        const NodeDefinition* def = typing.definitions[i];
        if (!def || !typing.typed[i]) continue;
        for (size_t k = 0; k < def->outputs.size(); ++k)
            if (const int in = passedInput(flat, typing, i, static_cast<int>(k)); in != kComputed)
                choose(typing.outputType(i, k), 0, in >= 0 ? def->inputs[static_cast<size_t>(in)].contextDefault : "");
        if (!readsThroughChoices(flat.nodes[i], *def)) continue;
        for (size_t k = 0; k < def->inputs.size(); ++k) {
            if (def->inputs[k].isFunction()) continue;
            choose(typing.inputType(i, k), k, def->inputs[k].contextDefault);
        }
    }
    const graph::NodeRegistry passTypes = graph::NodeRegistry::layered(*types, std::move(passDefinitions));

    size_t output = flat.nodes.size();
    for (size_t i = 0; i < flat.nodes.size(); ++i)
        if (typing.definitions[i] && typing.definitions[i]->isOutput) output = i;
    if (output == flat.nodes.size()) {
        result.fallback = "the graph has no output node";
        return result;
    }
    Planner planner(flat, typing, passTypes, result);
    result.plan.result = planner.value(output, -1, -1);
    result.plan.resultPasses = result.plan.passes.size();
    for (const std::string& id : shownNodes) {
        if (!result.fallback.empty()) break;
        const graph::Node* original = graph.find(id);
        if (!original || graph.findGroup(original->type)) continue;
        const int i = typing.indexOf(id);
        if (i < 0 || !typing.definitions[static_cast<size_t>(i)] || typing.definitions[static_cast<size_t>(i)]->outputs.empty() ||
            !typing.typed[static_cast<size_t>(i)])
            continue;
        const int value = planner.value(static_cast<size_t>(i), 0, -1);
        if (value >= 0) result.plan.shown.push_back({id, value, typing.outputType(static_cast<size_t>(i), 0)});
    }
    if (!result.fallback.empty()) return result;
    PassPlan& plan = result.plan;
    plan.lastRead.assign(static_cast<size_t>(plan.valueCount), -1);
    for (size_t p = 0; p < plan.passes.size(); ++p) {
        for (int v : plan.passes[p].inputs)
            if (v >= 0) plan.lastRead[static_cast<size_t>(v)] = static_cast<int>(p);
        if (int v = plan.passes[p].texcoord; v >= 0) plan.lastRead[static_cast<size_t>(v)] = static_cast<int>(p);
    }
    for (size_t p = 0; p < plan.passes.size(); ++p) {
        int& last = plan.lastRead[static_cast<size_t>(plan.passes[p].target)];
        if (last < 0 && plan.passes[p].target != plan.result) last = static_cast<int>(p);
    }
    return result;
}

}  // namespace codegen
