// Variations: a counter-based generator keyed by (seed, variation, node, input), so that each
// value depends on nothing else.
#include "graph/variations.h"

#include <cmath>

#include "graph/fnv1a.h"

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

std::vector<SampledValue> sampleVariation(const Graph& graph, const NodeRegistry& registry, unsigned long long seed,
                                          unsigned long long variation) {
    std::vector<SampledValue> samples;
    for (const Node& node : graph.nodes) {
        const NodeDefinition* def = registry.resolve(node);
        if (!def || node.mute) continue;
        for (const InputDef& in : def->inputs) {
            const InputValue* current = node.input(in.name);
            if ((current && asLink(*current)) || in.isFunction() || !in.contextDefault.empty() || !in.min || !in.max) continue;
            const Value* constant = current ? asConstant(*current) : nullptr;
            Value value = constant ? *constant : in.defaultValue;
            const unsigned long long key = mix(mix(seed) ^ mix(variation + 0x632be59bd9b4e019ull) ^ fnv1a(node.id + '.' + in.name));
            for (int c = 0; c < value.size; ++c) {
                const double u = static_cast<double>(mix(key + static_cast<unsigned long long>(c)) >> 11) * 0x1.0p-53;
                value.v[static_cast<size_t>(c)] = std::round((*in.min + u * (*in.max - *in.min)) * 1e6) / 1e6;
            }
            samples.push_back({node.id, in.name, value});
        }
    }
    return samples;
}

void applySamples(Graph& graph, const std::vector<SampledValue>& samples) {
    for (const SampledValue& s : samples)
        if (Node* node = graph.find(s.node)) node->setInput(s.input, s.value);
}

}  // namespace graph
