// The problems list: validation and generator diagnostics, glslang's errors in the generated
// shader, driver compile errors and the render error; clicking one asks for its node to be selected.
#pragma once

#include <string>
#include <vector>

#include "graph/diagnostic.h"
#include "render/program_cache.h"

namespace editor {

struct Problem {
    bool error = true;  // else a warning
    std::string text;   // as listed, e.g. `error: node "c" (custom): code line 3: ...`
    std::string node;   // "" when it is not about one node
};

// Everything the panel lists, in that order: `diagnostics` (validation, generator, glslang), the
// driver's compile errors, then the render error if there is one.
std::vector<Problem> collectProblems(const std::vector<graph::Diagnostic>& diagnostics,
                                     const std::vector<render::ShaderMessage>& compile, const std::string& renderError);

// Draws the list; returns the node id of a clicked entry ("" if none was clicked).
std::string drawProblems(const std::vector<Problem>& problems);

}  // namespace editor
