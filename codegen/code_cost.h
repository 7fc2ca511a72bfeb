// What a custom node's GLSL may cost the driver: its arrays, measured on glslang's AST. Mesa's
// compile grows with array sizes (a used `float big[65536]` took a minute and 2 GB on llvmpipe,
// `float big[100000000]` exhausts the machine), so larger arrays are refused before any driver
// sees them, with an error on the node.
#pragma once

#include <string>
#include <vector>

#include "graph/diagnostic.h"

namespace codegen {

// Scalar values (a vec3 counts 3) that the arrays of one custom node may hold in all.
constexpr long long kMaxCustomArrayValues = 4096;

// Errors for `code` (a custom node's GLSL, as the generator emits it) of node `nodeId` of `type`:
// each array, or the node's arrays together, over kMaxCustomArrayValues; line numbers are the
// code's own. Code that glslang cannot parse on its own gives none (the whole program's check
// reports it). Verdicts are cached by code; safe to call from any thread.
std::vector<graph::Diagnostic> checkCustomCodeCost(const std::string& nodeId, const std::string& type,
                                                   const std::string& code);

}  // namespace codegen
