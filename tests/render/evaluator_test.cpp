// The live evaluator (codegen/pass_plan.h, render/evaluator.h) against the compiled program on
// every example: two independent paths to the same pixels (tests/render/evaluator_parity.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "codegen/pass_plan.h"
#include "graph/json_io.h"
#include "tests/render/evaluator_parity.h"
#include "tests/render/gl_fixture.h"
#include "tests/render/graph_render.h"
#include "tests/support/test_paths.h"

namespace {

constexpr int kSize = 128;

// Examples whose nodes take screen-space derivatives of a value where the mesh's triangles are a
// few pixels wide (stripes' antialiasing on the torus; an anisotropic lookup's footprint): the
// compiled draw's derivative is the pixel's own triangle's gradient (its 2x2 quad extrapolates
// that triangle), the evaluator's the difference to the neighbouring pixel, which may lie on
// another triangle. Bounded by design, not equal: on average under an 8-bit step. Measured at
// 128^2: candy_stripes 976 of 5,471 pixels, by up to 0.039; filter_anisotropic_16 1 of 8,688;
// glazed_vase (antialiased stripes on a mesh file) 149 of 3,822, by up to 0.034, none without
// the stripes' antialiasing.
bool derivativesDifferByDesign(const std::string& example) {
    return example == "candy_stripes.json" || example == "filter_anisotropic_16.json" || example == "glazed_vase.json";
}
constexpr double kDerivativeMean = 1.0 / 255.0;
constexpr double kDerivativeWorst = 0.05;
// A mipmapped texture on a mesh a few pixels thick: the evaluator's level of detail comes from
// differences of the (s, t) pass's values to neighbouring pixels, which on the knot's thin tube
// often lie on another turn of it or past its edge, so some texels come from another MIP level
// than the compiled draw's. Measured at 128^2 for textured_knot_under_sky: 1,014 of 2,123 pixels,
// on average 0.0154, the worst 0.72 (a check's light against its dark). What would mend it:
// passes that carry screen-space derivatives with their values.
bool textureLevelDiffersByDesign(const std::string& example) { return example == "textured_knot_under_sky.json"; }
constexpr double kTextureLevelMean = 0.02;

class EvaluatorExample : public rendertest::GlTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(EvaluatorExample, DrawsTheCompiledProgramsPixels) {
    const graph::LoadResult loaded = graph::loadGraphFile(testing_support::examplesDir() / GetParam());
    ASSERT_TRUE(loaded.ok()) << GetParam();
    const rendertest::Parity parity = rendertest::evaluatorParity(loaded.graph, kSize);
    if (loaded.graph.shading == graph::Shading::Vertex) {
        EXPECT_FALSE(parity.fallback.empty()) << "per-vertex shading is the compiled program's";
        return;
    }
    ASSERT_TRUE(parity.fallback.empty()) << parity.fallback;
    EXPECT_GT(parity.compared, kSize * kSize / 20) << "the mesh covers some of the image";
    if (derivativesDifferByDesign(GetParam())) {
        EXPECT_LT(parity.mean, kDerivativeMean);
        EXPECT_LT(parity.worst, kDerivativeWorst);
        return;
    }
    if (textureLevelDiffersByDesign(GetParam())) {
        EXPECT_LT(parity.mean, kTextureLevelMean);
        return;
    }
    EXPECT_EQ(parity.differing, 0) << parity.differing << " of " << parity.compared
                                   << " comparable pixels differ, by up to " << parity.worst << ", on average "
                                   << parity.mean << " (" << parity.passes << " passes)";
}

// A node's thumbnail on the way through the passes is its value as codegen's cut-at-node program
// shows it, box-filtered: against each cut program drawn at 4x the thumbnail's size at one sample
// and averaged over 4x4 blocks on the CPU, where every pixel of the block is comparable. A texture
// node's own value differs by up to 0.0054 in textured_material (its level of detail, by design).
class EvaluatorShowsNodes : public rendertest::GlTest {};

class EvaluatorThumbnails : public rendertest::GlTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(EvaluatorThumbnails, AreTheCutGraphsPicturesBoxFiltered) {
    constexpr int kThumbnail = 32, kScale = 4;
    const graph::LoadResult loaded = graph::loadGraphFile(testing_support::examplesDir() / GetParam());
    ASSERT_TRUE(loaded.ok());
    const graph::Graph& g = loaded.graph;
    std::vector<std::string> nodes;
    for (const graph::Node& n : g.nodes)
        if (n.type != "output") nodes.push_back(n.id);
    const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin(), nodes);
    ASSERT_TRUE(planned.ok()) << planned.fallback;
    EXPECT_EQ(planned.plan.shown.size(), nodes.size()) << "every node has a first output";
    render::EvaluatedThumbnails thumbnails;
    thumbnails.size = kThumbnail;
    thumbnails.nodes = nodes;
    render::RenderSettings settings;
    settings.width = settings.height = kThumbnail * kScale;
    settings.samples = 1;
    std::string error;
    ASSERT_TRUE(rendertest::evaluator().draw(planned.plan, g.preview, settings, &error, &thumbnails)) << error;
    const std::vector<bool> mask = rendertest::comparablePixels(rendertest::evaluator());
    ASSERT_EQ(thumbnails.images.size(), nodes.size());
    for (size_t k = 0; k < nodes.size(); ++k) {
        SCOPED_TRACE(nodes[k]);
        ASSERT_TRUE(thumbnails.images[k]);
        const graph::NodeDefinition* def = graph::NodeRegistry::builtin().resolve(*g.find(nodes[k]));
        codegen::Options cut;
        cut.root = graph::Link{nodes[k], def->outputs.front().name};
        const codegen::Result program = codegen::generate(g, graph::NodeRegistry::builtin(), cut);
        ASSERT_TRUE(program.ok());
        const auto full = rendertest::renderer().render(program.program, g.preview, settings, &error);
        ASSERT_TRUE(full) << error;
        int compared = 0;
        double worst = 0.0, total = 0.0;
        for (int y = 0; y < kThumbnail; ++y)
            for (int x = 0; x < kThumbnail; ++x) {
                bool ok = true;
                std::array<double, 3> sum{};
                for (int dy = 0; dy < kScale; ++dy)
                    for (int dx = 0; dx < kScale; ++dx) {
                        const int px = x * kScale + dx, py = y * kScale + dy;
                        ok = ok && mask[static_cast<size_t>(py * settings.width + px)];
                        const auto v = full->at(px, py);
                        for (int c = 0; c < 3; ++c) sum[c] += v[c] / (kScale * kScale);
                    }
                if (!ok) continue;
                ++compared;
                const auto t = thumbnails.images[k]->at(x, y);
                double d = 0.0;
                for (int c = 0; c < 3; ++c) d = std::max(d, std::fabs(sum[c] - t[c]));
                worst = std::max(worst, d);
                total += d;
            }
        EXPECT_GT(compared, 20);
        if (rendertest::takesDerivatives(g)) {  // a texture's level of detail, as above
            EXPECT_LT(total / compared, kDerivativeMean);
            EXPECT_LT(worst, kDerivativeWorst);
        } else {
            EXPECT_LT(worst, rendertest::kSameRounding) << compared << " pixels compared";
        }
    }
}

