// Analytic checks of whole graphs (JSON -> GLSL -> pixels) against independent answers: the
// Blinn-Phong formula on a ray-traced sphere, Blinn's bump normal of a sine height field, the
// identities of strength-0 bump and flat normal maps, bump vs a baked normal map.
#include <cmath>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "render/camera.h"
#include "render/normal_bake.h"
#include "tests/render/gl_fixture.h"
#include "tests/render/graph_render.h"
#include "tests/support/test_paths.h"

namespace {

using rendertest::graphFrom;
using rendertest::renderGraph;

class Pipeline : public rendertest::GlTest {};

constexpr double kPi = 3.14159265358979323846;

TEST_F(Pipeline, BlinnPhongMatchesItsFormulaOnARayTracedSphere) {
    const std::string preview = R"({"mesh": "sphere", "camera": {"yaw": 0, "pitch": 0, "distance": 3, "fov": 45},
        "lights": [{"type": "directional", "direction": [-1, -1, -1], "color": [1, 1, 1], "intensity": 1}]})";
    const graph::Graph g = graphFrom(R"({"id": "s", "type": "blinn_phong", "inputs": {"kd": [0.6, 0.3, 0.1], "ks": [0.4, 0.4, 0.4],
        "shininess": 30, "ambient": [0, 0, 0]}}, {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}}})", preview);
    const int size = 128;
    auto image = renderGraph(g, size);
    ASSERT_TRUE(image);
    const glm::dvec3 eye(0, 0, 3), toLight = glm::normalize(glm::dvec3(1, 1, 1));
    int compared = 0;
    double worst = 0;
    for (int y = 4; y < size; y += 8)
        for (int x = 4; x < size; x += 8) {
            const auto hit = rendertest::spherePoint(g.preview.camera, x, y, size);
            if (!hit) continue;
            const glm::dvec3 p = *hit;
            const glm::dvec3 n = glm::normalize(p), v = glm::normalize(eye - p), h = glm::normalize(toLight + v);
            const double ndl = glm::dot(n, toLight);
            glm::dvec3 expected(0.0);
            if (ndl > 0) expected = glm::dvec3(0.6, 0.3, 0.1) * ndl + glm::dvec3(0.4) * std::pow(std::max(glm::dot(n, h), 0.0), 30.0);
            const auto got = image->at(x, y);
            for (int k = 0; k < 3; ++k) worst = std::max(worst, std::fabs(got[k] - expected[k]));
            ++compared;
        }
    EXPECT_GT(compared, 100);
    EXPECT_LT(worst, 0.02) << "largest difference from the CPU reference over " << compared << " pixels";
}

TEST_F(Pipeline, HighlightSitsWhereTheHalfVectorSays) {
    const std::string preview = R"({"mesh": "sphere", "camera": {"yaw": 0, "pitch": 0, "distance": 3, "fov": 45},
        "lights": [{"type": "directional", "direction": [-0.5, -1, -1], "color": [1, 1, 1], "intensity": 1}]})";
    const graph::Graph g = graphFrom(R"({"id": "s", "type": "blinn_phong", "inputs": {"kd": [0, 0, 0], "ks": [1, 1, 1],
        "shininess": 400, "ambient": [0, 0, 0]}}, {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}}})", preview);
    const int size = 256;
    auto image = renderGraph(g, size);
    ASSERT_TRUE(image);
    int bestX = 0, bestY = 0;
    float best = -1;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            if (image->at(x, y)[0] > best) {
                best = image->at(x, y)[0];
                bestX = x;
                bestY = y;
            }
    // Where n = normalize(L + V(p)) on the unit sphere: a fixed point, p = n.
    const glm::dvec3 eye(0, 0, 3), toLight = glm::normalize(glm::dvec3(0.5, 1, 1));
    glm::dvec3 n = glm::normalize(toLight + glm::dvec3(0, 0, 1));
    for (int i = 0; i < 100; ++i) n = glm::normalize(toLight + glm::normalize(eye - n));
    const glm::dvec4 clip = glm::dmat4(render::projectionMatrix(g.preview.camera, 1.0f)) * glm::dvec4(n - eye, 1.0);
    const double px = (clip.x / clip.w + 1) / 2 * size - 0.5, py = (1 - clip.y / clip.w) / 2 * size - 0.5;
    EXPECT_NEAR(bestX, px, 2.0);
    EXPECT_NEAR(bestY, py, 2.0);
    EXPECT_GT(best, 0.95f);
}

