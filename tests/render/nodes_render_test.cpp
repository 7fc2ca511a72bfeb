// The lecture's nodes checked through Mesa against independent answers: Gooch against its formula
// on a ray-traced sphere, reflect and refract by their formulas, the number of toon bands, the
// outline ring's width, checker anti-aliasing.
#include <cmath>
#include <functional>
#include <set>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "codegen/pass_plan.h"
#include "graph/node_registry.h"
#include "graph/validate.h"
#include "render/camera.h"
#include "tests/render/evaluator_parity.h"
#include "tests/render/gl_fixture.h"
#include "tests/render/graph_render.h"
#include "tests/support/test_paths.h"

namespace {

using rendertest::graphFrom;
using rendertest::renderGraph;

class Nodes : public rendertest::GlTest {};

const char* kLitSphere = R"({"mesh": "sphere", "camera": {"yaw": 0, "pitch": 0, "distance": 3, "fov": 45},
    "lights": [{"type": "directional", "direction": [-1, -0.5, -0.6], "color": [1, 1, 1], "intensity": 1}],
    "background": [0, 0, 0]})";

struct SphereComparison {
    int compared = 0;
    double worst = 0;  // the largest channel difference
};

// Every 6th pixel of `image` (size x size) that sees the ray-traced unit sphere, against
// `expected` of the sphere's world-space point there.
SphereComparison compareOnSphere(const render::Image& image, const graph::Camera& camera, int size,
                                 const std::function<glm::dvec3(const glm::dvec3&)>& expected) {
    SphereComparison c;
    for (int y = 3; y < size; y += 6)
        for (int x = 3; x < size; x += 6) {
            const auto p = rendertest::spherePoint(camera, x, y, size);
            if (!p) continue;
            const glm::dvec3 want = expected(*p);
            for (int k = 0; k < 3; ++k) c.worst = std::max(c.worst, std::fabs(image.at(x, y)[k] - want[k]));
            ++c.compared;
        }
    return c;
}

TEST_F(Nodes, GoochMatchesTheFormulaOf1998) {
    const graph::Graph g = graphFrom(R"({"id": "g", "type": "gooch", "inputs": {"kd": [0.8, 0.2, 0.1], "cool": [0, 0, 0.55],
        "warm": [0.3, 0.3, 0], "alpha": 0.25, "beta": 0.5}}, {"id": "out", "type": "output", "inputs": {"color": {"link": "g.color"}}})",
                                     kLitSphere);
    const int size = 96;
    auto image = renderGraph(g, size);
    ASSERT_TRUE(image);
    const glm::dvec3 kd(0.8, 0.2, 0.1), kCool = glm::dvec3(0, 0, 0.55) + 0.25 * kd, kWarm = glm::dvec3(0.3, 0.3, 0) + 0.5 * kd;
    const glm::dvec3 toLight = glm::normalize(glm::dvec3(1, 0.5, 0.6));
    const SphereComparison c = compareOnSphere(*image, g.preview.camera, size, [&](const glm::dvec3& p) {
        const double t = (1 + glm::dot(glm::normalize(p), toLight)) / 2;
        return glm::mix(kCool, kWarm, t);
    });
    EXPECT_GT(c.compared, 100);
    EXPECT_LT(c.worst, 0.01);
}

