// Validation of a graph against the node catalogue, and the port types it infers on the way.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "graph/diagnostic.h"
#include "graph/graph.h"
#include "graph/node_registry.h"
#include "graph/string_table.h"

namespace graph {

// A run of port types inside a GraphTyping: a node's inputs or outputs.
class PortTypes {
public:
    PortTypes() = default;
    PortTypes(const ValueType* first, size_t count) : m_first(first), m_count(count) {}
    size_t size() const { return m_count; }
    ValueType operator[](size_t k) const { return m_first[k]; }
    const ValueType* begin() const { return m_first; }
    const ValueType* end() const { return m_first + m_count; }

private:
    const ValueType* m_first = nullptr;
    size_t m_count = 0;
};

// The resolved types of one node's ports, indexed like its definition's inputs and outputs: a view
// into the GraphTyping it came from, valid while that lives unchanged.
struct NodeTyping {
    PortTypes inputs;
    PortTypes outputs;
};

// A link resolved to indices; -1 where its node id or output name does not resolve.
struct LinkTarget {
    int node = -1;    // in graph.nodes: the first node with the link's id
    int output = -1;  // in that node's definition's outputs
    bool resolved() const { return node >= 0 && output >= 0; }
};

// What validation resolves about the nodes, indexed like graph.nodes, so that the code generator
// and the editor never look a node, a definition or a link up by name again. Per-port facts of all
// nodes share flat arrays (a 10,000-node graph would otherwise make some 20,000 small vectors).
struct GraphTyping {
    // The node types of a graph with groups (its instance types over the registry validated
    // against): `definitions` point into it. Null for a graph without groups.
    std::shared_ptr<const NodeRegistry> types;
    StringTable ids;                                 // the distinct node ids, numbered in file order
    std::vector<size_t> firstWithId;                 // per id (by number): the first node with it
    std::vector<const NodeDefinition*> definitions;  // NodeRegistry::resolve() of each node; nullptr if unknown
    // Per node: its port types are known. Not for an unknown type, a duplicate id, or a node on or
    // downstream of a cycle.
    std::vector<bool> typed;
    std::vector<size_t> firstInput;      // per node: where its inputs start in `links` and `inputTypes`
    std::vector<size_t> firstOutput;     // per node: where its outputs start in `outputTypes`
    std::vector<LinkTarget> links;       // per input of every node's definition; unresolved if not linked
    std::vector<ValueType> inputTypes;   // per input of every node's definition, for typed nodes
    std::vector<ValueType> outputTypes;  // per output of every node's definition, for typed nodes

    std::optional<NodeTyping> at(size_t node) const;  // nothing if the node is not typed
    std::optional<NodeTyping> find(const std::string& id) const;
    int indexOf(const std::string& id) const;  // -1 if no node has that id
    // The output that input `input` (indexed like the definition's inputs) of `node` links to.
    const LinkTarget& link(size_t node, size_t input) const { return links[firstInput[node] + input]; }
    ValueType inputType(size_t node, size_t input) const { return inputTypes[firstInput[node] + input]; }
    ValueType outputType(size_t node, size_t output) const { return outputTypes[firstOutput[node] + output]; }
    size_t typedCount() const;
};

// What output `output` of typed node `node` passes on while the node is muted (DESIGN.md, "mute"):
// its first input of the output's type, a linked one first, never a function input; -1 if none
// (the output is a zero of its type).
int mutedInput(const GraphTyping& typing, size_t node, size_t output);

// Every problem in the graph: duplicate ids, unknown types, inputs, outputs and settings, dangling
// links, wrong value shapes, cycles, type mismatches, not exactly one output node; and of groups:
// a group named like a built-in type, a group that uses itself, and every problem of each
// group's nodes (as a graph of their own, ending in one group_output), named through instances
// ("skin/n"). Never throws.
// If `typing` is given it is overwritten with what validation resolved (see GraphTyping).
// With `checkFiles`, file settings (textures) and a preview mesh file must name files that exist,
// relative to graph.baseDir.
std::vector<Diagnostic> validateGraph(const Graph& graph, const NodeRegistry& registry,
                                      GraphTyping* typing = nullptr, bool checkFiles = true);

// The type of an input or output port of `node` given the types of its generic inputs.
// Used by the editor to colour pins; validateGraph() is the complete check.
ValueType resolveSettingType(const Node& node, const NodeDefinition& def, const PortType& type);

// A file named in the graph, resolved against the graph's folder.
std::filesystem::path resolvePath(const Graph& graph, const std::string& file);

// The graph's preview as the renderer takes it: a mesh file's path resolved against the graph's
// folder (the renderer knows no graph), a built-in mesh as it is.
Preview scenePreview(const Graph& graph);

// The nodes that read the mesh's texture coordinate (s, t) (an input left to its @texcoord
// default, an expression or a function input's samples over it): what a mesh without texture
// coordinates spoils. Ids of the graph's nodes, then "group/id" for its groups' nodes.
std::vector<std::string> nodesReadingTexcoord(const Graph& graph, const NodeRegistry& registry);

// For graphs from elsewhere (render --confine): every file a node or the preview's mesh names must resolve, symbolic
// links followed, to somewhere under the graph's folder; each one that does not is an error
// naming the node, the setting and the path as written.
std::vector<Diagnostic> checkConfinement(const Graph& graph, const NodeRegistry& registry);

// How a file the user picked is written into the graph: relative to the graph's folder when it
// lies under it (the file and its textures move together), else absolute; '/'-separated.
std::string storedPath(const Graph& graph, const std::filesystem::path& file);

// The value an absent setting takes.
std::string settingValue(const Node& node, const SettingDef& def);

}  // namespace graph