// Texture coordinates and the bump normal of b = A sin(2 pi k s), seen head-on on the plane.
struct SineBump {
    double amplitude = 0.01;
    double k = 3;
    std::string nodes(const std::string& output) const {
        return R"({"id": "uv", "type": "texcoord"}, {"id": "st", "type": "split", "inputs": {"v": {"link": "uv.uv"}}},
            {"id": "phase", "type": "multiply", "inputs": {"a": {"link": "st.x"}, "b": )" + std::to_string(2 * kPi * k) + R"(}},
            {"id": "wave", "type": "sin", "inputs": {"x": {"link": "phase.value"}}},
            {"id": "bump", "type": "bump", "inputs": {"height": {"link": "wave.value"}, "strength": )" + std::to_string(amplitude) + R"(}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": ")" + output + R"("}}})";
    }
};

const char* kHeadOnPlane = R"({"mesh": "plane", "camera": {"yaw": 0, "pitch": 0, "distance": 2.2, "fov": 45}})";

TEST_F(Pipeline, BumpNormalOfASineHeightFieldFollowsItsDerivative) {
    SineBump sine;
    const int size = 128;
    auto normals = renderGraph(graphFrom(sine.nodes("bump.normal"), kHeadOnPlane), size);
    auto coords = renderGraph(graphFrom(sine.nodes("uv.uv"), kHeadOnPlane), size);
    ASSERT_TRUE(normals && coords);
    int compared = 0, signChanges = 0;
    double worst = 0;
    float previous = 0;
    const int y = size / 2;
    for (int x = 0; x < size; ++x) {
        const auto st = coords->at(x, y);
        if (st[3] < 1.0f || st[0] <= 0.0f || st[0] >= 1.0f) continue;  // off the plane
        // Blinn with p_s = (2,0,0), p_t = (0,2,0), n = (0,0,1): n_bump = normalize(-2 b_s, 0, 4).
        const double bs = sine.amplitude * 2 * kPi * sine.k * std::cos(2 * kPi * sine.k * st[0]);
        const double expected = -bs / std::sqrt(bs * bs + 4.0);
        const float got = normals->at(x, y)[0];
        worst = std::max(worst, std::fabs(got - expected));
        if (compared > 0 && (got > 0) != (previous > 0)) ++signChanges;
        previous = got;
        EXPECT_NEAR(normals->at(x, y)[1], 0.0, 1e-3) << "b_t = 0: no tilt along y";
        ++compared;
    }
    EXPECT_GT(compared, 60);
    EXPECT_LT(worst, 2e-3);
    EXPECT_EQ(signChanges, 2 * 3) << "zero crossings of cos(2 pi k s) over s in [0, 1], k = 3";
}

TEST_F(Pipeline, BumpChangesTheSphereOnlyWhereTheHeightVaries) {
    // Height varies only in the band 0.4 < s < 0.6.
    const std::string shade = R"({"id": "shade", "type": "lambert", "inputs": {"normal": {"link": "bump.normal"}}},
                                 {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})";
    const std::string height = R"({"id": "uv", "type": "texcoord"}, {"id": "st", "type": "split", "inputs": {"v": {"link": "uv.uv"}}},
        {"id": "band", "type": "smoothstep", "inputs": {"edge0": 0.4, "edge1": 0.6, "x": {"link": "st.x"}}},
        {"id": "bump", "type": "bump", "inputs": {"height": {"link": "band.value"}, "strength": 0.05}},)";
    const std::string flat = R"({"id": "bump", "type": "bump"},)";
    const int size = 128;
    auto bumped = renderGraph(graphFrom(height + shade), size);
    auto smooth = renderGraph(graphFrom(flat + shade), size);
    auto coords = renderGraph(graphFrom(R"({"id": "uv", "type": "texcoord"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "uv.uv"}}})"), size);
    ASSERT_TRUE(bumped && smooth && coords);
    int changedInside = 0, inside = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double s = coords->at(x, y)[0];
            const bool differs = std::fabs(bumped->at(x, y)[0] - smooth->at(x, y)[0]) > 1e-4;
            if (s > 0.41 && s < 0.59) {
                ++inside;
                changedInside += differs;
            } else if (s < 0.39 || s > 0.61) {
                EXPECT_FALSE(differs) << "pixel " << x << "," << y << " at s = " << s << " is outside the band";
            }
        }
    EXPECT_GT(inside, 100);
    EXPECT_GT(changedInside, inside * 0.9);
}

