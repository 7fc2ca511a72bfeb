// Variations: a counter-based generator keyed by (seed, variation, node, input), so that each
// value depends on nothing else.
#include "graph/variations.h"

#include <cmath>
#include <stdexcept>

#include "graph/fnv1a.h"
#include "graph/groups.h"

namespace graph {

namespace {

// splitmix64's finaliser: a good 64-bit mix of a counter.
unsigned long long mix(unsigned long long x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

}  // namespace

namespace {

Value sampled(const std::string& node, const std::string& input, Value value, double min, double max,
              unsigned long long seed, unsigned long long variation) {
    const unsigned long long key = mix(mix(seed) ^ mix(variation + 0x632be59bd9b4e019ull) ^ fnv1a(node + '.' + input));
    for (int c = 0; c < value.size; ++c) {
        const double u = static_cast<double>(mix(key + static_cast<unsigned long long>(c)) >> 11) * 0x1.0p-53;
        value.v[static_cast<size_t>(c)] = std::round((min + u * (max - min)) * 1e6) / 1e6;
    }
    return value;
}

// The input's current constant, or its default.
Value constantOf(const Node& node, const InputDef& in) {
    const InputValue* current = node.input(in.name);
    const Value* constant = current ? asConstant(*current) : nullptr;
    return constant ? *constant : in.defaultValue;
}

}  // namespace

std::optional<VaryInput> parseVaryInput(const std::string& argument, std::string* error) {
    auto fail = [&](const std::string& why) -> std::optional<VaryInput> {
        *error = "--vary " + argument + ": " + why;
        return std::nullopt;
    };
    VaryInput vary;
    vary.text = argument;
    const size_t equals = argument.find('=');
    const std::string name = argument.substr(0, equals);
    const size_t dot = name.rfind('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == name.size()) return fail("expected node.input or node.input=min:max");
    vary.node = name.substr(0, dot);
    vary.input = name.substr(dot + 1);
    if (equals == std::string::npos) return vary;
    const std::string range = argument.substr(equals + 1);
    const size_t colon = range.find(':');
    if (colon == std::string::npos) return fail("the range must be min:max");
    try {
        size_t used = 0;
        vary.min = std::stod(range.substr(0, colon), &used);
        if (used != colon) return fail("the range must be min:max, two numbers");
        const std::string upper = range.substr(colon + 1);
        vary.max = std::stod(upper, &used);
        if (used != upper.size()) return fail("the range must be min:max, two numbers");
    } catch (const std::exception&) {
        return fail("the range must be min:max, two numbers");
    }
    if (!std::isfinite(*vary.min) || !std::isfinite(*vary.max) || *vary.min > *vary.max)
        return fail("min must be a number not above max");
    return vary;
}

std::vector<SampledValue> sampleVariation(const Graph& graph, const NodeRegistry& registry, unsigned long long seed,
                                          unsigned long long variation, const std::vector<VaryInput>& only,
                                          std::vector<Diagnostic>* problems) {
    std::vector<SampledValue> samples;
    const auto types = registryWithGroups(graph, registry);  // instances' inputs vary like any node's
    if (only.empty()) {
        for (const Node& node : graph.nodes) {
            const NodeDefinition* def = types->resolve(node);
            if (!def || node.mute) continue;
            for (const InputDef& in : def->inputs) {
                const InputValue* current = node.input(in.name);
                if ((current && asLink(*current)) || in.isFunction() || !in.contextDefault.empty() || !in.min || !in.max) continue;
                samples.push_back({node.id, in.name, sampled(node.id, in.name, constantOf(node, in), *in.min, *in.max, seed, variation)});
            }
        }
        return samples;
    }
    auto problem = [&](const VaryInput& vary, const std::string& why) {
        if (!problems) return;
        Diagnostic d;
        d.message = "--vary " + vary.text + ": " + why;
        d.node = vary.node;
        d.field = vary.input;
        problems->push_back(std::move(d));
    };
    for (const VaryInput& vary : only) {
        const Node* node = graph.find(vary.node);
        const NodeDefinition* def = node ? types->resolve(*node) : nullptr;
        const InputDef* in = def ? def->findInput(vary.input) : nullptr;
        const InputValue* current = node ? node->input(vary.input) : nullptr;
        if (!node) problem(vary, "the graph has no node \"" + vary.node + "\"");
        else if (!in) problem(vary, "node \"" + vary.node + "\" (" + node->type + ") has no input \"" + vary.input + "\"");
        else if (current && asLink(*current)) problem(vary, "the input is linked: only a value can vary");
        else if (in->isFunction() || !in->contextDefault.empty()) problem(vary, "the input takes no constant value");
        else if (!(vary.min ? true : in->min && in->max)) problem(vary, "the input has no UI range: give one (=min:max)");
        else
            samples.push_back({vary.node, vary.input,
                               sampled(vary.node, vary.input, constantOf(*node, *in), vary.min ? *vary.min : *in->min,
                                       vary.max ? *vary.max : *in->max, seed, variation)});
    }
    return samples;
}

void applySamples(Graph& graph, const std::vector<SampledValue>& samples) {
    for (const SampledValue& s : samples)
        if (Node* node = graph.find(s.node)) node->setInput(s.input, s.value);
}

}  // namespace graph
