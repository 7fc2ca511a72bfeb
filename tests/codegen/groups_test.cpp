// Groups in generated GLSL: one function per group, called once per instance, uniforms for the
// instances' unconnected inputs, and a source map that reaches the nodes inside.
#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "codegen/glsl_check.h"
#include "graph/json_io.h"
#include "tests/support/test_paths.h"

namespace {

using namespace graph;

Graph grouped(const std::string& groups, const std::string& nodes, const std::string& shading = "fragment") {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 2, "name": "t", "shading": ")" + shading +
                              R"(", "groups": {)" + groups + R"(}, "nodes": [)" + nodes + "]}");
    EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
    return r.graph;
}

Graph example() {
    LoadResult r = loadGraphFile(testing_support::examplesDir() / "grouped_orange.json");
    EXPECT_TRUE(r.ok());
    return r.graph;
}

size_t count(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

void expectGlslangAccepts(const codegen::Result& r, const Graph& g) {
    ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
    for (const auto& d : codegen::checkWithGlslang(r.program, g))
        ADD_FAILURE() << "glslang: " << d.format() << "\n" << r.program.fragmentSource;
}

TEST(GroupCode, AGroupIsOneFunctionCalledOncePerInstance) {
    const Graph g = example();
    const codegen::Result r = codegen::generate(g, NodeRegistry::builtin());
    expectGlslangAccepts(r, g);
    const std::string& fs = r.program.fragmentSource;
    EXPECT_EQ(count(fs, "void g_orange_skin(vec2 st, float gi0_scale, float gi1_strength, out vec3 go0_normal)"), 2u)
        << "its prototype and its definition";
    EXPECT_EQ(count(fs, "g_orange_skin(sg_texcoord, u_coarse_scale, u_coarse_strength, n_coarse_normal);"), 1u) << fs;
    EXPECT_EQ(count(fs, "g_orange_skin(sg_texcoord, u_fine_scale, u_fine_strength, n_fine_normal);"), 1u) << fs;
    EXPECT_EQ(count(fs, "nd_noise(n_"), 1u) << "the group's nodes are not inlined per instance";
    // Inside, the texture coordinate is the function's parameter: an instance in a function input
    // (bump's height of a group's output) shades at the offset coordinates.
    EXPECT_NE(fs.find("nd_uv_transform(st, u_orange_skin_uv_scale"), std::string::npos) << fs;
}

TEST(GroupCode, ValueEditsOnAnInstanceOrInsideAGroupLeaveTheSourceAlone) {
    Graph g = example();
    codegen::Options options;
    options.initializeUniforms = false;
    const codegen::Result before = codegen::generate(g, NodeRegistry::builtin(), options);
    ASSERT_TRUE(before.ok());
    g.find("coarse")->setInput("scale", Value::scalar(11));
    g.findGroup("orange_skin")->nodes[1].setInput("scale", Value::vec({3, 1}));
    const codegen::Result after = codegen::generate(g, NodeRegistry::builtin(), options);
    ASSERT_TRUE(after.ok());
    EXPECT_EQ(after.program.fragmentSource, before.program.fragmentSource) << "no recompile for a value edit";
    auto uniform = [&](const std::string& name) -> const codegen::UniformInfo* {
        for (const auto& u : after.program.uniforms)
            if (u.name == name) return &u;
        return nullptr;
    };
    ASSERT_TRUE(uniform("u_coarse_scale"));
    EXPECT_EQ(uniform("u_coarse_scale")->value[0], 11.0f);
    ASSERT_TRUE(uniform("u_orange_skin_uv_scale"));
    EXPECT_EQ(uniform("u_orange_skin_uv_scale")->value[0], 3.0f);
    EXPECT_EQ(uniform("u_orange_skin_uv_scale")->node, "coarse/uv") << "named through the first instance";
}

TEST(GroupCode, TheSourceMapReachesNodesInsideGroups) {
    const Graph g = example();
    const codegen::Result r = codegen::generate(g, NodeRegistry::builtin());
    ASSERT_TRUE(r.ok());
    const std::string& fs = r.program.fragmentSource;
    const size_t at = fs.find("nd_noise(n_orange_skin_uv_uv");
    ASSERT_NE(at, std::string::npos);
    const int line = 1 + static_cast<int>(std::count(fs.begin(), fs.begin() + static_cast<long>(at), '\n'));
    EXPECT_EQ(r.program.sourceMap.nodeAt(codegen::Stage::Fragment, line), "coarse/n");
    EXPECT_GT(r.program.sourceMap.firstLineOf(codegen::Stage::Fragment, "coarse/b"), 0);
}

TEST(GroupCode, ADriverErrorInsideAGroupNamesTheNodeThroughItsInstance) {
    const Graph g = grouped(R"("g": {"outputs": [{"name": "v", "type": "float"}],
        "nodes": [{"id": "c", "type": "custom", "settings": {"code": "void f(float a, out float b) { b = a + undefined_x; }"}},
                  {"id": "o", "type": "group_output", "inputs": {"v": {"link": "c.b"}}}]})",
                            R"({"id": "inst", "type": "g"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "inst.v"}}})");
    const codegen::Result r = codegen::generate(g, NodeRegistry::builtin());
    ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
    const auto ds = codegen::checkWithGlslang(r.program, g);
    ASSERT_FALSE(ds.empty());
    EXPECT_EQ(ds[0].node, "inst/c") << ds[0].format();
}

