// The live program: parameter edits change uniforms only; shape edits change the shaders.
#include <gtest/gtest.h>

#include "editor/live_program.h"
#include "editor/starter_graph.h"
#include "graph/commands.h"

namespace {

TEST(LiveProgram, StripsUniformInitializersLineForLine) {
    const std::string in = "uniform vec3 u_a = vec3(1.0, 2.0, 3.0);\nuniform float u_b;\nfloat x = 1.0;\n";
    EXPECT_EQ(editor::withoutUniformInitializers(in), "uniform vec3 u_a;\nuniform float u_b;\nfloat x = 1.0;\n");
}

TEST(LiveProgram, ParameterEditChangesOnlyUniforms) {
    const graph::NodeRegistry& registry = graph::NodeRegistry::builtin();
    graph::Graph g = editor::starterGraph();
    editor::LiveProgram live;
    EXPECT_EQ(live.update(g, registry), editor::LiveProgram::Change::Shaders);
    ASSERT_TRUE(live.ok());
    const std::string source = live.program().fragmentSource;
    EXPECT_EQ(live.update(g, registry), editor::LiveProgram::Change::None);

    graph::setInput("shade", "shininess", graph::InputValue(graph::Value::scalar(7.0)))->apply(g);
    EXPECT_EQ(live.update(g, registry), editor::LiveProgram::Change::Uniforms);
    EXPECT_EQ(live.program().fragmentSource, source);
    bool found = false;
    for (const codegen::UniformInfo& u : live.program().uniforms)
        if (u.node == "shade" && u.input == "shininess") {
            found = true;
            EXPECT_FLOAT_EQ(u.value[0], 7.0f);
        }
    EXPECT_TRUE(found);

    graph::disconnect("shade", "kd")->apply(g);
    EXPECT_EQ(live.update(g, registry), editor::LiveProgram::Change::Shaders);
}

}  // namespace
