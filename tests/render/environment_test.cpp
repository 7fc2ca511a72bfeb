// The environment node against the CPU: a mirror sphere shows the map's texel in the reflected
// direction (the procedural sky and a file written here), the map's rotation and intensity apply,
// no environment is black, and a file that cannot be read is an error naming it.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "render/environment_map.h"
#include "tests/render/gl_fixture.h"
#include "tests/render/graph_render.h"

namespace {

namespace fs = std::filesystem;

class Environment : public rendertest::GlTest {};

const char* kMirror = R"({"id": "env", "type": "environment"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "env.color"}}})";
const char* kFrontView = R"({"mesh": "sphere", "camera": {"yaw": 0, "pitch": 0, "distance": 3, "fov": 45}, "lights": []})";

// GL's bilinear lookup of level 0: s wraps, t is clamped to the edge texels.
glm::vec3 bilinear(const render::Image& map, glm::vec2 st) {
    const float x = st.x * map.width - 0.5f, y = st.y * map.height - 0.5f;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const float fx = x - x0, fy = y - y0;
    auto texel = [&](int i, int j) {
        i = ((i % map.width) + map.width) % map.width;
        j = std::clamp(j, 0, map.height - 1);
        const auto p = map.at(i, j);
        return glm::vec3(p[0], p[1], p[2]);
    };
    return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), fx), glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), fx), fy);
}

struct Comparison {
    int compared = 0;
    double worst = 0;
};

// Every 4th pixel of a front view of the mirror sphere against `map` looked up in the reflected
// direction turned by -rotation about +Y, times `intensity`. Pixels whose direction `nearAnEdge`
// says lies by a sharp feature of the map are left out: the mesh's interpolated normal is not the
// sphere's, so its reflected ray may land on the other side of it.
Comparison compareMirror(const graph::Graph& g, const render::Image& map, double rotation, double intensity,
                         const std::function<bool(const glm::vec3&)>& nearAnEdge) {
    const int size = 96;
    const auto image = rendertest::renderGraph(g, size);
    Comparison c;
    if (!image) return c;
    const float a = glm::radians(static_cast<float>(-rotation));
    for (int y = 2; y < size; y += 4)
        for (int x = 2; x < size; x += 4) {
            const auto p = rendertest::spherePoint(g.preview.camera, x, y, size);
            if (!p) continue;
            const glm::vec3 n = glm::normalize(glm::vec3(*p));
            const glm::vec3 i = glm::normalize(glm::vec3(*p) - glm::vec3(0, 0, static_cast<float>(g.preview.camera.distance)));
            const glm::vec3 r = glm::reflect(i, n);
            const glm::vec3 d(std::cos(a) * r.x + std::sin(a) * r.z, r.y, -std::sin(a) * r.x + std::cos(a) * r.z);
            if (nearAnEdge(d)) continue;
            const glm::vec3 want = bilinear(map, render::equirectCoordinates(d)) * static_cast<float>(intensity);
            const auto got = image->at(x, y);
            for (int k = 0; k < 3; ++k) c.worst = std::max(c.worst, std::abs(double(got[k]) - want[k]) / std::max(1.0, double(want[k])));
            ++c.compared;
        }
    return c;
}

// DESIGN.md's convention, independent of the code under test: the top row is straight up, the
// centre column looks along -Z, and +X is a quarter turn to its right.
TEST(EnvironmentMap, EquirectangularCoordinatesFollowTheDesign) {
    auto expectNear = [](glm::vec2 got, glm::vec2 want) {
        EXPECT_NEAR(got.x, want.x, 1e-6f);
        EXPECT_NEAR(got.y, want.y, 1e-6f);
    };
    expectNear(render::equirectCoordinates({0, 0, -1}), {0.5f, 0.5f});
    expectNear(render::equirectCoordinates({1, 0, 0}), {0.75f, 0.5f});
    expectNear(render::equirectCoordinates({-1, 0, 0}), {0.25f, 0.5f});
    EXPECT_NEAR(render::equirectCoordinates({0, 1, 0}).y, 0.0f, 1e-6f);
    EXPECT_NEAR(render::equirectCoordinates({0, -1, 0}).y, 1.0f, 1e-6f);
    for (const glm::vec3 d : {glm::vec3(0.3f, 0.5f, -0.8f), glm::vec3(-0.7f, -0.2f, 0.4f)}) {
        const glm::vec2 st = render::equirectCoordinates(d);
        EXPECT_LT(glm::distance(render::equirectDirection(st.x, st.y), glm::normalize(d)), 1e-5f);
    }
}

