// Regeneration with shape-only sources, so that uniform edits keep the compiled program.
#include "editor/live_program.h"

#include <cstdio>

namespace editor {

std::string bindingsKey(const codegen::Program& program) {
    std::string key;
    char number[32];
    for (const codegen::UniformInfo& u : program.uniforms) {
        key += u.name;
        // Exact bits, so that any edit counts (a %g text could round two values together).
        for (float v : u.value) {
            std::snprintf(number, sizeof number, " %a", static_cast<double>(v));
            key += number;
        }
        key += '\n';
    }
    return key + samplersKey(program);
}

std::string samplersKey(const codegen::Program& program) {
    // Every field the renderer binds a texture by (a sampler's settings are not in the source).
    std::string key;
    for (const codegen::SamplerInfo& s : program.samplers)
        key += s.name + " " + s.resolvedFile + " " + s.colorspace + " " + s.minFilter + " " + s.magFilter + " " +
               s.wrapS + " " + s.wrapT + " " + s.anisotropy + " " + (s.environment ? "environment " : "") +
               std::to_string(s.unit) + '\n';
    return key;
}

LiveProgram::Change LiveProgram::update(const graph::Graph& graph, const graph::NodeRegistry& registry,
                                        const codegen::Options& options) {
    codegen::Options liveOptions = options;
    liveOptions.initializeUniforms = false;
    codegen::Result result = codegen::generate(graph, registry, liveOptions);
    const bool wasOk = m_ok;
    m_ok = result.ok();
    m_diagnostics = std::move(result.diagnostics);
    if (!m_ok) {
        m_generated = {};
        m_live = {};
        return wasOk ? Change::Shaders : Change::None;
    }
    const bool sameShape = wasOk && result.program.vertexSource == m_live.vertexSource &&
                           result.program.fragmentSource == m_live.fragmentSource;
    const bool sameBindings = sameShape && bindingsKey(result.program) == bindingsKey(m_live);
    m_live = std::move(result.program);
    if (sameBindings) return Change::None;
    codegen::Options standalone = options;
    standalone.initializeUniforms = true;
    standalone.roots.clear();  // what `shadegraph compile` prints: the preview's extra roots are the editor's
    m_generated = codegen::generate(graph, registry, standalone).program;
    return sameShape ? Change::Uniforms : Change::Shaders;
}

}  // namespace editor
