// Validates GLSL with glslang, the Khronos reference compiler, in-process (desktop GLSL rules).
#pragma once

#include <string>

#include "codegen/program.h"

namespace testing_support {

// "" if glslang accepts and links both stages of `program`, else its info log.
std::string glslangErrors(const codegen::Program& program);

// "" if glslang accepts one stage on its own, else its info log.
std::string glslangStageErrors(const std::string& source, codegen::Stage stage);

}  // namespace testing_support
