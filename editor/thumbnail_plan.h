// What the node thumbnails of a graph need the render worker to draw, and a key per thumbnail that
// changes exactly when its picture would. No GL and no ImGui: the editor and the benchmarks share it.
//
// Why the preview's program: on llvmpipe each new program costs 50-300 ms of compile and JIT
// (and another JIT per sample count), so a program per thumbnail made a topology edit cost
// seconds of thumbnails, and the next edit's preview waited behind them. The preview's program
// is generated with every thumbnail's node as a root (codegen's Options::roots): the worker has
// built it for the preview already, and draws the thumbnails with it as tiles of one atlas.
#pragma once

#include <string>
#include <vector>

#include "codegen/program.h"
#include "graph/graph.h"
#include "graph/node_registry.h"

namespace editor {

struct ThumbnailItem {
    std::string node;
    size_t program = 0;  // index into ThumbnailPlan::programs
    int root = 0;        // the renderer's previewRoot for it (Shared programs)
    std::string key;     // sources, values and scene as far as its picture depends on them
};

struct ThumbnailPlan {
    std::vector<codegen::Program> programs;
    std::vector<ThumbnailItem> items;  // in the order of `nodes` given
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

// The thumbnails of `nodes` (each shows its first output); nodes with no outputs or no definition
// get neither an item nor a failure. From `preview`, the preview's current program, when it was
// generated with thumbnailRoots (the nodes among its roots); else a program per node, the graph cut
// there (what a thumbnail of a graph with errors elsewhere needs), with shape-only sources.
ThumbnailPlan planThumbnails(const graph::Graph& graph, const graph::NodeRegistry& registry,
                             const std::vector<std::string>& nodes, const codegen::Program* preview);

// Per node of `graph`, a hash of what its value depends on: its type, mute, settings and constants
// and those of every node upstream of it (function inputs too), never positions or frames.
std::vector<unsigned long long> upstreamHashes(const graph::Graph& graph);

}  // namespace editor
