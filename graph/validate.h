// Validation of a graph against the node catalogue, and the port types it infers on the way.
#pragma once

#include <filesystem>
#include <optional>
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

// A link resolved to indices; -1 where its node id or output name does not resolve.
struct LinkTarget {
    int node = -1;    // in graph.nodes: the first node with the link's id
    int output = -1;  // in that node's definition's outputs
    bool resolved() const { return node >= 0 && output >= 0; }
};

// What validation resolves about the nodes, indexed like graph.nodes, so that the code generator
// and the editor never look a node, a definition or a link up by name again.
struct GraphTyping {
    std::unordered_map<std::string, size_t> index;   // node id -> the first node with that id
    std::vector<const NodeDefinition*> definitions;  // NodeRegistry::resolve() of each node; nullptr if unknown
    // Port types per node; empty for a node that cannot be typed (unknown type, a duplicate id,
    // on or downstream of a cycle).
    std::vector<std::optional<NodeTyping>> nodes;
    std::vector<size_t> firstInput;  // per node: where its inputs start in `links`
    std::vector<LinkTarget> links;   // per input of every node's definition; unresolved if not linked

    const NodeTyping* at(size_t node) const { return nodes[node] ? &*nodes[node] : nullptr; }
    const NodeTyping* find(const std::string& id) const;
    int indexOf(const std::string& id) const;  // -1 if no node has that id
    // The output that input `input` (indexed like the definition's inputs) of `node` links to.
    const LinkTarget& link(size_t node, size_t input) const { return links[firstInput[node] + input]; }
    size_t typedCount() const;
};

// Every problem in the graph: duplicate ids, unknown types, inputs, outputs and settings, dangling
// links, wrong value shapes, cycles, type mismatches, not exactly one output node. Never throws.
// If `typing` is given it is overwritten with what validation resolved (see GraphTyping).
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
