// Validation of a graph against the node catalogue, and the port types it infers on the way.
#pragma once

#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include "graph/diagnostic.h"
#include "graph/graph.h"
#include "graph/node_registry.h"

namespace graph {

// The resolved types of one node's ports, indexed like its definition's inputs and outputs.
struct NodeTyping {
    std::vector<ValueType> inputs;
    std::vector<ValueType> outputs;
};

struct GraphTyping {
    std::unordered_map<std::string, NodeTyping> nodes;
    const NodeTyping* find(const std::string& id) const;
};

// Every problem in the graph: duplicate ids, unknown types, inputs, outputs and settings, dangling
// links, wrong value shapes, cycles, type mismatches, not exactly one output node. Never throws.
// If `typing` is given it receives the port types of every node that could be typed.
// With `checkFiles`, file settings (textures) must name files that exist, relative to graph.baseDir.
std::vector<Diagnostic> validateGraph(const Graph& graph, const NodeRegistry& registry,
                                      GraphTyping* typing = nullptr, bool checkFiles = true);

// The type of an input or output port of `node` given the types of its generic inputs.
// Used by the editor to colour pins; validateGraph() is the complete check.
ValueType resolveSettingType(const Node& node, const NodeDefinition& def, const PortType& type);

// A file named in the graph, resolved against the graph's folder.
std::filesystem::path resolvePath(const Graph& graph, const std::string& file);

// The value an absent setting takes.
std::string settingValue(const Node& node, const SettingDef& def);

}  // namespace graph
