// What the code generator produces for a renderer: both shader stages, the uniform and sampler
// tables that let a renderer or the editor set values without recompiling, and a source map.
#pragma once

#include <array>
#include <string>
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
    int unit = 0;            // texture unit, in order of appearance
};

// Which node produced each line of a generated stage (1-based lines; "" where no node did).
struct SourceMap {
    std::vector<std::string> vertexLines;
    std::vector<std::string> fragmentLines;
    const std::string& nodeAt(Stage stage, int line) const;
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
};

}  // namespace codegen
