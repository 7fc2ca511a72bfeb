// Command-line overrides of a graph's values (`render --set node.input=value`, also a setting:
// `--set tex.min_filter=nearest`), checked like a file's own constants, each problem naming the
// override, the node, the input and the type it expects.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graph/diagnostic.h"
#include "graph/graph.h"
#include "graph/node_registry.h"

namespace graph {

struct Override {
    std::string node;   // node id (may itself hold dots: the input is after the last one), or a
                        // path into groups, "skin/n" (graph/groups.h: it changes every instance)
    std::string name;   // input or setting
    std::string value;  // as written: "0.5", "1,0.5,0", "nearest"
    std::string text;   // the whole argument, for messages
};

// Parses "node.name=value"; nothing and *error (saying the expected shape) when malformed.
std::optional<Override> parseOverride(const std::string& argument, std::string* error);

// Applies the overrides in order: an input gets the constant (a float or 2 to 4 comma-separated
// numbers, as many as its type has components), a setting the string. Errors: an unknown node,
// input or setting (listing the valid names), a value of the wrong shape or not a number, an
// input that is linked (an override replaces values, not links).
std::vector<Diagnostic> applyOverrides(Graph& graph, const NodeRegistry& registry,
                                       const std::vector<Override>& overrides);

}  // namespace graph
