// Regeneration with shape-only sources, so that uniform edits keep the compiled program.
#include "editor/live_program.h"

namespace editor {

std::string withoutUniformInitializers(const std::string& source) {
    std::string out;
    out.reserve(source.size());
    size_t start = 0;
    while (start < source.size()) {
        size_t end = source.find('\n', start);
        if (end == std::string::npos) end = source.size();
        const std::string_view line(source.data() + start, end - start);
        const size_t equals = line.find(" = ");
        if (line.rfind("uniform ", 0) == 0 && equals != std::string_view::npos && line.back() == ';') {
            out.append(line.substr(0, equals));
            out += ';';
        } else {
            out.append(line);
        }
        if (end < source.size()) out += '\n';
        start = end + 1;
    }
    return out;
}

LiveProgram::Change LiveProgram::update(const graph::Graph& graph, const graph::NodeRegistry& registry,
                                        const codegen::Options& options) {
    codegen::Result result = codegen::generate(graph, registry, options);
    const bool wasOk = m_ok;
    m_ok = result.ok();
    m_diagnostics = std::move(result.diagnostics);
    if (!m_ok) {
        m_generated = {};
        m_live = {};
        return wasOk ? Change::Shaders : Change::None;
    }
    codegen::Program live = result.program;
    live.vertexSource = withoutUniformInitializers(live.vertexSource);
    live.fragmentSource = withoutUniformInitializers(live.fragmentSource);
    const bool sameShape = wasOk && live.vertexSource == m_live.vertexSource &&
                           live.fragmentSource == m_live.fragmentSource;
    const bool sameValues = sameShape && result.program.vertexSource == m_generated.vertexSource &&
                            result.program.fragmentSource == m_generated.fragmentSource;
    m_generated = std::move(result.program);
    m_live = std::move(live);
    if (sameValues) return Change::None;
    return sameShape ? Change::Uniforms : Change::Shaders;
}

}  // namespace editor
