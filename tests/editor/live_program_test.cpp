// The live program: parameter edits change uniforms only; shape edits change the shaders.
#include <cmath>

#include <gtest/gtest.h>

#include "editor/live_program.h"
#include "editor/starter_graph.h"
#include "graph/commands.h"
#include "graph/validate.h"

namespace {

TEST(LiveProgram, LiveSourcesDeclareUniformsWithoutValuesAndTheGeneratedOnesWith) {
    const graph::NodeRegistry& registry = graph::NodeRegistry::builtin();
    graph::Graph g = editor::starterGraph();
    editor::LiveProgram live;
    live.update(g, registry);
    ASSERT_TRUE(live.ok());
    EXPECT_NE(live.program().fragmentSource.find("uniform float u_shade_shininess;"), std::string::npos)
        << live.program().fragmentSource;
    EXPECT_NE(live.generated().fragmentSource.find("uniform float u_shade_shininess = "), std::string::npos)
        << live.generated().fragmentSource;
    // Line for line the same shader otherwise, so that errors map to the same nodes in both.
    EXPECT_EQ(live.program().sourceMap.fragmentLines, live.generated().sourceMap.fragmentLines);
    EXPECT_EQ(live.program().sourceMap.nodes, live.generated().sourceMap.nodes);

    // The standalone text follows value edits; the live one does not change.
    const std::string before = live.generated().fragmentSource;
    graph::setInput("shade", "shininess", graph::InputValue(graph::Value::scalar(7.0)))->apply(g);
    live.update(g, registry);
    EXPECT_NE(live.generated().fragmentSource, before);
    EXPECT_NE(live.generated().fragmentSource.find("uniform float u_shade_shininess = 7.0;"), std::string::npos);
}

TEST(LiveProgram, BindingsKeyTellsValuesApart) {
    codegen::Program a;
    a.uniforms.push_back(codegen::UniformInfo{"u_x", graph::ValueType::Float, {0.5f, 0, 0, 0}, "n", "x"});
    codegen::Program b = a;
    EXPECT_EQ(editor::bindingsKey(a), editor::bindingsKey(b));
    b.uniforms[0].value[0] = std::nextafter(0.5f, 1.0f);
    EXPECT_NE(editor::bindingsKey(a), editor::bindingsKey(b)) << "the smallest value change must count";
    b = a;
    b.samplers.push_back(codegen::SamplerInfo{});
    b.samplers[0].resolvedFile = "/tmp/a.png";
    codegen::Program c = b;
    c.samplers[0].resolvedFile = "/tmp/b.png";
    EXPECT_NE(editor::bindingsKey(b), editor::bindingsKey(c)) << "another texture file draws another picture";
}

// Each setting of a texture (its file, filters, wraps, anisotropy, colour space) draws another
// picture without changing the source: every one must count as an edit.
TEST(LiveProgram, EveryTextureSettingIsAnEdit) {
    const graph::NodeRegistry& registry = graph::NodeRegistry::builtin();
    graph::Graph g = editor::starterGraph();
    graph::Node texture;
    texture.id = "tex";
    texture.type = "texture";
    texture.setSetting("file", "wood.png");
    g.nodes.push_back(texture);
    graph::connect("tex", "color", "shade", "kd")->apply(g);
    editor::LiveProgram live;
    ASSERT_EQ(live.update(g, registry), editor::LiveProgram::Change::Shaders);
    ASSERT_TRUE(live.ok());
    const graph::NodeDefinition* def = registry.find("texture");
    ASSERT_NE(def, nullptr);
    for (const graph::SettingDef& setting : def->settings) {
        const std::string was = graph::settingValue(*g.find("tex"), setting);
        const std::string other = setting.kind == graph::SettingDef::Kind::Enum
                                      ? (setting.values.front() == was ? setting.values.back() : setting.values.front())
                                      : "stone.png";
        g.find("tex")->setSetting(setting.name, other);
        EXPECT_EQ(live.update(g, registry), editor::LiveProgram::Change::Uniforms) << setting.name << " " << other;
        g.find("tex")->setSetting(setting.name, was);
        EXPECT_EQ(live.update(g, registry), editor::LiveProgram::Change::Uniforms) << setting.name << " back";
    }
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
