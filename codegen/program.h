// What the code generator produces for a renderer: both shader stages, the uniform and sampler
// tables that let a renderer or the editor set values without recompiling, and a source map.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "graph/value_type.h"

namespace codegen {

enum class Stage { Vertex, Fragment };

// An unconnected numeric input, declared as a uniform (with its value as initializer).
struct UniformInfo {
    std::string name;  // GLSL name, e.g. "u_shade_kd"
    graph::ValueType type = graph::ValueType::Float;
    std::array<float, 4> value{};  // the first componentCount(type) are used
    std::string node;              // node id
    std::string input;             // input name
    // In a graph with very many uniforms the values live in one vec4 array (Program::packedArray):
    // the float index of this one's first component there, or -1 for a plain uniform.
    int packedOffset = -1;
};

// A texture a node samples: a sampler2D uniform plus what the renderer needs to set it up.
struct SamplerInfo {
    std::string name;        // GLSL name, e.g. "u_tex_tex"
    std::string node;        // node id
    std::string file;        // as written in the graph (relative to the graph's folder)
    std::string resolvedFile;  // made absolute against the graph's folder
    std::string minFilter = "linear_mipmap_linear";
    std::string magFilter = "linear";
    std::string wrapS = "repeat";
    std::string wrapT = "repeat";
    std::string colorspace = "srgb";
    std::string anisotropy = "1";  // the maximum anisotropy setting: 1, 2, 4, 8 or 16
    int unit = 0;            // texture unit, in order of appearance
    // A sampler named kEnvironmentSampler is the preview's environment map (graph::Environment),
    // which the renderer binds; it has no file.
    bool environment = false;
};
constexpr const char* kEnvironmentSampler = "environment_map";

// The samplers' nodes as a message lists them: "a", "b", "c".
inline std::string quotedSamplerNodes(const std::vector<SamplerInfo>& samplers) {
    std::string nodes;
    for (const SamplerInfo& s : samplers) nodes += (nodes.empty() ? "\"" : ", \"") + s.node + "\"";
    return nodes;
}

// Which node produced each line of a generated stage. A line holds an index into `nodes` (or
// kNoNode), not a copy of the id: a 10,000-node graph has some 30,000 lines.
struct SourceMap {
    static constexpr int kNoNode = -1;
    std::vector<std::string> nodes;  // the node ids that lines point at, each once
    std::vector<int> vertexLines;    // per line of the vertex source, from line 1
    std::vector<int> fragmentLines;

    // The id of the node that produced 1-based `line`; "" where no node did.
    const std::string& nodeAt(Stage stage, int line) const;
    // The first 1-based line that `node` produced (where its definition's code starts); 0 if none.
    int firstLineOf(Stage stage, const std::string& node) const;
    // Says that `node` produced `line` (for maps made by hand, e.g. in tests); lines between stay kNoNode.
    void setLine(Stage stage, int line, const std::string& node);
};

struct Program {
    int glslVersion = 330;
    Stage graphStage = Stage::Fragment;  // the stage that evaluates the graph ("shading")
    std::string vertexSource;
    std::string fragmentSource;
    std::vector<UniformInfo> uniforms;
    std::string packedArray;  // "" or the vec4 array holding every uniform (see UniformInfo::packedOffset)
    int packedSlots = 0;      // its length in vec4s
    std::vector<SamplerInfo> samplers;
    SourceMap sourceMap;
    // Generated with Options::roots: their node ids, in order (sg_preview_root's value is an index
    // here, the renderer sets it); empty otherwise.
    std::vector<std::string> previewRoots;
};

// Whether the program reads the time uniform (a `time` node, or custom code that names u_time):
// its picture changes as time goes on, so the editor animates it.
bool usesTime(const Program& program);
// Whether GLSL `source` (a program's, a node's, custom code) names u_time anywhere but in its
// declaration (shaders/lib/scene.glsl declares it in every program).
bool readsTime(std::string_view source);

}  // namespace codegen
