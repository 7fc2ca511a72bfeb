// Program cache: driver compile errors mapped back to graph nodes through the SourceMap; caching.
#include <algorithm>

#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "render/program_cache.h"

namespace {

using codegen::Stage;

int lineOf(const std::string& source, const std::string& needle) {
    const auto at = source.find(needle);
    return at == std::string::npos ? 0 : 1 + static_cast<int>(std::count(source.begin(), source.begin() + at, '\n'));
}

TEST(RenderProgramCache, ParsesMesaAndNvidiaLogLines) {
    codegen::SourceMap map;
    map.setLine(Stage::Fragment, 3, "noise1");
    map.setLine(Stage::Fragment, 4, "shade");
    const std::string log =
        "0:4(12): error: `kd' undeclared\n"
        "0:3(1): warning: unused variable\n"
        "some other line\n"
        "0(2) : error C1008: undefined variable \"x\"\n";
    const auto messages = render::parseInfoLog(log, Stage::Fragment, map);
    ASSERT_EQ(messages.size(), 3u);
    EXPECT_EQ(messages[0].line, 4);
    EXPECT_EQ(messages[0].node, "shade");
    EXPECT_TRUE(messages[0].error);
    EXPECT_EQ(messages[0].message(), "node \"shade\": 0:4(12): error: `kd' undeclared");
    EXPECT_EQ(messages[1].node, "noise1");
    EXPECT_FALSE(messages[1].error);
    EXPECT_EQ(messages[2].line, 2);
    EXPECT_EQ(messages[2].node, "");
    EXPECT_EQ(messages[2].message(), "fragment shader: 0(2) : error C1008: undefined variable \"x\"");
}

class RenderProgramCacheGl : public rendertest::GlTest {};

TEST_F(RenderProgramCacheGl, CompileErrorNamesTheNodeOfTheLine) {
    codegen::Program program = rendertest::makeProgram(
        "void main() {\n"
        "    // node \"shade\"\n"
        "    vec3 shade_color = undeclared_kd * 2.0;\n"
        "    frag_color = vec4(shade_color, 1.0);\n"
        "}\n");
    const int badLine = lineOf(program.fragmentSource, "undeclared_kd");
    ASSERT_GT(badLine, 0);
    program.sourceMap.setLine(Stage::Fragment, badLine, "shade");

    render::ProgramCache cache;
    render::ProgramError error;
    EXPECT_EQ(cache.get(program, &error), 0u);
    ASSERT_FALSE(error.messages.empty()) << error.log;
    const render::ShaderMessage& first = error.messages.front();
    EXPECT_EQ(first.stage, Stage::Fragment);
    EXPECT_EQ(first.line, badLine);
    EXPECT_EQ(first.node, "shade");
    EXPECT_EQ(first.message().rfind("node \"shade\": ", 0), 0u) << first.message();
    EXPECT_NE(first.message().find("undeclared_kd"), std::string::npos) << first.message();
    EXPECT_NE(error.log.find("undeclared_kd"), std::string::npos) << "the full driver log is kept";
    EXPECT_NE(error.summary().find("node \"shade\""), std::string::npos);

    // The failure is cached: asking again neither recompiles nor loses the diagnostics.
    render::ProgramError again;
    EXPECT_EQ(cache.get(program, &again), 0u);
    EXPECT_EQ(cache.size(), 1u);
    ASSERT_FALSE(again.messages.empty());
    EXPECT_EQ(again.messages.front().node, "shade");
}

TEST_F(RenderProgramCacheGl, SameSourcesGiveTheSameProgram) {
    const codegen::Program program = rendertest::makeProgram("void main() { frag_color = vec4(1.0); }\n");
    render::ProgramCache cache;
    const GLuint first = cache.get(program);
    ASSERT_NE(first, 0u);
    codegen::Program sameSources = program;
    sameSources.uniforms.push_back({"u_unused", graph::ValueType::Float, {1, 0, 0, 0}, "n", "x"});
    EXPECT_EQ(cache.get(sameSources), first);  // uniform values never cause a recompile
    EXPECT_EQ(cache.size(), 1u);
}

}  // namespace
