// glslang in-process: EShClientNone gives desktop GLSL rules (STACK.md).
#include "tests/support/glslang_check.h"

#include <memory>
#include <mutex>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

namespace testing_support {

namespace {

void initialiseOnce() {
    static std::once_flag once;
    std::call_once(once, [] { glslang::InitializeProcess(); });
}

EShLanguage language(codegen::Stage stage) { return stage == codegen::Stage::Vertex ? EShLangVertex : EShLangFragment; }

std::unique_ptr<glslang::TShader> parse(const std::string& source, codegen::Stage stage, std::string& log) {
    auto shader = std::make_unique<glslang::TShader>(language(stage));
    const char* text = source.c_str();
    shader->setStrings(&text, 1);
    shader->setEnvInput(glslang::EShSourceGlsl, language(stage), glslang::EShClientNone, 100);
    if (!shader->parse(GetDefaultResources(), 330, false, EShMsgDefault)) {
        log += std::string(stage == codegen::Stage::Vertex ? "vertex" : "fragment") + ": " + shader->getInfoLog();
        return nullptr;
    }
    return shader;
}

}  // namespace

std::string glslangStageErrors(const std::string& source, codegen::Stage stage) {
    initialiseOnce();
    std::string log;
    parse(source, stage, log);
    return log;
}

std::string glslangErrors(const codegen::Program& program) {
    initialiseOnce();
    std::string log;
    auto vertex = parse(program.vertexSource, codegen::Stage::Vertex, log);
    auto fragment = parse(program.fragmentSource, codegen::Stage::Fragment, log);
    if (!vertex || !fragment) return log;
    glslang::TProgram linked;
    linked.addShader(vertex.get());
    linked.addShader(fragment.get());
    if (!linked.link(EShMsgDefault)) return std::string("link: ") + linked.getInfoLog();
    return "";
}

}  // namespace testing_support
