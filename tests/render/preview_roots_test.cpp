// A program generated with several roots (codegen's Options::roots, the editor's preview and
// thumbnails in one program) shows each root as the graph cut there would, and the graph's output
// as the program without roots would: the pixels are the cut programs' own.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "graph/json_io.h"
#include "graph/view_output.h"
#include "tests/render/evaluator_parity.h"
#include "tests/render/gl_fixture.h"
#include "tests/render/graph_render.h"
#include "tests/support/test_paths.h"

namespace {

class PreviewRoots : public rendertest::GlTest {};

// Largest difference of any channel; the images must have one size.
double largestDifference(const render::Image& a, const render::Image& b) {
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    if (a.pixels.size() != b.pixels.size()) return 1e9;
    double worst = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i)
        worst = std::max(worst, static_cast<double>(std::fabs(a.pixels[i] - b.pixels[i])));
    return worst;
}

codegen::Program generated(const graph::Graph& g, const codegen::Options& options) {
    codegen::Result result = codegen::generate(g, graph::NodeRegistry::builtin(), options);
    for (const graph::Diagnostic& d : result.diagnostics) ADD_FAILURE() << d.format();
    return result.program;
}

// Two programs' pixels differ by float rounding where their code was optimised differently (up to
// 6e-4 in a texture's level of detail): well under an 8-bit step (1/255), what a thumbnail shows.
constexpr double kSameRounding = 1.0 / 512.0;

void expectRootsAreTheirCutGraphs(const graph::Graph& g) {
    codegen::Options shared;
    std::vector<int> roots;
    for (const graph::Node& node : g.nodes) {
        const graph::NodeDefinition* def = graph::NodeRegistry::builtin().resolve(node);
        if (!def || def->outputs.empty()) continue;
        roots.push_back(static_cast<int>(shared.roots.size()));
        shared.roots.push_back(graph::Link{node.id, def->outputs.front().name});
    }
    ASSERT_GE(roots.size(), 2u);
    const codegen::Program program = generated(g, shared);
    ASSERT_EQ(program.previewRoots.size(), shared.roots.size());

    render::RenderSettings settings;
    settings.width = settings.height = 96;
    settings.samples = 4;
    settings.detail = g.preview.detail == "coarse" ? render::MeshDetail::Coarse : render::MeshDetail::Fine;
    std::string error;
    EXPECT_EQ(settings.previewRoot, -1) << "by default, the graph's output";
    const auto whole = rendertest::renderer().render(program, g.preview, settings, &error);
    ASSERT_TRUE(whole) << error;
    const auto plain = rendertest::renderer().render(generated(g, {}), g.preview, settings, &error);
    ASSERT_TRUE(plain) << error;
    EXPECT_LT(largestDifference(*whole, *plain), kSameRounding) << "the default is the graph's output";

    settings.width = settings.height = 40;
    const auto tiles = rendertest::renderer().renderTiles(program, g.preview, settings, roots, &error);
    ASSERT_TRUE(tiles) << error;
    ASSERT_EQ(tiles->size(), roots.size());
    for (size_t k = 0; k < roots.size(); ++k) {
        codegen::Options cut;
        cut.root = shared.roots[k];
        const auto alone = rendertest::renderer().render(generated(g, cut), g.preview, settings, &error);
        ASSERT_TRUE(alone) << error;
        EXPECT_LT(largestDifference((*tiles)[k], *alone), kSameRounding) << "tile of " << shared.roots[k].node;
    }
}

// Mute, reroutes and bump's height function (organised_orange), textures (textured_material).
class PreviewRootsOfExample : public PreviewRoots, public testing::WithParamInterface<const char*> {};

TEST_P(PreviewRootsOfExample, EachRootIsItsCutGraphAndTheDefaultIsTheOutput) {
    graph::LoadResult loaded = graph::loadGraphFile(testing_support::examplesDir() / (std::string(GetParam()) + ".json"));
    ASSERT_TRUE(loaded.ok());
    expectRootsAreTheirCutGraphs(loaded.graph);
}

