// Shared pieces of the GL render tests: one EGL context per test process, shader sources, temp folders.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "codegen/program.h"
#include "render/egl_context.h"
#include "render/renderer.h"

namespace rendertest {

// The process's context, created on first use; nullptr when EGL is not available at all (then
// *skipReason says why). A context that EGL should give but does not is a test failure.
render::EglContext* context(std::string* skipReason);

// GL tests derive from this: SetUp skips the test (saying why) where EGL does not exist.
class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
};

// "#version <version> core", the scene uniforms and the standard vertex stage; `normalExpr`
// replaces what v_normal is set to (e.g. to check that M^-T matters).
std::string vertexSource(int version = 330, const std::string& normalExpr = "u_normal_matrix * a_normal");

// "#version <version> core", the scene uniforms, the varyings of standard.vert, `out vec4
// frag_color`, then `body` (which declares its own uniforms and main()).
std::string fragmentSource(const std::string& body, int version = 330);

codegen::Program makeProgram(const std::string& fragmentBody, int version = 330);

// A fresh folder under the system temp folder, removed with everything in it on destruction.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return m_path; }
    std::string file(const std::string& name) const { return (m_path / name).string(); }

private:
    std::filesystem::path m_path;
};

}  // namespace rendertest
