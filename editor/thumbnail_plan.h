// What the node thumbnails of a graph need the render worker to draw, and a key per thumbnail that
// changes exactly when its picture would. No GL and no ImGui: the editor and the benchmarks share it.
//
// The thumbnails are drawn with the preview's program, generated with every node as a root
// (codegen's Options::roots): the worker has built it for the preview already, and draws them as
// tiles of one atlas, where a program per thumbnail would cost each a compile and an llvmpipe JIT.
// A graph with an error somewhere, or a large one (kMaxThumbnailRoots), has a program per node.
#pragma once

#include <string>
#include <vector>

#include "codegen/program.h"
#include "graph/graph.h"
#include "graph/node_registry.h"

namespace editor {

struct ThumbnailItem {
    std::string node;
    std::string key;     // what its picture depends on (upstreamHashes, scene), whichever program draws it
    size_t program = 0;  // index into ThumbnailPlan::programs
    int root = 0;        // the renderer's previewRoot for it (a shared program)
};

struct ThumbnailPlan {
    std::vector<codegen::Program> programs;
    std::vector<ThumbnailItem> items;  // to draw, in the order given
    std::vector<std::string> failed;   // nodes whose part of the graph does not generate
    bool shared = false;               // the preview's program, for all items
};

// The nodes a preview program generated with them as roots gives thumbnails for: every node with
// an output, in the graph's order, each showing its first output; none past kMaxThumbnailRoots.
std::vector<graph::Link> thumbnailRoots(const graph::Graph& graph, const graph::NodeRegistry& registry);

// Past this many nodes the preview's program would compute every node of a large graph, most of
// which may feed nothing (a 10,000-node program takes llvmpipe minutes): such a graph's preview
// is its output's program alone, and its thumbnails (of the nodes on screen) a program each.
constexpr size_t kMaxThumbnailRoots = 256;

// The thumbnails of `nodes` that exist and have an output, with their keys: cheap (no codegen),
// so that only those whose key changed are planned. The keys of nodes that read `time` (theirs or
// upstream) hold `time`, the seconds they are drawn at.
std::vector<ThumbnailItem> thumbnailKeys(const graph::Graph& graph, const graph::NodeRegistry& registry,
                                         const std::vector<std::string>& nodes, double time = 0.0);

// Programs for `items`: the preview's current program when it was generated with thumbnailRoots,
// else the graph cut at each node (its first output), with shape-only sources.
ThumbnailPlan planThumbnails(const graph::Graph& graph, const graph::NodeRegistry& registry,
                             std::vector<ThumbnailItem> items, const codegen::Program* preview);

// Per node of `graph`, a hash of what its value depends on: its type, mute, settings and constants
// and those of every node upstream of it (function inputs too), never positions or frames. With
// `registry`, a node that reads time (a `time` node, custom code naming u_time, an instance of a
// group holding either) hashes `time` too, and so every node downstream of it.
std::vector<unsigned long long> upstreamHashes(const graph::Graph& graph, const graph::NodeRegistry* registry = nullptr,
                                               double time = 0.0);

}  // namespace editor
