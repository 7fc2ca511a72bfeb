// Random variations of a graph (render --variations): values for its unconnected numeric inputs,
// each within its definition's UI range, reproducible from the seed and the variation's number
// alone (not from the batch's order or shard).
#pragma once

#include <string>
#include <vector>

#include "graph/graph.h"
#include "graph/node_registry.h"

namespace graph {

struct SampledValue {
    std::string node;
    std::string input;
    Value value;
};

// The inputs a variation sets: every input that is not linked, not a function input, has no
// shading-context default and has a UI range (min and max), in node then definition order; each
// component uniform in the range (rounded to 6 decimals, so a manifest gives back the exact value).
std::vector<SampledValue> sampleVariation(const Graph& graph, const NodeRegistry& registry, unsigned long long seed,
                                          unsigned long long variation);

void applySamples(Graph& graph, const std::vector<SampledValue>& samples);

}  // namespace graph