// A muted node or group instance passes a value on without a pass of its own (its linked input,
// its input's constant or context default such as the normal, a zero, as codegen's pass-through):
// each node of two examples muted in turn draws what the compiled program draws.
TEST_F(EvaluatorShowsNodes, EachNodeMutedInTurnDrawsTheCompiledProgramsPixels) {
    for (const char* file : {"bumpy_orange.json", "grouped_orange.json"}) {
        const graph::LoadResult loaded = graph::loadGraphFile(testing_support::examplesDir() / file);
        ASSERT_TRUE(loaded.ok());
        for (const graph::Node& node : loaded.graph.nodes) {
            if (node.type == "output") continue;
            SCOPED_TRACE(std::string(file) + ", " + node.id + " muted");
            graph::Graph g = loaded.graph;
            g.find(node.id)->mute = true;
            const rendertest::Parity parity = rendertest::evaluatorParity(g, 64, false);
            ASSERT_TRUE(parity.fallback.empty()) << parity.fallback;
            EXPECT_GT(parity.compared, 500);
            EXPECT_EQ(parity.differing, 0) << parity.differing << " of " << parity.compared << " pixels differ, by up to "
                                           << parity.worst;
        }
    }
}

// A constant typed into an input with a context default (the inspector's "set" on a normal or a
// texture coordinate) is read through a uniform bit in the generic programs, and passed on by a
// muted node: both draw what the compiled program draws, with the programs the evaluator finds
// (the generic ones where a pass's own is not built yet) and then with every pass's own.
TEST_F(EvaluatorShowsNodes, AConstantTypedIntoAContextInputDrawsTheCompiledProgramsPixels) {
    for (const char* typed : {R"("normal": [0.0, 0.6, 0.8])", R"("normal": [0.6, 0.0, 0.8])"}) {
        SCOPED_TRACE(typed);
        graph::Graph g = rendertest::graphFrom(std::string(R"(
            {"id": "n", "type": "noise", "inputs": {"scale": 12}},
            {"id": "pass", "type": "uv_transform", "inputs": {"uv": [0.3, 0.7]}},
            {"id": "flat", "type": "noise", "inputs": {"uv": {"link": "pass.uv"}, "scale": 12}},
            {"id": "dull", "type": "noise", "inputs": {"uv": [0.6, 0.2], "scale": 12}},
            {"id": "shine", "type": "multiply", "inputs": {"a": {"link": "dull.value"}, "b": 80}},
            {"id": "shade", "type": "blinn_phong", "inputs": {"kd": {"link": "n.value"}, "ks": {"link": "flat.value"},
                                                              "shininess": {"link": "shine.value"}, )") +
                                                     typed + R"(}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})");
        g.find("pass")->mute = true;
        const rendertest::Parity parity = rendertest::evaluatorParity(g, 64);
        ASSERT_TRUE(parity.fallback.empty()) << parity.fallback;
        EXPECT_GT(parity.compared, 500);
        EXPECT_EQ(parity.differing, 0) << parity.differing << " of " << parity.compared << " pixels differ, by up to "
                                       << parity.worst;
    }
}

// A custom node that feeds nothing and whose code the driver refuses: the preview's passes do not
// include it, so the picture comes; with its thumbnail asked for, the draw fails naming it.
TEST_F(EvaluatorShowsNodes, ABrokenNodeThatFeedsNothingSpoilsOnlyItsThumbnail) {
    const graph::Graph g = rendertest::graphFrom(R"(
        {"id": "c", "type": "checker", "inputs": {"scale": 4}},
        {"id": "broken", "type": "custom", "settings": {"code": "void broken(vec3 a, out vec3 r) { r = a + undefined_thing; }"},
         "inputs": {"a": {"link": "c.color"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "c.color"}}})");
    const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin(), {"c", "broken"});
    ASSERT_TRUE(planned.ok()) << planned.fallback;
    EXPECT_EQ(planned.plan.resultPasses, 2u);
    render::RenderSettings settings;
    settings.width = settings.height = 32;
    std::string error;
    EXPECT_TRUE(rendertest::evaluator().render(planned.plan, g.preview, settings, &error)) << error;
    EXPECT_EQ(rendertest::evaluator().passesDrawn(), 2);
    render::EvaluatedThumbnails thumbnails;
    thumbnails.size = 8;
    thumbnails.nodes = {"c", "broken"};
    EXPECT_FALSE(rendertest::evaluator().draw(planned.plan, g.preview, settings, &error, &thumbnails));
    EXPECT_NE(error.find("node \"broken\""), std::string::npos) << error;
}

// Issue 10's memory bound: intermediate values go back to the pool after their last reader, so a
// graph of 399 nodes (a balanced tree of adds over 200 noises, the most the editor evaluates)
// needs a handful of value textures at once, and the whole evaluator at a 512^2 preview stays far
// under 256 MB. The peak is the same at any size; drawn at 64^2 to keep the test quick.
TEST_F(EvaluatorShowsNodes, AWideGraphHoldsAFewValueTexturesAtOnce) {
    graph::Graph g;
    std::vector<std::string> level;
    for (int i = 0; i < 200; ++i) {
        graph::Node n;
        n.id = "n" + std::to_string(i);
        n.type = "noise";
        n.setInput("scale", graph::Value::scalar(1.0 + i));
        g.nodes.push_back(n);
        level.push_back(n.id);
    }
    for (int k = 0; level.size() > 1; ++k) {
        std::vector<std::string> next;
        for (size_t i = 0; i + 1 < level.size(); i += 2) {
            graph::Node add;
            add.id = "a" + std::to_string(k) + "_" + std::to_string(i / 2);
            add.type = "add";
            add.setInput("a", graph::Link{level[i], "value"});
            add.setInput("b", graph::Link{level[i + 1], "value"});
            g.nodes.push_back(add);
            next.push_back(add.id);
        }
        if (level.size() % 2) next.push_back(level.back());
        level = next;
    }
    graph::Node out;
    out.id = "out";
    out.type = "output";
    out.setInput("color", graph::Link{level.front(), "value"});
    g.nodes.push_back(out);
    ASSERT_EQ(g.nodes.size(), 400u);
    const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin());
    ASSERT_TRUE(planned.ok()) << planned.fallback;
    render::RenderSettings settings;
    settings.width = settings.height = 64;
    std::string error;
    ASSERT_TRUE(rendertest::evaluator().draw(planned.plan, g.preview, settings, &error)) << error;
    EXPECT_EQ(rendertest::evaluator().passesDrawn(), 400);
    // Depth first: a subtree's value waits for its sibling's, about log2(200) + 2 of them.
    EXPECT_LE(rendertest::evaluator().peakValueTextures(), 12u);
    const size_t bytes = rendertest::evaluator().peakBytes();
    const size_t at512 = bytes * (512 * 512) / (64 * 64);  // every texture scales with the pixels
    EXPECT_LT(at512, 256u << 20) << at512 / (1 << 20) << " MB";
    RecordProperty("peak_value_textures", static_cast<int>(rendertest::evaluator().peakValueTextures()));
    RecordProperty("megabytes_at_512", static_cast<int>(at512 >> 20));
}

INSTANTIATE_TEST_SUITE_P(Examples, EvaluatorThumbnails,
                         ::testing::Values("organised_orange.json", "textured_material.json", "marble.json"),
                         [](const auto& info) { return testing_support::testName(info.param); });

INSTANTIATE_TEST_SUITE_P(Examples, EvaluatorExample, ::testing::ValuesIn(testing_support::exampleFiles()),
                         [](const auto& info) { return testing_support::testName(info.param); });

}  // namespace
