// The compiled form of the graph as it is edited: regenerated on every change, but shaped so that
// a parameter edit changes only uniform values and never the GL program.
#pragma once

#include <string>
#include <vector>

#include "codegen/codegen.h"
#include "graph/graph.h"
#include "graph/node_registry.h"

namespace editor {

// The live sources are generated without uniform initializers (codegen's initializeUniforms =
// false; the renderer sets every uniform before each draw), so they depend only on the graph's
// shape, and ProgramCache, keyed by source, keeps the compiled program across value edits.
class LiveProgram {
public:
    enum class Change { None, Uniforms, Shaders };

    // Regenerates from `graph` and says what changed since the last update: the sources
    // (Shaders), or only what they are drawn with, uniform values and textures (Uniforms).
    Change update(const graph::Graph& graph, const graph::NodeRegistry& registry, const codegen::Options& options = {});

    // What the renderer draws: shape-only sources, current uniform values. Meaningful when ok().
    const codegen::Program& program() const { return m_live; }
    // The same graph with the values as initializers, a shader that stands alone: what the GLSL
    // panel shows and exports (without Options::roots). Regenerated only when program() changed.
    const codegen::Program& generated() const { return m_generated; }
    bool ok() const { return m_ok; }
    const std::vector<graph::Diagnostic>& diagnostics() const { return m_diagnostics; }

private:
    codegen::Program m_generated;
    codegen::Program m_live;
    std::vector<graph::Diagnostic> m_diagnostics;
    bool m_ok = false;
};

// What a program is drawn with besides its sources, as text: uniform values, and each sampler's
// file and filtering. Two programs with equal sources and equal keys draw the same picture.
std::string bindingsKey(const codegen::Program& program);
// Its samplers' part: each texture's file and the settings it is sampled with (llvmpipe builds a
// variant of a program for each new combination the first time it draws with it).
std::string samplersKey(const codegen::Program& program);

}  // namespace editor
