// Test helpers over codegen's glslang check: the log as one string, "" when glslang accepts.
#pragma once

#include <string>

#include "codegen/glsl_check.h"
#include "codegen/program.h"

namespace testing_support {

// "" if glslang accepts and links both stages of `program`, else every error.
inline std::string glslangErrors(const codegen::Program& program) {
    std::string out;
    for (const auto& d : codegen::checkWithGlslang(program, graph::Graph{})) out += d.message + "\n";
    return out;
}

inline std::string glslangStageErrors(const std::string& source, codegen::Stage stage) {
    return codegen::glslangLog(source, stage);
}

}  // namespace testing_support
