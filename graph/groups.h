// Node groups as node types: the definitions that instances and a group's boundary nodes take, a
// registry with a graph's groups over the built-in types, and a group's nodes as a graph of their own.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>

#include "graph/graph.h"
#include "graph/node_definition.h"
#include "graph/node_registry.h"

namespace graph {

// The type of `group`'s instances: the interface's inputs and outputs, no code of its own.
NodeDefinition instanceDefinition(const Group& group);

// The node types of a graph: an instance type per group over `base` (which must outlive it). A
// group named like a type of `base` is left out (validation reports it), so it never shadows one.
// A `base` that is itself some graph's registry (from an earlier revision, say) is looked through:
// the groups layer over what it was made over, never over stale instance types.
std::shared_ptr<const NodeRegistry> registryWithGroups(const Graph& graph, const NodeRegistry& base);

// `registry` without the group layers registryWithGroups() put over it.
const NodeRegistry& withoutGroups(const NodeRegistry& registry);

// The node types inside `group`: `graphTypes` (which must outlive it) plus the group's
// group_input (an output per interface input) and group_output (an input per interface output,
// the body's root as `output` is a graph's).
NodeRegistry bodyRegistry(const Group& group, const NodeRegistry& graphTypes);

// `group`'s nodes as a graph of their own: the graph's name, shading and folder (a library
// group's: its file's), no groups.
Graph groupBody(const Graph& graph, const Group& group);

// Where each group of `graph` is first reached from the graph's nodes: an instance path such as
// "skin" or "skin/inner" (instance ids, outer first), by which problems and generated lines inside
// it are named. A group that no instance reaches is named by its own name.
std::unordered_map<std::string, std::string> groupPaths(const Graph& graph);

// Its nodes' file settings made absolute: resolved beside its library file, or the graph's folder.
void makeFilesAbsolute(Group& group, const Graph& graph);

// Makes a library group the file's own (an edit in it, which the file then saves): no library,
// and its relative file settings (textures beside the library file) made absolute.
void makeGroupLocal(Group& group, const Graph& graph);

// The node an instance path names: "n" a node of the graph, "skin/n" node "n" inside the group
// that instance "skin" uses, "skin/inner/n" deeper. Null, with the reason in *problem, if there is
// none. A node inside a group is the group's: changing it changes every instance.
Node* findNodeAtPath(Graph& graph, const std::string& path, std::string* problem);

}  // namespace graph