TEST_F(Environment, AMirrorSphereShowsTheProceduralSkyInTheReflectedDirection) {
    const render::Image sky = render::makeProceduralSky();
    for (const double rotation : {0.0, 90.0, -140.0}) {
        SCOPED_TRACE(rotation);
        graph::Graph g = rendertest::graphFrom(kMirror, kFrontView);
        g.preview.environment.enabled = true;
        g.preview.environment.rotation = rotation;
        g.preview.environment.intensity = 1.5;
        // The horizon and the sun are the sky's sharp features.
        const Comparison c = compareMirror(g, sky, rotation, 1.5, [](const glm::vec3& d) {
            return std::abs(d.y) < 0.08f || glm::dot(d, glm::normalize(glm::vec3(0.45f, 0.55f, 0.7f))) > 0.95f;
        });
        EXPECT_GT(c.compared, 250);
        // The mesh's facets bend the reflected ray a little from the ideal sphere's.
        EXPECT_LT(c.worst, 0.03);
    }
}

TEST_F(Environment, AFileMapIsLookedUpTheSameWayAndAPreviewWithoutOneIsBlack) {
    // A smooth map of distinct colours: red along s, green down t, blue a wave around.
    const fs::path file = fs::path(SHADEGRAPH_TEST_OUTPUT_DIR) / "environment_test_map.exr";
    render::Image map;
    map.width = 64;
    map.height = 32;
    map.pixels.resize(64 * 32 * 4);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) {
            float* p = &map.pixels[(y * 64 + x) * 4];
            p[0] = (x + 0.5f) / 64;
            p[1] = (y + 0.5f) / 32;
            p[2] = 0.5f + 0.5f * std::sin(6.2831853f * (x + 0.5f) / 64);
            p[3] = 1;
        }
    {
        std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(file.string());
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->open(file.string(), OIIO::ImageSpec(64, 32, 4, OIIO::TypeDesc::FLOAT)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, map.pixels.data()));
        out->close();
    }
    graph::Graph g = rendertest::graphFrom(kMirror, kFrontView);
    g.preview.environment.enabled = true;
    g.preview.environment.file = file.string();
    g.preview.environment.rotation = 30;
    // Red jumps from 1 to 0 across the map's seam (s = 0): its one sharp feature.
    const Comparison c = compareMirror(g, map, 30, 1.0, [](const glm::vec3& d) {
        const float s = render::equirectCoordinates(d).x;
        return s < 0.04f || s > 0.96f;
    });
    EXPECT_GT(c.compared, 200);
    EXPECT_LT(c.worst, 0.03);

    graph::Graph off = rendertest::graphFrom(kMirror, kFrontView);
    const auto black = rendertest::renderGraph(off, 32);
    ASSERT_TRUE(black);
    const auto centre = black->at(16, 16);
    EXPECT_EQ(centre[0] + centre[1] + centre[2], 0.0f) << "no environment in the preview: no light from it";
}

TEST_F(Environment, AFileThatCannotBeReadIsAnErrorNamingIt) {
    const fs::path file = fs::path(SHADEGRAPH_TEST_OUTPUT_DIR) / "environment_not_an_image.exr";
    std::ofstream(file) << "not an image";
    std::string error;
    EXPECT_FALSE(render::readEnvironmentFile(file, &error));
    EXPECT_NE(error.find("environment_not_an_image.exr"), std::string::npos) << error;
}

}  // namespace