// reflect and refract of the view ray on a ray-traced sphere against GLSL's formulas done here:
// R = I - 2 (N.I) N; T = eta I - (eta N.I + sqrt(k)) N with k = 1 - eta^2 (1 - (N.I)^2), zero if k < 0.
TEST_F(Nodes, ReflectAndRefractTheViewRayByTheirFormulas) {
    for (const bool refraction : {false, true}) {
        SCOPED_TRACE(refraction ? "refract" : "reflect");
        const std::string direction = refraction ? R"({"id": "d", "type": "refract", "inputs": {"eta": 0.75}})"
                                                 : R"({"id": "d", "type": "reflect"})";
        // Shown as d * 0.5 + 0.5, so every direction is a colour in [0, 1].
        const graph::Graph g = graphFrom(direction + R"(,
            {"id": "half", "type": "multiply", "inputs": {"a": {"link": "d.value"}, "b": 0.5}},
            {"id": "shown", "type": "add", "inputs": {"a": {"link": "half.value"}, "b": 0.5}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "shown.value"}}})",
                                         kLitSphere);
        const int size = 96;
        auto image = renderGraph(g, size);
        ASSERT_TRUE(image);
        const SphereComparison c = compareOnSphere(*image, g.preview.camera, size, [&](const glm::dvec3& p) {
            // Eye space at yaw 0, pitch 0: the world shifted by the camera distance along -Z.
            const glm::dvec3 n = glm::normalize(p);
            const glm::dvec3 i = glm::normalize(p - glm::dvec3(0, 0, g.preview.camera.distance));
            const double ni = glm::dot(n, i), eta = 0.75, k = 1 - eta * eta * (1 - ni * ni);
            const glm::dvec3 direction = !refraction ? i - 2 * ni * n
                                         : k < 0     ? glm::dvec3(0)
                                                     : eta * i - (eta * ni + std::sqrt(k)) * n;
            return 0.5 * direction + 0.5;
        });
        EXPECT_GT(c.compared, 100);
        EXPECT_LT(c.worst, 0.01);
    }
}

TEST_F(Nodes, ToonShowsExactlyBandsShades) {
    for (int bands : {2, 3, 5}) {
        const graph::Graph g = graphFrom(R"({"id": "t", "type": "toon", "inputs": {"color": [1, 0.5, 0.25], "bands": )" +
                                             std::to_string(bands) + R"(, "spec_threshold": 2}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "t.color"}}})",
                                         kLitSphere);
        auto image = renderGraph(g, 128, 1);
        ASSERT_TRUE(image);
        std::set<float> shades;
        for (int y = 0; y < 128; ++y)
            for (int x = 0; x < 128; ++x)
                if (image->at(x, y)[0] > 0) shades.insert(image->at(x, y)[0]);  // the background is black
        EXPECT_EQ(shades.size(), static_cast<size_t>(bands)) << "bands = " << bands;
    }
}

// Width in pixels of the outline along the middle row, from the sphere's left edge inwards.
int outlineWidth(double threshold, bool* centreIsInside) {
    const graph::Graph g = graphFrom(R"({"id": "o", "type": "outline", "inputs": {"color": [0, 1, 0], "outline_color": [1, 0, 0],
        "threshold": )" + std::to_string(threshold) + R"(}}, {"id": "out", "type": "output", "inputs": {"color": {"link": "o.color"}}})",
                                     kLitSphere);
    auto image = renderGraph(g, 160, 1);
    if (!image) return -1;
    const int y = 80;
    int x = 0, width = 0;
    while (x < 160 && image->at(x, y)[0] == 0 && image->at(x, y)[1] == 0) ++x;  // background
    while (x < 160 && image->at(x, y)[0] == 1) ++x, ++width;
    *centreIsInside = image->at(80, 80)[1] == 1 && image->at(80, 80)[0] == 0;
    return width;
}

TEST_F(Nodes, OutlineRingAtTheSilhouetteGrowsWithTheThreshold) {
    bool centre1 = false, centre2 = false, centre3 = false;
    const int thin = outlineWidth(0.15, &centre1), medium = outlineWidth(0.3, &centre2), wide = outlineWidth(0.6, &centre3);
    EXPECT_GT(thin, 0);
    EXPECT_GT(medium, thin);
    EXPECT_GT(wide, medium);
    EXPECT_TRUE(centre1 && centre2 && centre3) << "no outline where the normal faces the viewer";
    // Seen from far, |N.V| = sqrt(1 - r^2) at radius fraction r: the ring starts at r = sqrt(1 - t^2).
    // At distance 3 the sphere's radius on screen is about 43 pixels of 160.
    const double radius = 160 / 2 / std::tan(22.5 * 3.14159265 / 180) * (1 / std::sqrt(8.0));
    EXPECT_NEAR(wide, radius * (1 - std::sqrt(1 - 0.36)), radius * 0.08);
}

