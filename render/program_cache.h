// Compiled and linked GL programs for codegen Programs, with driver errors mapped back to graph nodes.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <epoxy/gl.h>

#include "codegen/program.h"

namespace render {

// One line of a driver's compile log, located in the generated source and, through the
// SourceMap, in the graph.
struct ShaderMessage {
    codegen::Stage stage = codegen::Stage::Fragment;
    int line = 0;      // 1-based line of the stage's source; 0 when the driver named none
    std::string node;  // node id whose code is on that line; "" when none is
    std::string text;  // the driver's line, e.g. "0:12(5): error: `foo' undeclared"
    bool error = true; // false for warnings

    // `node "shade": 0:12(5): error: ...`, or `fragment shader: ...` when no node is known.
    std::string message() const;
};

// Why a program could not be built: every message of both stages (and the linker's), and the
// complete info logs as the driver wrote them.
struct ProgramError {
    std::vector<ShaderMessage> messages;
    std::string log;
    // The error messages one per line, then the full log: what a command line prints.
    std::string summary() const;
};

// Parses a driver info log (Mesa's "0:LINE(COL): error: ..." and NVIDIA's "0(LINE) : error ...")
// into messages, mapping lines to nodes with `map`.
std::vector<ShaderMessage> parseInfoLog(const std::string& log, codegen::Stage stage, const codegen::SourceMap& map);

// Programs cached by (vertex source, fragment source), failures included, so that changing a
// uniform value never recompiles and a broken graph is not recompiled every frame. Needs a
// current GL context for its whole life.
class ProgramCache {
public:
    ProgramCache() = default;
    ~ProgramCache();
    ProgramCache(const ProgramCache&) = delete;
    ProgramCache& operator=(const ProgramCache&) = delete;

    // The GL program of `program`, or 0 with *error filled in.
    GLuint get(const codegen::Program& program, ProgramError* error = nullptr);

    std::size_t size() const { return m_programs.size(); }
    // get() has built (or failed to build) this program already: it would cost a lookup, not a compile.
    bool contains(const codegen::Program& program) const {
        return m_programs.count(std::tie(program.vertexSource, program.fragmentSource)) > 0;
    }
    void clear();

private:
    struct Entry {
        GLuint id = 0;
        ProgramError error;
    };
    // Keyed (vertex, fragment); std::less<> finds a std::tie of a program's sources, so a lookup
    // (an evaluator draw makes one or two per pass) copies neither.
    std::map<std::tuple<std::string, std::string>, Entry, std::less<>> m_programs;
};

// Makes `glProgram` current and sets every uniform of program.uniforms by name (ones the driver
// optimised out are skipped) and every sampler of program.samplers to its texture unit.
void setUniforms(GLuint glProgram, const codegen::Program& program);

// One plain uniform (packedOffset < 0), for a live edit; `glProgram` must be current.
void setUniform(GLuint glProgram, const codegen::UniformInfo& uniform);

}  // namespace render