INSTANTIATE_TEST_SUITE_P(Examples, PreviewRootsOfExample, testing::Values("organised_orange", "textured_material"));

TEST_F(PreviewRoots, PerVertexShadingToo) {
    graph::Graph g = rendertest::graphFrom(R"({"id": "s", "type": "blinn_phong", "inputs": {"kd": [0.6, 0.3, 0.1]}},
        {"id": "tint", "type": "multiply", "inputs": {"a": {"link": "s.color"}, "b": [0.5, 1, 1]}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "tint.value"}}})",
                                           R"({"mesh": "sphere", "detail": "coarse"})");
    g.shading = graph::Shading::Vertex;
    expectRootsAreTheirCutGraphs(g);
}

// Tiles do not bleed into each other at MSAA: in an atlas of a white and a black node, each tile
// is that node's picture drawn alone.
TEST_F(PreviewRoots, EachTileIsItsRootDrawnAlone) {
    graph::Graph g = rendertest::graphFrom(R"({"id": "w", "type": "color", "inputs": {"value": [1, 1, 1]}},
        {"id": "k", "type": "color", "inputs": {"value": [0, 0, 0]}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "w.color"}}})",
                                           R"({"mesh": "cube", "background": [0, 0, 0]})");
    codegen::Options shared;
    shared.roots = {graph::Link{"w", "color"}, graph::Link{"k", "color"}};
    const codegen::Program program = generated(g, shared);
    render::RenderSettings settings;
    settings.width = settings.height = 16;
    std::string error;
    const std::vector<int> roots{1, 0, 1, 1, 0};
    const auto tiles = rendertest::renderer().renderTiles(program, g.preview, settings, roots, &error);
    ASSERT_TRUE(tiles) << error;
    ASSERT_EQ(tiles->size(), roots.size());
    for (size_t k = 0; k < roots.size(); ++k) {
        settings.previewRoot = roots[k];
        const auto alone = rendertest::renderer().render(program, g.preview, settings, &error);
        ASSERT_TRUE(alone) << error;
        EXPECT_EQ((*tiles)[k].pixels, alone->pixels) << "tile " << k;
    }
}

// Ctrl+Shift+click in the editor: the graph viewing a node output draws that output as the cut
// program (Options::root) does, compiled and evaluated alike: a float as grey (the noise), a vec3
// (bump's normal, read through a reroute), a muted node's passed-through value, a vec2.
TEST_F(PreviewRoots, ViewingANodeOutputDrawsItAsTheCutProgram) {
    graph::LoadResult loaded = graph::loadGraphFile(testing_support::examplesDir() / "organised_orange.json");
    ASSERT_TRUE(loaded.ok());
    const graph::Graph& g = loaded.graph;
    render::RenderSettings settings;
    settings.width = settings.height = 48;
    for (const graph::Link& viewed : {graph::Link{"n", "value"}, graph::Link{"bent", "out"}, graph::Link{"tint", "value"},
                                      graph::Link{"uv", "uv"}}) {
        std::string why, error;
        const std::optional<graph::Graph> shown = graph::viewingOutput(g, graph::NodeRegistry::builtin(), viewed, &why);
        ASSERT_TRUE(shown) << why;
        const auto picture = rendertest::renderer().render(generated(*shown, {}), shown->preview, settings, &error);
        ASSERT_TRUE(picture) << error;
        codegen::Options cut;
        cut.root = viewed;
        const auto alone = rendertest::renderer().render(generated(g, cut), g.preview, settings, &error);
        ASSERT_TRUE(alone) << error;
        EXPECT_LT(largestDifference(*picture, *alone), kSameRounding) << viewed.node << "." << viewed.output;
        const rendertest::Parity parity = rendertest::evaluatorParity(*shown, 48);
        EXPECT_TRUE(parity.fallback.empty()) << parity.fallback;
        EXPECT_GT(parity.compared, 48 * 48 / 10) << "the mesh covers some of the image";
        EXPECT_EQ(parity.differing, 0) << viewed.node << ": " << parity.differing << " of " << parity.compared << " pixels, by up to "
                                       << parity.worst;
    }
}

}  // namespace
