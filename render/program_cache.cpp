// Shader compilation, linking, info-log parsing and uniform upload.
#include "render/program_cache.h"

#include <algorithm>
#include <cassert>
#include <regex>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

namespace render {

namespace {

const char* stageName(codegen::Stage stage) {
    return stage == codegen::Stage::Vertex ? "vertex shader" : "fragment shader";
}

std::string shaderLog(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

std::string programLog(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

// Compiles one stage; returns 0 on failure and appends its log and messages to *error.
GLuint compile(GLenum type, codegen::Stage stage, const std::string& source, const codegen::SourceMap& map,
               ProgramError& error) {
    GLuint shader = glCreateShader(type);
    const char* text = source.c_str();
    const auto length = static_cast<GLint>(source.size());
    glShaderSource(shader, 1, &text, &length);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return shader;
    const std::string log = shaderLog(shader);
    error.log += std::string(stageName(stage)) + " compile log:\n" + log;
    if (!log.empty() && log.back() != '\n') error.log += '\n';
    std::vector<ShaderMessage> messages = parseInfoLog(log, stage, map);
    if (messages.empty()) {
        // A driver whose log we cannot parse still gets its failure reported.
        ShaderMessage m;
        m.stage = stage;
        m.text = log.empty() ? "compilation failed with an empty log" : log;
        messages.push_back(std::move(m));
    }
    error.messages.insert(error.messages.end(), messages.begin(), messages.end());
    glDeleteShader(shader);
    return 0;
}

}  // namespace

std::string ShaderMessage::message() const {
    if (!node.empty()) return "node \"" + node + "\": " + text;
    return std::string(stageName(stage)) + ": " + text;
}

std::string ProgramError::summary() const {
    std::string out;
    for (const ShaderMessage& m : messages) {
        if (m.error) out += m.message() + "\n";
    }
    return out + log;
}

std::vector<ShaderMessage> parseInfoLog(const std::string& log, codegen::Stage stage, const codegen::SourceMap& map) {
    // Mesa: "0:12(5): error: ..."; NVIDIA: "0(12) : error C1008: ...".
    static const std::regex mesa(R"(^\s*\d+:(\d+)\(\d+\):\s*(error|warning)\b.*)");
    static const std::regex nvidia(R"(^\s*\d+\((\d+)\)\s*:\s*(error|warning)\b.*)");
    std::vector<ShaderMessage> messages;
    std::istringstream lines(log);
    std::string line;
    while (std::getline(lines, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::smatch match;
        if (!std::regex_match(line, match, mesa) && !std::regex_match(line, match, nvidia)) continue;
        ShaderMessage m;
        m.stage = stage;
        m.line = std::stoi(match[1].str());
        m.node = map.nodeAt(stage, m.line);
        m.text = line;
        m.error = match[2].str() == "error";
        messages.push_back(std::move(m));
    }
    return messages;
}

ProgramCache::~ProgramCache() { clear(); }

GLuint ProgramCache::get(const codegen::Program& program, ProgramError* error) {
    auto found = m_programs.find(std::tie(program.vertexSource, program.fragmentSource));
    if (found == m_programs.end()) {
        Entry entry;
        GLuint vertex = compile(GL_VERTEX_SHADER, codegen::Stage::Vertex, program.vertexSource, program.sourceMap,
                                entry.error);
        GLuint fragment = compile(GL_FRAGMENT_SHADER, codegen::Stage::Fragment, program.fragmentSource,
                                  program.sourceMap, entry.error);
        if (vertex && fragment) {
            GLuint id = glCreateProgram();
            glAttachShader(id, vertex);
            glAttachShader(id, fragment);
            glLinkProgram(id);
            GLint ok = GL_FALSE;
            glGetProgramiv(id, GL_LINK_STATUS, &ok);
            if (ok == GL_TRUE) {
                glDetachShader(id, vertex);
                glDetachShader(id, fragment);
                entry.id = id;
            } else {
                const std::string log = programLog(id);
                entry.error.log += "link log:\n" + log;
                ShaderMessage m;
                m.text = "link failed: " + (log.empty() ? std::string("empty log") : log);
                while (!m.text.empty() && m.text.back() == '\n') m.text.pop_back();
                entry.error.messages.push_back(std::move(m));
                glDeleteProgram(id);
            }
        }
        if (vertex) glDeleteShader(vertex);
        if (fragment) glDeleteShader(fragment);
        found = m_programs.emplace(std::make_tuple(program.vertexSource, program.fragmentSource), std::move(entry))
                    .first;
    }
    if (found->second.id == 0 && error) *error = found->second.error;
    return found->second.id;
}

void ProgramCache::clear() {
    for (auto& [key, entry] : m_programs) {
        if (entry.id) glDeleteProgram(entry.id);
    }
    m_programs.clear();
}

void setUniform(GLuint glProgram, const codegen::UniformInfo& uniform) {
    assert(uniform.packedOffset < 0 && "a packed uniform is set with setUniforms(), which uploads the whole array");
    const GLint location = glGetUniformLocation(glProgram, uniform.name.c_str());
    if (location < 0) return;  // optimised out: the value cannot matter
    const float* v = uniform.value.data();
    switch (uniform.type) {
        case graph::ValueType::Float: glUniform1fv(location, 1, v); break;
        case graph::ValueType::Vec2: glUniform2fv(location, 1, v); break;
        case graph::ValueType::Vec3: glUniform3fv(location, 1, v); break;
        case graph::ValueType::Vec4: glUniform4fv(location, 1, v); break;
    }
}

void setUniforms(GLuint glProgram, const codegen::Program& program) {
    glUseProgram(glProgram);
    if (program.packedSlots > 0) {  // one upload of the whole parameter array
        std::vector<float> values(static_cast<size_t>(program.packedSlots) * 4, 0.0f);
        for (const codegen::UniformInfo& u : program.uniforms)
            for (int c = 0; c < graph::componentCount(u.type); ++c) values[u.packedOffset + c] = u.value[c];
        const GLint location = glGetUniformLocation(glProgram, program.packedArray.c_str());
        if (location >= 0) glUniform4fv(location, program.packedSlots, values.data());
    } else {
        for (const codegen::UniformInfo& uniform : program.uniforms) setUniform(glProgram, uniform);
    }
    for (const codegen::SamplerInfo& sampler : program.samplers) {
        const GLint location = glGetUniformLocation(glProgram, sampler.name.c_str());
        if (location >= 0) glUniform1i(location, sampler.unit);
    }
}

}  // namespace render
