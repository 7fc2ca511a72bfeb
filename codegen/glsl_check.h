// Checks generated shaders with glslang (the Khronos reference compiler, in-process) and reports
// its errors on the nodes they come from, with the line inside a custom node's own code.
#pragma once

#include <string>
#include <vector>

#include "codegen/program.h"
#include "graph/diagnostic.h"
#include "graph/graph.h"

namespace codegen {

// "" if glslang accepts the source as the stage on its own, else its info log.
std::string glslangLog(const std::string& source, Stage stage);

// Both stages parsed and linked by glslang; each error becomes a diagnostic on its node.
std::vector<graph::Diagnostic> checkWithGlslang(const Program& program, const graph::Graph& graph);

}  // namespace codegen
