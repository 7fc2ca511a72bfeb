// One EGL context per test process, test shader sources and temp folders.
#include "gl_fixture.h"

#include <atomic>
#include <cstdlib>
#include <memory>

#include <unistd.h>

#include "shaders/embedded.h"

namespace rendertest {

namespace {

std::string embedded(const char* path) {
    auto text = shaders::findEmbedded(path);
    EXPECT_TRUE(text.has_value()) << "shader file " << path << " is not embedded";
    return text ? std::string(*text) : std::string();
}

std::string header(int version) { return "#version " + std::to_string(version) + " core\n"; }

}  // namespace

render::EglContext* context(std::string* skipReason) {
    static std::unique_ptr<render::EglContext> instance;
    static std::string failure;
    static bool tried = false;
    if (!tried) {
        tried = true;
        setenv("MESA_SHADER_CACHE_DIR", SHADEGRAPH_TEST_SHADER_CACHE, 0);  // unless the caller chose one
        instance = render::EglContext::create(&failure);
    }
    if (!instance && skipReason) *skipReason = failure;
    return instance.get();
}

void GlTest::SetUp() {
    std::string why;
    if (!render::EglContext::platformAvailable(&why)) GTEST_SKIP() << "no EGL on this machine, GL test skipped: " << why;
    std::string error;
    ASSERT_NE(context(&error), nullptr) << "EGL exists but gave no GL 3.3 core context: " << error;
}

std::string vertexSource(int version, const std::string& normalExpr) {
    std::string vert = embedded("stages/standard.vert");
    const std::string standardNormal = "u_normal_matrix * a_normal";
    const auto at = vert.find(standardNormal);
    EXPECT_NE(at, std::string::npos) << "standard.vert no longer sets v_normal as the test expects";
    if (at != std::string::npos) vert.replace(at, standardNormal.size(), normalExpr);
    return header(version) + embedded("lib/scene.glsl") + vert;
}

std::string fragmentSource(const std::string& body, int version) {
    return header(version) + embedded("lib/scene.glsl") +
           "in vec3 v_position;\nin vec3 v_normal;\nin vec2 v_texcoord;\nin vec3 v_tangent;\n"
           "in vec3 v_bitangent;\nout vec4 frag_color;\n" +
           body;
}

codegen::Program makeProgram(const std::string& fragmentBody, int version) {
    codegen::Program program;
    program.glslVersion = version;
    program.vertexSource = vertexSource(version);
    program.fragmentSource = fragmentSource(fragmentBody, version);
    return program;
}

TempDir::TempDir() {
    static std::atomic<int> counter{0};
    m_path = std::filesystem::temp_directory_path() /
             ("shadegraph-render-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(m_path);
    std::filesystem::create_directories(m_path);
}

TempDir::~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(m_path, ignored);
}

}  // namespace rendertest
