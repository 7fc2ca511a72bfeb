// The problems list: validation and generator diagnostics and driver compile errors; clicking one
// asks for its node to be selected.
#pragma once

#include <string>
#include <vector>

#include "graph/diagnostic.h"
#include "render/program_cache.h"

namespace editor {

// Draws the list; returns the node id of a clicked entry ("" if none was clicked).
std::string drawProblems(const std::vector<graph::Diagnostic>& diagnostics, const std::vector<render::ShaderMessage>& compile,
                         const std::string& renderError);

}  // namespace editor