// Two graphs that must render to identical pixels.
void expectIdentical(const std::string& a, const std::string& b, const std::string& preview = "") {
    auto first = renderGraph(graphFrom(a, preview), 96);
    auto second = renderGraph(graphFrom(b, preview), 96);
    ASSERT_TRUE(first && second);
    EXPECT_EQ(first->pixels, second->pixels);
}

TEST_F(Pipeline, BumpOfStrengthZeroIsExactlyTheUnbumpedNormal) {
    const std::string tail = R"({"id": "shade", "type": "blinn_phong", "inputs": {"normal": {"link": "bump.normal"}}},
                                {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})";
    expectIdentical(R"({"id": "uv", "type": "texcoord"}, {"id": "st", "type": "split", "inputs": {"v": {"link": "uv.uv"}}},
                       {"id": "w", "type": "sin", "inputs": {"x": {"link": "st.x"}}},
                       {"id": "bump", "type": "bump", "inputs": {"height": {"link": "w.value"}, "strength": 0}},)" + tail,
                    R"({"id": "shade", "type": "blinn_phong"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})");
}

TEST_F(Pipeline, FlatNormalMapRendersExactlyLikeNoMap) {
    expectIdentical(R"({"id": "nm", "type": "normal_map", "inputs": {"color": [0.5, 0.5, 1]}},
                       {"id": "shade", "type": "blinn_phong", "inputs": {"normal": {"link": "nm.normal"}}},
                       {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})",
                    R"({"id": "shade", "type": "blinn_phong"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})",
                    kHeadOnPlane);
}

TEST_F(Pipeline, BumpAndTheBakedNormalMapOfTheSameHeightAgree) {
    // examples/brick_wall.json shades with brick_normal.png, baked from brick_height.png with
    // `shadegraph bake-normal --strength 0.02`; brick_wall_bump.json bumps with the same height.
    rendertest::TempDir dir;
    const auto textures = testing_support::examplesDir() / "textures";
    std::string error;
    ASSERT_TRUE(render::bakeNormalMapFile((textures / "brick_height.png").string(), dir.file("baked.png"), 0.02, 2.0, &error)) << error;
    OIIO::ImageBuf committed((textures / "brick_normal.png").string()), fresh(dir.file("baked.png"));
    const auto same = OIIO::ImageBufAlgo::compare(committed, fresh, 1e-4f, 1e-4f);
    EXPECT_EQ(same.nfail, 0u) << "examples/textures/brick_normal.png is stale: re-bake it (examples/textures/README.md)";

    auto mapped = rendertest::renderGraphFile((testing_support::examplesDir() / "brick_wall.json").string(), 256, 1);
    auto bumped = rendertest::renderGraphFile((testing_support::examplesDir() / "brick_wall_bump.json").string(), 256, 1);
    ASSERT_TRUE(mapped && bumped);
    double squared = 0;
    for (size_t i = 0; i < mapped->pixels.size(); i += 4)
        for (int k = 0; k < 3; ++k) squared += std::pow(mapped->pixels[i + k] - bumped->pixels[i + k], 2);
    const double mse = squared / (mapped->pixels.size() / 4 * 3);
    const double psnr = 10 * std::log10(1.0 / mse);
    EXPECT_GT(psnr, 35.0) << "bump(height) and normal_map(bake-normal(height)) should agree";
    RecordProperty("psnr_db", std::to_string(psnr));
    std::printf("bump vs baked normal map: PSNR %.1f dB\n", psnr);
}

