// Random variations of a graph (render --variations): values for its unconnected numeric inputs,
// each within its definition's UI range, reproducible from the seed and the variation's number
// alone (not from the batch's order or shard).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graph/diagnostic.h"
#include "graph/graph.h"
#include "graph/node_registry.h"

namespace graph {

struct SampledValue {
    std::string node;
    std::string input;
    Value value;
};

// An input to vary (render --vary node.input[=min:max]); its range, when given, replaces the
// definition's UI range.
struct VaryInput {
    std::string node;
    std::string input;
    std::optional<double> min, max;
    std::string text;  // as written, for messages
};

// "node.input" or "node.input=min:max"; nothing and *error on a bad one (min above max included).
std::optional<VaryInput> parseVaryInput(const std::string& argument, std::string* error);

// The inputs a variation sets: with `only` empty, every input that is not linked, not a function
// input, has no shading-context default and has a UI range (min and max), in node then definition
// order; else the inputs `only` names, in its order, each in its own range or else its UI range
// (an input that cannot be varied is an error in *problems, naming the --vary, node and input).
// Each component uniform in its range, from (seed, variation, node, input) alone, rounded to 6
// decimals so that a manifest gives back the exact value.
std::vector<SampledValue> sampleVariation(const Graph& graph, const NodeRegistry& registry, unsigned long long seed,
                                          unsigned long long variation, const std::vector<VaryInput>& only = {},
                                          std::vector<Diagnostic>* problems = nullptr);

void applySamples(Graph& graph, const std::vector<SampledValue>& samples);

}  // namespace graph