// Groups in every place a node can be: nested, in a function input, muted, rerouted inside,
// per vertex, previewed on their own and as one of several roots.
TEST(GroupCode, GlslangAcceptsGroupsWhereverANodeCanBe) {
    const std::string groups = R"(
        "height": {"inputs": [{"name": "scale", "type": "float", "default": 8}],
                   "outputs": [{"name": "h", "type": "float"}],
                   "nodes": [{"id": "in", "type": "group_input"},
                             {"id": "r", "type": "reroute", "inputs": {"in": {"link": "in.scale"}}},
                             {"id": "n", "type": "noise", "inputs": {"scale": {"link": "r.out"}}},
                             {"id": "o", "type": "group_output", "inputs": {"h": {"link": "n.value"}}}]},
        "bumpy": {"inputs": [{"name": "strength", "type": "float", "default": 0.1}],
                  "outputs": [{"name": "normal", "type": "vec3"}, {"name": "unused", "type": "vec4"}],
                  "nodes": [{"id": "in", "type": "group_input"},
                            {"id": "hh", "type": "height", "inputs": {"scale": 20}},
                            {"id": "b", "type": "bump", "inputs": {"height": {"link": "hh.h"}, "strength": {"link": "in.strength"}}},
                            {"id": "o", "type": "group_output", "inputs": {"normal": {"link": "b.normal"}}}]})";
    const std::string nodes = R"(
        {"id": "outer_h", "type": "height", "inputs": {"scale": 4}},
        {"id": "b2", "type": "bump", "inputs": {"height": {"link": "outer_h.h"}}},
        {"id": "bb", "type": "bumpy", "inputs": {"strength": 0.3}},
        {"id": "muted", "type": "bumpy", "mute": true},
        {"id": "sum", "type": "add", "inputs": {"a": {"link": "b2.normal"}, "b": {"link": "bb.normal"}}},
        {"id": "sum2", "type": "add", "inputs": {"a": {"link": "sum.value"}, "b": {"link": "muted.normal"}}},
        {"id": "s", "type": "lambert", "inputs": {"normal": {"link": "sum2.value"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}}})";
    for (const char* shading : {"fragment", "vertex"}) {
        SCOPED_TRACE(shading);
        const Graph g = grouped(groups, nodes, shading);
        const codegen::Result whole = codegen::generate(g, NodeRegistry::builtin());
        expectGlslangAccepts(whole, g);
        const std::string& source = std::string(shading) == "vertex" ? whole.program.vertexSource : whole.program.fragmentSource;
        EXPECT_EQ(count(source, "void g_height(vec2 st, float gi0_scale, out float go0_h) {"), 1u) << "one function, used twice";
        EXPECT_EQ(count(source, "g_height("), 2u + 2u) << "prototype, definition, and a call inside bumpy and in b2's height";
        EXPECT_EQ(count(source, "g_bumpy(sg_texcoord"), 1u) << "the muted instance has no call";
        codegen::Options cut;
        cut.root = Link{"bb", "normal"};
        expectGlslangAccepts(codegen::generate(g, NodeRegistry::builtin(), cut), g);
        codegen::Options roots;
        roots.roots = {Link{"outer_h", "h"}, Link{"bb", "normal"}, Link{"bb", "unused"}, Link{"muted", "normal"}};
        expectGlslangAccepts(codegen::generate(g, NodeRegistry::builtin(), roots), g);
    }
}

TEST(GroupCode, AProblemInAGroupStopsThePrograms) {
    const Graph g = grouped(R"("g": {"outputs": [{"name": "v", "type": "float"}],
        "nodes": [{"id": "n", "type": "noise", "inputs": {"scale": {"link": "missing.value"}}},
                  {"id": "o", "type": "group_output", "inputs": {"v": {"link": "n.value"}}}]})",
                            R"({"id": "inst", "type": "g"}, {"id": "c", "type": "checker"},
                               {"id": "out", "type": "output", "inputs": {"color": {"link": "inst.v"}}})");
    const codegen::Result r = codegen::generate(g, NodeRegistry::builtin());
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.diagnostics[0].node, "inst/n");
    codegen::Options atInstance;
    atInstance.root = Link{"inst", "v"};
    EXPECT_FALSE(codegen::generate(g, NodeRegistry::builtin(), atInstance).ok()) << "the cut reaches the group";
    codegen::Options elsewhere;
    elsewhere.root = Link{"c", "color"};
    EXPECT_FALSE(codegen::generate(g, NodeRegistry::builtin(), elsewhere).ok())
        << "a group's problem counts for every cut: another instance may reach it";
}

}  // namespace
