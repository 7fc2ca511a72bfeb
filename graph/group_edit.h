// Making and dissolving groups, as single undo steps: Ctrl+G groups a selection (the links that
// cross its boundary become the interface), Alt+G ungroups an instance (its group's nodes back in
// its place, linked as the instance was).
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "graph/commands.h"
#include "graph/graph.h"
#include "graph/node_registry.h"

namespace graph {

// Groups nodes `ids` into a new group (named "group", "group_2", ...: *groupName) and puts an
// instance of it (*instanceId) where they were. A link into the selection becomes an interface
// input (one per source output, named after the first input it feeds), a link out of it an
// interface output (one per node output read outside, named after that output); the types are
// the ones validation infers. The nodes upstream of a selected function input (bump's height)
// join the selection, since only inside the group are they evaluated at the offset coordinates the
// function input samples; *grouped gets every node grouped. Null, with the reason in *error, if
// the selection is empty, holds the output node, or names a node the graph lacks.
CommandPtr groupNodes(const Graph& graph, const NodeRegistry& registry, const std::vector<std::string>& ids,
                      std::string* groupName, std::string* instanceId, std::string* error,
                      std::vector<std::string>* grouped = nullptr);

// Replaces instance `id` by its group's nodes (ids kept where free, else made unique), each link
// through the boundary reconnected: what fed the instance's input feeds the inner nodes that read
// it (a constant or default becomes their constant), what read its output reads what fed the
// group_output. A group no instance uses any more is removed. Null with *error if `id` is not an
// instance. *added gets the ids of the nodes put in the graph.
CommandPtr ungroupNode(const Graph& graph, const std::string& id, std::vector<std::string>* added, std::string* error);

// `edit` (groupNodes or ungroupNode, say) made inside group `group`: it is given the group's nodes
// as a graph of their own that has the graph's groups, and what it does to those nodes and groups
// becomes one command on `graph` (the group made the file's own if it was a library's). Null, with
// the edit's *error, when the edit gives none or the group is missing.
CommandPtr withinGroup(const Graph& graph, const std::string& group, const std::function<CommandPtr(const Graph& body)>& edit,
                       std::string* error);

// The graph with the instances along `path` dissolved in turn (path[0] a node of the graph,
// path[k] a node of path[k-1]'s group): the same material, with the innermost group's nodes as
// nodes of the graph (how the editor shows their thumbnails while inside that group). *inner gets
// each of those nodes' ids (the boundary's aside) -> its id in the result. Null, with *error, if an
// instance on the path is missing or muted (a muted instance passes an input on instead).
std::optional<Graph> dissolvedAlong(const Graph& graph, const std::vector<std::string>& path,
                                    std::map<std::string, std::string>* inner, std::string* error);

// A group's interface replaced: `inputs` and `outputs` in their new order, `inputFrom[k]` and
// `outputFrom[k]` the name port k had before ("" for a new port). Everything that named a port
// follows: the group's group_input links and group_output inputs, every instance's inputs and the
// links that read its outputs; what named a removed port is dropped (an input takes its default),
// and an instance's constant of the wrong shape for a port's new type too. Null with *error if
// the group is missing or two ports of a side share a name.
CommandPtr editGroupInterface(const Graph& graph, const std::string& group, std::vector<GroupPort> inputs,
                              std::vector<GroupPort> outputs, const std::vector<std::string>& inputFrom,
                              const std::vector<std::string>& outputFrom, std::string* error);

}  // namespace graph