TEST_F(Pipeline, GouraudInterpolatesColoursPhongInterpolatesNormals) {
    // On a coarse sphere a tight highlight between vertices is lost per vertex, kept per fragment.
    const std::string nodes = R"({"id": "s", "type": "blinn_phong", "inputs": {"kd": [0, 0, 0], "ks": [1, 1, 1], "shininess": 300,
        "ambient": [0, 0, 0]}}, {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}}})";
    const std::string preview = R"({"mesh": "sphere", "detail": "coarse", "camera": {"yaw": 0, "pitch": 0, "distance": 3, "fov": 45},
        "lights": [{"type": "directional", "direction": [-0.3, -0.25, -1], "color": [1, 1, 1], "intensity": 1}]})";
    graph::Graph phong = graphFrom(nodes, preview);
    graph::Graph gouraud = phong;
    gouraud.shading = graph::Shading::Vertex;
    auto perFragment = renderGraph(phong, 128);
    auto perVertex = renderGraph(gouraud, 128);
    ASSERT_TRUE(perFragment && perVertex);
    float peakFragment = 0, peakVertex = 0;
    for (size_t i = 0; i < perFragment->pixels.size(); i += 4) {
        peakFragment = std::max(peakFragment, perFragment->pixels[i]);
        peakVertex = std::max(peakVertex, perVertex->pixels[i]);
    }
    EXPECT_GT(peakFragment, 0.9f);
    EXPECT_LT(peakVertex, peakFragment * 0.8f) << "the per-vertex highlight peak is missed between vertices";
}

}  // namespace

namespace {

class PipelineLarge : public rendertest::GlTest {};

TEST_F(PipelineLarge, PackedUniformsOfAThousandNodeChainReachTheShader) {
    // sin -> add -> multiply -> sin ...: 1,000 uniforms, more than plain uniforms allow, so packed.
    const int n = 1500;
    graph::Graph g;
    double expected = 0.0;
    for (int i = 0; i < n; ++i) {
        graph::Node node;
        node.id = "n" + std::to_string(i);
        const int kind = i % 3;
        node.type = kind == 0 ? "sin" : kind == 1 ? "add" : "multiply";
        const double b = kind == 1 ? 0.5 + i % 7 : 0.999;
        if (i > 0) node.setInput(kind == 0 ? "x" : "a", graph::Link{"n" + std::to_string(i - 1), "value"});
        if (kind != 0) node.setInput("b", graph::Value::scalar(b));
        expected = kind == 0 ? std::sin(i > 0 ? expected : 0.0) : kind == 1 ? expected + b : expected * b;
        g.nodes.push_back(node);
    }
    graph::Node out;
    out.id = "out";
    out.type = "output";
    out.setInput("color", graph::Link{"n" + std::to_string(n - 1), "value"});
    g.nodes.push_back(out);
    g.preview.background = {0, 0, 0};
    auto image = renderGraph(g, 16);
    ASSERT_TRUE(image);
    EXPECT_NEAR(image->at(8, 8)[0], expected, 2e-3) << "the chain's value, computed on the CPU";
}

}  // namespace

// Frames, reroutes and a muted node change no pixel: the organised orange is the bumpy orange
// with all three (its reroute feeds bump's height function, its muted tint would recolour it).
TEST_F(Pipeline, FramesReroutesAndMuteRenderAsTheGraphWithoutThem) {
    const auto organised = rendertest::renderGraphFile((testing_support::examplesDir() / "organised_orange.json").string(), 128, 1);
    const auto plain = rendertest::renderGraphFile((testing_support::examplesDir() / "bumpy_orange.json").string(), 128, 1);
    ASSERT_TRUE(organised && plain);
    EXPECT_EQ(organised->pixels, plain->pixels);
}
