// Options::roots: one program that shows any of several node outputs, or the graph's output.
#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "codegen/glsl_check.h"
#include "graph/json_io.h"

namespace {

using namespace graph;

Graph parsed(const std::string& nodes) {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 2, "name": "t", "nodes": [)" + nodes + "]}");
    EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
    return r.graph;
}

// A bump whose height is a function of (s, t), a muted tint and a node that feeds nothing.
const char* kGraph = R"(
    {"id": "h", "type": "noise", "inputs": {"scale": 8}},
    {"id": "b", "type": "bump", "inputs": {"height": {"link": "h.value"}, "strength": 0.5}},
    {"id": "s", "type": "blinn_phong", "inputs": {"normal": {"link": "b.normal"}}},
    {"id": "tint", "type": "multiply", "mute": true, "inputs": {"a": {"link": "s.color"}, "b": [1, 0.5, 0.5]}},
    {"id": "alone", "type": "checker", "inputs": {"scale": 4}},
    {"id": "out", "type": "output", "inputs": {"color": {"link": "tint.value"}}})";

TEST(PreviewRoots, OneProgramShowsEachRootByIndexAndTheOutputByDefault) {
    const Graph g = parsed(kGraph);
    codegen::Options options;
    options.roots = {Link{"h", "value"}, Link{"b", "normal"}, Link{"tint", "value"}, Link{"alone", "color"}};
    const codegen::Result r = codegen::generate(g, NodeRegistry::builtin(), options);
    ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
    for (const auto& d : codegen::checkWithGlslang(r.program, g)) ADD_FAILURE() << "glslang: " << d.format();
    EXPECT_EQ(r.program.previewRoots, (std::vector<std::string>{"h", "b", "tint", "alone"}));
    const std::string& fs = r.program.fragmentSource;
    EXPECT_NE(fs.find("uniform int sg_preview_root = -1;"), std::string::npos);
    EXPECT_NE(fs.find("switch (sg_preview_root)"), std::string::npos) << fs;
    for (const char* root : {"case 0:", "case 1:", "case 2:", "case 3:"}) EXPECT_NE(fs.find(root), std::string::npos) << root;
    EXPECT_EQ(fs.find("case 4:"), std::string::npos);
    const size_t main = fs.find("void main() {");
    EXPECT_NE(fs.find("nd_output(", main), std::string::npos) << "the output node is computed too, before the switch";
    EXPECT_LT(fs.find("nd_output(", main), fs.find("switch (sg_preview_root)"));
    // The height is computed in main() for its own thumbnail, and inside bump's function as before.
    EXPECT_NE(fs.find("n_h_value", main), std::string::npos);
    EXPECT_NE(fs.find("(vec2 st) {"), std::string::npos);
}

TEST(PreviewRoots, ShapeOnlySourcesLeaveTheSelectorToTheRenderer) {
    codegen::Options options;
    options.roots = {Link{"alone", "color"}};
    options.initializeUniforms = false;
    const codegen::Result r = codegen::generate(parsed(kGraph), NodeRegistry::builtin(), options);
    ASSERT_TRUE(r.ok());
    EXPECT_NE(r.program.fragmentSource.find("uniform int sg_preview_root;"), std::string::npos);
}

TEST(PreviewRoots, PerVertexShadingSelectsInTheVertexStage) {
    Graph g = parsed(kGraph);
    g.shading = Shading::Vertex;
    codegen::Options options;
    options.roots = {Link{"s", "color"}, Link{"alone", "color"}};
    const codegen::Result r = codegen::generate(g, NodeRegistry::builtin(), options);
    ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
    for (const auto& d : codegen::checkWithGlslang(r.program, g)) ADD_FAILURE() << "glslang: " << d.format();
    EXPECT_NE(r.program.vertexSource.find("switch (sg_preview_root)"), std::string::npos);
}

TEST(PreviewRoots, AnUnknownRootIsAnErrorNamingIt) {
    codegen::Options options;
    options.roots = {Link{"alone", "color"}, Link{"ghost", "value"}};
    const codegen::Result r = codegen::generate(parsed(kGraph), NodeRegistry::builtin(), options);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.diagnostics.back().node, "ghost");
    EXPECT_NE(r.diagnostics.back().message.find("ghost.value"), std::string::npos) << r.diagnostics.back().message;
}

// Unlike a single cut root, the program is the whole graph's: a problem anywhere counts, as it
// does for the graph's own program.
TEST(PreviewRoots, AProblemAnywhereFailsItAsItFailsTheGraphsProgram) {
    const Graph g = parsed(std::string(kGraph) + R"(, {"id": "broken", "type": "multiply", "inputs": {"a": {"link": "nowhere.value"}}})");
    codegen::Options options;
    options.roots = {Link{"alone", "color"}};
    EXPECT_FALSE(codegen::generate(g, NodeRegistry::builtin(), options).ok());
    EXPECT_FALSE(codegen::generate(g, NodeRegistry::builtin()).ok());
    codegen::Options cut;
    cut.root = Link{"alone", "color"};
    EXPECT_TRUE(codegen::generate(g, NodeRegistry::builtin(), cut).ok()) << "the cut graph does not contain it";
}

}  // namespace
