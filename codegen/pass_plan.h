// The live evaluator's schedule (DESIGN.md, "Live preview"): a graph as full-screen passes, one
// per node output, each a program generated from the node's own definition with its linked inputs
// read from the textures earlier passes wrote. A program depends on the node's kind (type, input
// types, which inputs are linked, settings that change code), not on the graph, so a
// renderer keyed by source (render/program_cache.h) builds it once for every graph. A pass also has a
// generic program whose kind does not include which inputs are linked: every input reads slot k or
// the node's own value, as uniform bits say, so linking into a node can draw at once with a program
// built before (one per type, warmed at start-up), if slower, while its own kind is built.
#pragma once

#include <string>
#include <vector>

#include "codegen/program.h"
#include "graph/diagnostic.h"
#include "graph/graph.h"
#include "graph/node_registry.h"

namespace codegen {

// Textures a pass may read for its node's linked inputs (sg_pass_in0..15 in shaders/lib/pass/).
// A node with more inputs than this (counting each sample of a function input) has no generic
// program.
constexpr size_t kPassInputSlots = 16;
// Past this many passes a graph is left to its compiled program: nested function inputs multiply
// the passes (each sample runs its subgraph again), and planning costs some 30-50 us a pass
// (two programs each, its own and the generic one).
constexpr size_t kMaxPasses = 2048;

// One full-screen pass: `program` draws one value (a node's output, or a texture coordinate a
// function input samples at) into the texture of value `target`. Values are RGBA float textures
// holding a float in .x, a vec2 in .xy, a vec3 in .xyz.
struct Pass {
    Program program;          // generated with Options::pass; its uniforms hold the node's values
    // The same pass with every input read through a choice (a slot or the node's own value, as
    // the uniform bits sg_pass_linked_inputs, sg_pass_scalar_inputs and sg_pass_constant_inputs
    // say): one program for any links and constants into the node, drawn while `program` is not
    // built. Empty for a node that has none (one with more inputs than slots), and for a muted
    // node's pass, whose `program` is one choice of the value it passes on: a program per value
    // type and context default, whatever the node.
    Program generic;
    // The value bound to sg_pass_in<k>; -1 where input k is not linked and the node's own value
    // (a uniform, or a context value such as the texture coordinate) is read instead. For a node
    // with a generic program, slot k is input k, then each function input's samples have a slot
    // each, linked or not.
    std::vector<int> inputs;
    unsigned scalarInputs = 0;  // bit k: sg_pass_in<k> holds a float, broadcast when read as a vector
    // Bit k: unlinked input k has a context default (the normal, say) and a constant typed into
    // it, which its choice reads instead (sg_pass_constant_inputs).
    unsigned constantInputs = 0;
    int texcoord = -1;        // the value bound to sg_pass_texcoord; -1 for the G-buffer's own
    int target = -1;
    std::string node;         // the node (id in the graph with its groups dissolved) it draws
    std::string output;       // its output, or "" for the output node's colour and alpha
    graph::ValueType type = graph::ValueType::Vec4;  // of the value it writes
};

// A node's first output at the main texture coordinate: what its thumbnail shows.
struct ShownValue {
    std::string node;
    int value = -1;
    graph::ValueType type = graph::ValueType::Vec3;
};

struct PassPlan {
    std::vector<Pass> passes;   // in dependency order
    int valueCount = 0;
    int result = -1;            // the value holding the output node's vec4(colour, alpha)
    size_t resultPasses = 0;    // passes[0, resultPasses) are what `result` needs; the rest only show nodes
    // Per value: the last pass reading it, after which its texture is free (a value no pass reads
    // is free after the pass that writes it).
    std::vector<int> lastRead;
    std::vector<ShownValue> shown;  // of the nodes planPasses() was asked to show, those that have one
};

struct PassPlanResult {
    PassPlan plan;
    std::vector<graph::Diagnostic> diagnostics;  // the graph's own errors (as validateGraph gives them)
    // Why the graph cannot be evaluated by passes and needs its compiled program (per-vertex
    // shading, a node with more linked inputs than kPassInputSlots, more
    // than kMaxPasses passes); "" if it can.
    std::string fallback;
    bool ok() const { return !graph::hasErrors(diagnostics) && fallback.empty(); }
};

// The passes that evaluate `graph` (its groups dissolved into their nodes) at the main texture
// coordinate; a function input's subgraph is evaluated again per sample, with the texture
// coordinate that sample names. Each node output is drawn once per texture coordinate. The first
// output of each of `shownNodes` (ids of the graph's own nodes; group instances are not shown, as
// their ids may go to their inner nodes) is evaluated too, whether or not it feeds the output, for
// its thumbnail.
PassPlanResult planPasses(const graph::Graph& graph, const graph::NodeRegistry& registry,
                          const std::vector<std::string>& shownNodes = {});

}  // namespace codegen