// Mean and variance of the red channel over the four floor rows at the horizon, where a
// checker square is far smaller than a pixel.
std::pair<double, double> horizonStatistics(double antialias) {
    const graph::Graph g = graphFrom(R"({"id": "c", "type": "checker", "inputs": {"scale": 64, "color_a": [1, 1, 1], "color_b": [0, 0, 0],
        "antialias": )" + std::to_string(antialias) + R"(}}, {"id": "out", "type": "output", "inputs": {"color": {"link": "c.color"}}})",
                                     R"({"mesh": "plane", "camera": {"yaw": 0, "pitch": 8, "distance": 2.2, "fov": 50},
        "model": {"scale": [8, 8, 1], "rotation": [-90, 0, 0]}, "background": [0.5, 0.5, 0.5]})");
    auto image = renderGraph(g, 128, 1);
    if (!image) return {0, 0};
    // Find the first floor row below the horizon (background is exactly 0.5 in every channel).
    int top = 0;
    while (top < 128 && image->at(64, top)[1] == 0.5f) ++top;
    double sum = 0, squares = 0;
    int count = 0;
    for (int y = top + 1; y < top + 5 && y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            const double v = image->at(x, y)[0];
            sum += v;
            squares += v * v;
            ++count;
        }
    const double mean = sum / count;
    return {mean, squares / count - mean * mean};
}

TEST_F(Nodes, AntiAliasedCheckerAveragesToGreyAtAGrazingAngle) {
    const auto [aaMean, aaVariance] = horizonStatistics(1);
    const auto [rawMean, rawVariance] = horizonStatistics(0);
    EXPECT_NEAR(aaMean, 0.5, 0.05);
    EXPECT_LT(aaVariance, 0.01) << "box-filtered: nearly uniform grey near the horizon";
    EXPECT_GT(rawVariance, 0.15) << "point-sampled: moire, pixels still black or white";
    std::printf("checker near the horizon: anti-aliased mean %.3f variance %.4f; aliased mean %.3f variance %.4f\n", aaMean,
                aaVariance, rawMean, rawVariance);
}

}  // namespace

