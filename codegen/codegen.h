// Graph -> GLSL: the nodes that reach the root in dependency order, each node's GLSL emitted once,
// a variable per output, uniforms for unconnected inputs, and a source map back to node ids.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "codegen/program.h"
#include "graph/diagnostic.h"
#include "graph/graph.h"
#include "graph/node_registry.h"

namespace codegen {

struct Options {
    // Compile the graph cut at this node output (per-node previews): its value becomes the colour.
    // Unset: the graph's output node is the root.
    std::optional<graph::Link> root;
    // One program that can show any of these node outputs or the graph's own output (the editor's
    // preview and thumbnails: one compile for all, instead of one per node): `uniform int
    // sg_preview_root` picks which, by index here, and a negative value (the default) shows the
    // graph's output node. Each root is computed as `root` would show it. Non-empty, it takes the
    // place of root.
    std::vector<graph::Link> roots;
    // Uniforms declared with their values as initializers, so the shader stands alone (what
    // `shadegraph compile` prints). Off, a value edit leaves the source byte-identical, so a
    // program cache keyed by source never recompiles for it: the renderer sets the values.
    bool initializeUniforms = true;
    // For `shadegraph bake`: the vertex stage spreads the mesh's texture coordinates over the
    // image (stages/bake.vert), and the graph is evaluated per fragment whatever its shading.
    bool bake = false;
    // For the live evaluator (codegen/pass_plan.h): one node's full-screen pass. The shading
    // context comes from the G-buffer's textures at the pixel (shaders/lib/pass/), the texture
    // coordinate from `sg_pass_texcoord`, and the vertex stage covers the viewport.
    bool pass = false;
    // A function input's arguments given as GLSL, one per sample, instead of its subgraph's
    // function ("node.input" -> expressions): the evaluator has drawn each sample's value already.
    // "{{own}}" in them stands for the input's own value (its uniform) where it is not linked.
    std::map<std::string, std::vector<std::string>> sampleArguments;
};

struct Result {
    Program program;
    std::vector<graph::Diagnostic> diagnostics;
    bool ok() const { return !graph::hasErrors(diagnostics); }
};

// Textures one program may sample: llvmpipe's GL_MAX_TEXTURE_IMAGE_UNITS, and what desktop drivers
// commonly have (GL 3.3 promises 16; the renderer checks the real limit at draw time too).
constexpr size_t kMaxTextureUnits = 32;

// Deterministic: the same graph gives byte-identical sources.
Result generate(const graph::Graph& graph, const graph::NodeRegistry& registry, const Options& options = {});

// A GLSL float literal for x ("1.0", "0.25", "1e+20").
std::string glslFloat(double x);

}  // namespace codegen
