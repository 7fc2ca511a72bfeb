// Muted nodes and reroutes generate no call: their outputs name what they pass on.
#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "codegen/glsl_check.h"
#include "graph/json_io.h"

namespace {

using namespace graph;

struct Compiled {
    Graph graph;
    codegen::Result result;
};

Compiled compileV2(const std::string& nodes, const codegen::Options& options = {}) {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 2, "name": "t", "nodes": [)" + nodes + "]}");
    EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
    Compiled c{r.graph, codegen::generate(r.graph, NodeRegistry::builtin(), options)};
    for (const auto& d : c.result.diagnostics) ADD_FAILURE() << d.format();
    for (const auto& d : codegen::checkWithGlslang(c.result.program, c.graph)) ADD_FAILURE() << "glslang: " << d.format();
    return c;
}

// main()'s body only: what the nodes generate, without the definitions' GLSL.
std::string mainOf(const codegen::Result& r) {
    const std::string& s = r.program.fragmentSource;
    const size_t begin = s.find("void main() {");
    return begin == std::string::npos ? "" : s.substr(begin);
}

TEST(PassThrough, AMutedNodePassesItsLinkedInputOfTheOutputsType) {
    const auto c = compileV2(R"(
        {"id": "c", "type": "color", "inputs": {"value": [1, 0.5, 0.25]}},
        {"id": "tint", "type": "multiply", "mute": true, "inputs": {"a": [0.5, 0.5, 0.5], "b": {"link": "c.color"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "tint.value"}}})");
    const std::string body = mainOf(c.result);
    EXPECT_NE(body.find("nd_output(n_c_color"), std::string::npos) << "b is linked, so it goes first:\n" << body;
    EXPECT_EQ(body.find("n_tint_value"), std::string::npos) << "no variable, no call:\n" << body;
    EXPECT_NE(body.find("// node \"tint\" (multiply) is muted"), std::string::npos);
    for (const auto& u : c.result.program.uniforms) EXPECT_NE(u.node, "tint") << "its other inputs are not read";
}

TEST(PassThrough, AMutedNodeWithOnlyConstantsPassesTheFirstAsItsUniform) {
    const auto c = compileV2(R"(
        {"id": "tint", "type": "multiply", "mute": true, "inputs": {"a": [0.5, 0.25, 1], "b": [2, 2, 2]}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "tint.value"}}})");
    EXPECT_NE(mainOf(c.result).find("nd_output(u_tint_a"), std::string::npos) << mainOf(c.result);
    ASSERT_EQ(c.result.program.uniforms.size(), 2u);  // tint.a, then out.alpha
    EXPECT_EQ(c.result.program.uniforms[0].input, "a") << "a value edit of it still shows, with no recompile";
}

TEST(PassThrough, AMutedNodeWithNoInputOfItsTypeGivesZero) {
    // split's outputs are floats, its input a vec3: nothing to pass, so each output is 0.
    const auto c = compileV2(R"(
        {"id": "c", "type": "color"},
        {"id": "s", "type": "split", "mute": true, "inputs": {"v": {"link": "c.color"}}},
        {"id": "v", "type": "combine", "inputs": {"x": {"link": "s.x"}, "y": {"link": "s.y"}, "z": 1}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "v.value"}}})");
    EXPECT_NE(mainOf(c.result).find("float(0.0)"), std::string::npos) << mainOf(c.result);
    EXPECT_EQ(mainOf(c.result).find("// node \"c\""), std::string::npos) << "c feeds nothing now: pruned";
}

TEST(PassThrough, AMutedBumpPassesTheUnbumpedNormalAndDropsItsHeightFunction) {
    const auto c = compileV2(R"(
        {"id": "n", "type": "noise"},
        {"id": "bump", "type": "bump", "mute": true, "inputs": {"height": {"link": "n.value"}}},
        {"id": "shade", "type": "blinn_phong", "inputs": {"normal": {"link": "bump.normal"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})");
    const std::string& s = c.result.program.fragmentSource;
    EXPECT_EQ(s.find("_height_fn"), std::string::npos) << "the height function is not generated";
    EXPECT_EQ(s.find("nd_noise("), std::string::npos);
    EXPECT_EQ(s.find("void nd_bump("), std::string::npos) << "nor the muted node's own GLSL";
    EXPECT_NE(mainOf(c.result).find("sg_normal, u_shade_environment, n_shade_color"), std::string::npos) << mainOf(c.result);
}

TEST(PassThrough, ReroutesGenerateNothingInMainAndInFunctionSubgraphs) {
    const auto c = compileV2(R"(
        {"id": "n", "type": "noise"},
        {"id": "r1", "type": "reroute", "inputs": {"in": {"link": "n.value"}}},
        {"id": "r2", "type": "reroute", "inputs": {"in": {"link": "r1.out"}}},
        {"id": "bump", "type": "bump", "inputs": {"height": {"link": "r2.out"}}},
        {"id": "r3", "type": "reroute", "inputs": {"in": {"link": "bump.normal"}}},
        {"id": "shade", "type": "blinn_phong", "inputs": {"normal": {"link": "r3.out"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})");
    const std::string& s = c.result.program.fragmentSource;
    for (const char* name : {"n_r1", "n_r2", "n_r3", "\"r1\"", "\"r3\""}) EXPECT_EQ(s.find(name), std::string::npos) << name;
    EXPECT_NE(s.find("return n_n_value;"), std::string::npos) << "the height function returns the noise itself";
    EXPECT_NE(s.find("n_bump_normal, u_shade_environment, n_shade_color"), std::string::npos);
}

TEST(PassThrough, AnUnlinkedRerouteIsItsOwnUniformAndTakesAnyType) {
    const auto c = compileV2(R"(
        {"id": "r", "type": "reroute", "inputs": {"in": [0.2, 0.4, 0.6]}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "r.out"}}})");
    EXPECT_NE(mainOf(c.result).find("nd_output(u_r_in"), std::string::npos) << mainOf(c.result);
    ASSERT_FALSE(c.result.program.uniforms.empty());
    EXPECT_EQ(c.result.program.uniforms[0].type, ValueType::Vec3);
}

TEST(PassThrough, ThePreviewCutAtAMutedNodeOrRerouteShowsWhatItPasses) {
    codegen::Options options;
    options.root = Link{"r", "out"};
    const std::string nodes = R"(
        {"id": "c", "type": "color"},
        {"id": "r", "type": "reroute", "inputs": {"in": {"link": "c.color"}}},
        {"id": "t", "type": "multiply", "mute": true, "inputs": {"a": {"link": "r.out"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "t.value"}}})";
    EXPECT_NE(mainOf(compileV2(nodes, options).result).find("sg_emit(vec4(n_c_color, 1.0))"), std::string::npos);
    options.root = Link{"t", "value"};
    EXPECT_NE(mainOf(compileV2(nodes, options).result).find("sg_emit(vec4(n_c_color, 1.0))"), std::string::npos);
}

}  // namespace
