// The compiled form of the graph as it is edited: regenerated on every change, but shaped so that
// a parameter edit changes only uniform values and never the GL program.
#pragma once

#include <string>
#include <vector>

#include "codegen/codegen.h"
#include "graph/graph.h"
#include "graph/node_registry.h"

namespace editor {

// Generated shaders declare each uniform with its value as initializer, so editing a value would
// change the source and, through ProgramCache (keyed by source), recompile. The live program
// drops the initializers (the renderer sets every uniform before each draw anyway): its sources
// then depend only on the graph's shape.
class LiveProgram {
public:
    enum class Change { None, Uniforms, Shaders };

    // Regenerates from `graph` and says what changed since the last update.
    Change update(const graph::Graph& graph, const graph::NodeRegistry& registry, const codegen::Options& options = {});

    // What the renderer draws: stable sources, current uniform values. Meaningful when ok().
    const codegen::Program& program() const { return m_live; }
    // The generator's own output (initializers included): what the GLSL panel shows and exports.
    const codegen::Program& generated() const { return m_generated; }
    bool ok() const { return m_ok; }
    const std::vector<graph::Diagnostic>& diagnostics() const { return m_diagnostics; }

private:
    codegen::Program m_generated;
    codegen::Program m_live;
    std::vector<graph::Diagnostic> m_diagnostics;
    bool m_ok = false;
};

// `source` with every "uniform T name = value;" declaration cut to "uniform T name;", line for
// line (the source map stays valid).
std::string withoutUniformInitializers(const std::string& source);

}  // namespace editor
