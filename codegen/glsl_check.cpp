// glslang in-process with EShClientNone: desktop GLSL rules (STACK.md).
#include "codegen/glsl_check.h"

#include <memory>
#include <mutex>
#include <regex>
#include <sstream>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

namespace codegen {

namespace {

void initialiseOnce() {
    static std::once_flag once;
    std::call_once(once, [] { glslang::InitializeProcess(); });
}

EShLanguage language(Stage stage) { return stage == Stage::Vertex ? EShLangVertex : EShLangFragment; }

std::unique_ptr<glslang::TShader> parse(const std::string& source, Stage stage, std::string& log) {
    initialiseOnce();
    auto shader = std::make_unique<glslang::TShader>(language(stage));
    const char* text = source.c_str();
    shader->setStrings(&text, 1);
    shader->setEnvInput(glslang::EShSourceGlsl, language(stage), glslang::EShClientNone, 100);
    if (!shader->parse(GetDefaultResources(), 330, false, EShMsgDefault)) {
        log = shader->getInfoLog();
        return nullptr;
    }
    return shader;
}

void report(const std::string& log, Stage stage, const Program& program, const graph::Graph& graph,
            std::vector<graph::Diagnostic>& out) {
    static const std::regex located(R"(^(ERROR|WARNING): 0:(\d+): (.*)$)");
    std::istringstream in(log);
    std::string text;
    while (std::getline(in, text)) {
        std::smatch m;
        graph::Diagnostic d;
        if (std::regex_match(text, m, located)) {
            if (m[1] == "WARNING") continue;
            const int line = std::stoi(m[2]);
            d.node = program.sourceMap.nodeAt(stage, line);
            d.message = m[3];
            const graph::Node* node = d.node.empty() ? nullptr : graph.find(d.node);
            if (node && node->setting("code")) {
                d.field = "code";
                d.line = line - program.sourceMap.firstLineOf(stage, d.node) + 1;
                d.message = "node \"" + d.node + "\" (" + node->type + "): code line " + std::to_string(d.line) + ": " + d.message;
            } else if (node) {
                d.message = "node \"" + d.node + "\" (" + node->type + "): " + d.message;
            } else {
                d.message = std::string(stage == Stage::Vertex ? "vertex" : "fragment") + " shader line " + m[2].str() + ": " + d.message;
            }
        } else if (text.rfind("ERROR: ", 0) == 0 && text.find("compilation errors") == std::string::npos) {
            d.message = text.substr(7);
        } else {
            continue;
        }
        out.push_back(std::move(d));
    }
}

}  // namespace

std::string glslangLog(const std::string& source, Stage stage) {
    std::string log;
    parse(source, stage, log);
    return log;
}

std::vector<graph::Diagnostic> checkWithGlslang(const Program& program, const graph::Graph& graph) {
    std::vector<graph::Diagnostic> out;
    std::string vertexLog, fragmentLog;
    auto vertex = parse(program.vertexSource, Stage::Vertex, vertexLog);
    auto fragment = parse(program.fragmentSource, Stage::Fragment, fragmentLog);
    if (!vertex) report(vertexLog, Stage::Vertex, program, graph, out);
    if (!fragment) report(fragmentLog, Stage::Fragment, program, graph, out);
    if (!vertex || !fragment) {
        if (out.empty()) out.push_back({graph::Severity::Error, "glslang rejected the shader:\n" + vertexLog + fragmentLog, "", "", "", ""});
        return out;
    }
    glslang::TProgram linked;
    linked.addShader(vertex.get());
    linked.addShader(fragment.get());
    if (!linked.link(EShMsgDefault))
        out.push_back({graph::Severity::Error, std::string("glslang cannot link the stages: ") + linked.getInfoLog(), "", "", "", ""});
    return out;
}

}  // namespace codegen