namespace {

// Where GLSL leaves a result undefined, the math nodes' rules give the same value in the compiled
// program and in the evaluator, also where the compiler can see the operand (a vec2 widened to a
// vec3 pads z with 0.0): a zero divisor gives 0 (remap with an empty input range out_min, bump with
// a step of 0 the normal unbumped), power and normalize as shaders/lib/safe_math.glsl says.
TEST_F(Nodes, UndefinedArithmeticGivesTheSameValueInBothPaths) {
    const char* plane = R"({"mesh": "plane", "camera": {"yaw": 0, "pitch": 0, "distance": 2.5, "fov": 45}})";
    struct Case {
        const char* nodes;
        glm::dvec3 want;  // at the centre, where the texture coordinate is about (0.5, 0.5)
    };
    const Case cases[] = {
        {R"({"id": "t", "type": "texcoord"},
            {"id": "d", "type": "divide", "inputs": {"a": [-1, 1, -86], "b": {"link": "t.uv"}}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "d.value"}}})",
         {-2.0, 2.0, 0.0}},
        {R"({"id": "d", "type": "divide", "inputs": {"a": [1, 1, -1], "b": [0, 2, 0]}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "d.value"}}})",
         {0.0, 0.5, 0.0}},
        {R"({"id": "t", "type": "texcoord"},
            {"id": "r", "type": "remap", "inputs": {"x": {"link": "t.uv"}, "in_min": 0.5, "in_max": 0.5,
             "out_min": 0.25, "out_max": 0.75}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "r.value"}}})",
         {0.25, 0.25, 0.0}},
        // a negative base to a whole power keeps its sign, to a fractional one 0; 0 to a negative power 0
        {R"({"id": "p", "type": "power", "inputs": {"a": [-2, -2, 0], "b": [3, 0.5, -1]}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "p.value"}}})",
         {-8.0, 0.0, 0.0}},
        // a zero vector normalised (here the z a vec2 widened to a vec3 pads with 0) stays zero
        {R"({"id": "t", "type": "texcoord"}, {"id": "s", "type": "split", "inputs": {"v": {"link": "t.uv"}}},
            {"id": "z", "type": "normalize", "inputs": {"x": {"link": "s.z"}}},
            {"id": "n", "type": "normalize", "inputs": {"x": [0, 0, 0]}},
            {"id": "ny", "type": "split", "inputs": {"v": {"link": "n.value"}}},
            {"id": "c", "type": "combine", "inputs": {"x": {"link": "z.value"}, "y": {"link": "ny.y"}, "z": 0.5}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "c.value"}}})",
         {0.0, 0.0, 0.5}},
        // bump's step of 0 differentiates nothing: the plane's normal, facing the eye, unbumped
        {R"({"id": "t", "type": "texcoord"}, {"id": "h", "type": "length", "inputs": {"x": {"link": "t.uv"}}},
            {"id": "b", "type": "bump", "inputs": {"height": {"link": "h.value"}, "delta": 0}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "b.normal"}}})",
         {0.0, 0.0, 1.0}},
    };
    const int size = 48;  // the parity test's: neighbouring pixels a small step apart on the plane
    render::RenderSettings settings;
    settings.width = settings.height = size;
    settings.samples = 1;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.nodes);
        const graph::Graph g = graphFrom(c.nodes, plane);
        const auto compiled = renderGraph(g, size);
        ASSERT_TRUE(compiled);
        const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin());
        ASSERT_TRUE(planned.ok()) << planned.fallback;
        std::string error;
        const auto evaluated = rendertest::evaluator().render(planned.plan, graph::scenePreview(g), settings, &error);
        ASSERT_TRUE(evaluated) << error;
        for (const render::Image* image : {&*compiled, &*evaluated}) {
            const auto centre = image->at(size / 2, size / 2);
            const char* path = image == &*compiled ? "compiled program" : "evaluator";
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(centre[k], c.want[k], 0.15) << path << ", channel " << k;
            for (int k = 0; k < 3; ++k) {
                if (c.want[k] == 0.0) {
                    EXPECT_EQ(centre[k], 0.0f) << path << ", channel " << k << " exactly";
                }
            }
        }
        const rendertest::Parity parity = rendertest::evaluatorParity(g, size);
        EXPECT_GT(parity.compared, 0);
        EXPECT_EQ(parity.differing, 0) << "by up to " << parity.worst;
    }
}

// Every node type, each output previewed, in both stages: Mesa compiles and links what glslang accepted.
class EveryNodeTypeOnTheDriver : public rendertest::GlTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(EveryNodeTypeOnTheDriver, CompilesAndLinks) {
    const graph::NodeRegistry& registry = graph::NodeRegistry::builtin();
    const graph::NodeDefinition* def = registry.find(GetParam());
    ASSERT_NE(def, nullptr);
    for (const auto shading : {graph::Shading::Fragment, graph::Shading::Vertex}) {
        graph::Graph g;
        g.shading = shading;
        graph::Node n;
        n.id = "n";
        n.type = def->type;
        if (def->findSetting("file")) n.setSetting("file", (testing_support::examplesDir() / "textures/checker.png").string());
        g.nodes.push_back(n);
        std::vector<std::optional<graph::Link>> roots;
        for (const auto& out : def->outputs) roots.push_back(graph::Link{"n", out.name});
        if (def->isOutput) roots.push_back(std::nullopt);
        for (const auto& root : roots) {
            codegen::Options options;
            options.root = root;
            codegen::Result r = codegen::generate(g, registry, options);
            ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
            render::ProgramError error;
            EXPECT_NE(rendertest::renderer().programs().get(r.program, &error), 0u)
                << def->type << (root ? "." + root->output : "") << (shading == graph::Shading::Vertex ? " per vertex" : "")
                << ": " << error.summary();
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Driver, EveryNodeTypeOnTheDriver, ::testing::ValuesIn(graph::NodeRegistry::builtin().typeNames()));

}  // namespace
