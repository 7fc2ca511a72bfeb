// The environment node against the CPU: a mirror sphere shows the map's texel in the reflected
// direction (the procedural sky and a file written here), the map's rotation and intensity apply,
// no environment is black, and a file that cannot be read is an error naming it; the shading nodes'
// diffuse environment light against the white furnace and numerical integration, and the
// environment as the background along each pixel's ray.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "render/camera.h"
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


// A map of `width` x `width/2` texels of radiance(direction at the texel's centre).
render::Image mapOf(int width, const std::function<glm::vec3(const glm::vec3&)>& radiance) {
    render::Image map;
    map.width = width;
    map.height = width / 2;
    map.pixels.resize(static_cast<size_t>(map.width) * map.height * 4);
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            const glm::vec3 c = radiance(render::equirectDirection((x + 0.5f) / map.width, (y + 0.5f) / map.height));
            float* p = &map.pixels[(static_cast<size_t>(y) * map.width + x) * 4];
            p[0] = c.r;
            p[1] = c.g;
            p[2] = c.b;
            p[3] = 1;
        }
    return map;
}

void writeMap(const render::Image& map, const fs::path& file) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(file.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(file.string(), OIIO::ImageSpec(map.width, map.height, 4, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, map.pixels.data()));
    out->close();
}

// Irradiance over pi at unit normal n by summing the map's texels, each its radiance times
// max(n.w, 0) times its solid angle: the integral the harmonics approximate, done directly.
glm::dvec3 integratedDiffuse(const render::Image& map, const glm::vec3& n) {
    glm::dvec3 sum(0.0);
    const double pi = 3.14159265358979323846;
    for (int y = 0; y < map.height; ++y) {
        const double solidAngle = 2 * pi / map.width * (std::cos(pi * y / map.height) - std::cos(pi * (y + 1) / map.height));
        for (int x = 0; x < map.width; ++x) {
            const glm::vec3 w = render::equirectDirection((x + 0.5f) / map.width, (y + 0.5f) / map.height);
            const double c = std::max(0.0, double(glm::dot(n, w)));
            const auto t = map.at(x, y);
            sum += glm::dvec3(t[0], t[1], t[2]) * (c * solidAngle);
        }
    }
    return sum / pi;
}

// Unit directions spread over the sphere (a Fibonacci lattice).
std::vector<glm::vec3> directions(int count) {
    std::vector<glm::vec3> d;
    for (int k = 0; k < count; ++k) {
        const float y = 1 - 2 * (k + 0.5f) / count, r = std::sqrt(1 - y * y), phi = 2.39996323f * k;
        d.emplace_back(r * std::cos(phi), y, r * std::sin(phi));
    }
    return d;
}

// Eye space -> the map's frame for kFrontView (the view is no rotation) and the map's rotation.
glm::vec3 mapFrame(const glm::vec3& eye, double rotation) {
    const float a = glm::radians(static_cast<float>(-rotation));
    return {std::cos(a) * eye.x + std::sin(a) * eye.z, eye.y, -std::sin(a) * eye.x + std::cos(a) * eye.z};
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

// A radiance of degree 2 in the direction lies in the nine harmonics' span, so their irradiance is
// the integral's (up to the sum's own error); the procedural sky's sun does not, and nine
// coefficients miss a little of it.
TEST(EnvironmentHarmonics, IrradianceMatchesNumericalIntegrationPerDirection) {
    const render::Image quadratic = mapOf(256, [](const glm::vec3& d) {
        return glm::vec3(0.6f + 0.3f * d.y + 0.2f * d.x * d.z, 0.5f + 0.25f * (d.x * d.x - d.y * d.y) - 0.2f * d.z,
                         0.7f + 0.1f * d.x + 0.2f * (3 * d.z * d.z - 1) * 0.5f);
    });
    const render::Image sky = render::makeProceduralSky();
    for (const auto* map : {&quadratic, &sky}) {
        SCOPED_TRACE(map == &sky ? "sky" : "quadratic");
        const auto diffuse = render::diffuseCoefficients(render::projectOntoSphericalHarmonics(*map));
        double worst = 0;
        for (const glm::vec3& n : directions(200)) {
            const glm::dvec3 want = integratedDiffuse(*map, n);
            const glm::vec3 got = render::diffuseLight(diffuse, n);
            for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(got[k] - want[k]) / want[k]);
        }
        EXPECT_LT(worst, map == &sky ? 0.03 : 0.002);  // measured: 1.8% and 0.003%
        std::printf("%s: worst relative difference %.5f\n", map == &sky ? "sky" : "quadratic", worst);
    }
}

// The white furnace: under a uniform radiance of 1 and no lights, a Lambert surface of albedo 1
// (and Phong and Blinn-Phong with no ambient and no highlight) reflects exactly 1 everywhere.
TEST_F(Environment, TheWhiteFurnaceGivesAnAlbedoOfOneExactlyOne) {
    const fs::path file = fs::path(SHADEGRAPH_TEST_OUTPUT_DIR) / "environment_test_white.exr";
    writeMap(mapOf(32, [](const glm::vec3&) { return glm::vec3(1.0f); }), file);
    for (const char* shading : {R"({"id": "s", "type": "lambert", "inputs": {"kd": [1, 1, 1]}})",
                                R"({"id": "s", "type": "phong", "inputs": {"kd": [1, 1, 1], "ks": [0, 0, 0], "ambient": [0, 0, 0]}})",
                                R"({"id": "s", "type": "blinn_phong", "inputs": {"kd": [1, 1, 1], "ks": [0, 0, 0], "ambient": [0, 0, 0]}})"}) {
        SCOPED_TRACE(shading);
        graph::Graph g = rendertest::graphFrom(std::string(shading) + R"(, {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}}})",
                                               kFrontView);
        g.preview.environment.enabled = true;
        g.preview.environment.file = file.string();
        g.preview.environment.rotation = 75;
        const int size = 64;
        const auto image = rendertest::renderGraph(g, size);
        ASSERT_TRUE(image);
        int covered = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                if (!rendertest::spherePoint(g.preview.camera, x, y, size)) continue;
                const auto p = image->at(x, y);
                for (int k = 0; k < 3; ++k) ASSERT_NEAR(p[k], 1.0f, 0.01f) << x << "," << y;
                ++covered;
            }
        EXPECT_GT(covered, 1000);
    }
}

// Lambert under the procedural sky, turned and scaled, shows the harmonics' irradiance at each
// pixel's sphere normal, as the CPU computes it; the node's `environment` input weighs it.
TEST_F(Environment, LambertUnderTheSkyShowsTheHarmonicsIrradianceAtTheNormal) {
    const auto diffuse = render::diffuseCoefficients(render::projectOntoSphericalHarmonics(render::makeProceduralSky()));
    for (const double weight : {1.0, 0.5}) {
        graph::Graph g = rendertest::graphFrom(
            R"({"id": "s", "type": "lambert", "inputs": {"kd": [1, 0.5, 0.25], "environment": )" + std::to_string(weight) +
                R"(}}, {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}}})",
            kFrontView);
        g.preview.environment.enabled = true;
        g.preview.environment.rotation = 40;
        g.preview.environment.intensity = 1.3;
        const int size = 96;
        const auto image = rendertest::renderGraph(g, size);
        ASSERT_TRUE(image);
        double worst = 0;
        int compared = 0;
        for (int y = 2; y < size; y += 4)
            for (int x = 2; x < size; x += 4) {
                const auto p = rendertest::spherePoint(g.preview.camera, x, y, size);
                if (!p) continue;
                const glm::vec3 want = render::diffuseLight(diffuse, mapFrame(glm::normalize(glm::vec3(*p)), 40)) *
                                       glm::vec3(1, 0.5f, 0.25f) * static_cast<float>(1.3 * weight);
                const auto got = image->at(x, y);
                for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(double(got[k]) - want[k]) / want[k]);
                ++compared;
            }
        EXPECT_GT(compared, 250);
        EXPECT_LT(worst, 0.01) << "weight " << weight;
    }
}

// Gooch counts the environment as one more light: under radiance only from above (uniform over
// the upper half), the luminance-weighted mean of (1 + N.w)/2 is (1 + N.y/2)/2 exactly. Toon
// bands the environment's diffuse light with the lights'.
TEST_F(Environment, GoochAndToonTakeTheEnvironmentsLight) {
    const fs::path sky = fs::path(SHADEGRAPH_TEST_OUTPUT_DIR) / "environment_test_upper.exr";
    writeMap(mapOf(256, [](const glm::vec3& d) { return glm::vec3(d.y > 0 ? 1.0f : 0.0f); }), sky);
    graph::Graph g = rendertest::graphFrom(
        R"({"id": "s", "type": "gooch", "inputs": {"kd": [0, 0, 0], "cool": [0, 0, 0], "warm": [1, 1, 1], "alpha": 0, "beta": 0}},
           {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}}})",
        kFrontView);
    g.preview.environment.enabled = true;
    g.preview.environment.file = sky.string();
    const int size = 64;
    const auto image = rendertest::renderGraph(g, size);
    ASSERT_TRUE(image);
    int compared = 0;
    for (int y = 2; y < size; y += 4)
        for (int x = 2; x < size; x += 4) {
            const auto p = rendertest::spherePoint(g.preview.camera, x, y, size);
            if (!p) continue;
            const float ny = static_cast<float>(glm::normalize(*p).y);
            EXPECT_NEAR(image->at(x, y)[0], 0.5f * (1 + 0.5f * ny), 0.01f) << x << "," << y;
            ++compared;
        }
    EXPECT_GT(compared, 100);

    // Radiance 0.6 everywhere: a diffuse light of 0.6 falls in band 2 of 4, so 3/4 of the colour.
    const fs::path grey = fs::path(SHADEGRAPH_TEST_OUTPUT_DIR) / "environment_test_grey.exr";
    writeMap(mapOf(32, [](const glm::vec3&) { return glm::vec3(0.6f); }), grey);
    graph::Graph toon = rendertest::graphFrom(
        R"({"id": "s", "type": "toon", "inputs": {"color": [1, 0.5, 0.2], "bands": 4, "spec_threshold": 2}},
           {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}}})",
        kFrontView);
    toon.preview.environment.enabled = true;
    toon.preview.environment.file = grey.string();
    const auto banded = rendertest::renderGraph(toon, size);
    ASSERT_TRUE(banded);
    const auto centre = banded->at(size / 2, size / 2);
    EXPECT_NEAR(centre[0], 0.75f, 1e-3f);
    EXPECT_NEAR(centre[1], 0.375f, 1e-3f);
    toon.preview.environment.enabled = false;
    const auto unlit = rendertest::renderGraph(toon, size);
    ASSERT_TRUE(unlit);
    EXPECT_NEAR(unlit->at(size / 2, size / 2)[0], 0.25f, 1e-3f) << "no environment, no light: the darkest band";
}

// With "background": the pixels the mesh leaves show the map along their view ray, turned and
// scaled like its light; without it, the flat colour.
TEST_F(Environment, TheBackgroundShowsTheMapAlongEachPixelsRay) {
    const fs::path file = fs::path(SHADEGRAPH_TEST_OUTPUT_DIR) / "environment_test_background.exr";
    const render::Image map = mapOf(64, [](const glm::vec3& d) {
        return glm::vec3(0.5f + 0.5f * d.x, 0.5f + 0.5f * d.y, 0.5f + 0.5f * std::sin(3 * d.z));
    });
    writeMap(map, file);
    graph::Graph g = rendertest::graphFrom(kMirror, kFrontView);
    g.preview.environment.enabled = true;
    g.preview.environment.file = file.string();
    g.preview.environment.rotation = 30;
    g.preview.environment.intensity = 0.8;
    g.preview.environment.background = true;
    const int size = 64;
    const auto image = rendertest::renderGraph(g, size);
    ASSERT_TRUE(image);
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(render::projectionMatrix(g.preview.camera, 1.0f)));
    double worst = 0;
    int compared = 0;
    for (int y = 0; y < size; y += 3)
        for (int x = 0; x < size; x += 3) {
            const glm::dvec4 far = inverse * glm::dvec4((x + 0.5) / size * 2 - 1, 1 - (y + 0.5) / size * 2, 1, 1);
            const glm::vec3 ray = glm::normalize(glm::vec3(glm::dvec3(far) / far.w));
            // Rays that pass the unit sphere by a margin (the mesh's silhouette is not the sphere's).
            const float b = ray.z * static_cast<float>(g.preview.camera.distance);
            if (b * b - static_cast<float>(g.preview.camera.distance * g.preview.camera.distance) + 1 > -0.1f) continue;
            const glm::vec3 d = mapFrame(ray, 30);
            if (render::equirectCoordinates(d).x < 0.03f || render::equirectCoordinates(d).x > 0.97f) continue;  // the seam
            const glm::vec3 want = bilinear(map, render::equirectCoordinates(d)) * 0.8f;
            const auto got = image->at(x, y);
            for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(double(got[k]) - want[k]));
            ++compared;
        }
    EXPECT_GT(compared, 150);
    EXPECT_LT(worst, 0.01);

    g.preview.environment.background = false;
    const auto flat = rendertest::renderGraph(g, size);
    ASSERT_TRUE(flat);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(flat->at(0, 0)[k], g.preview.background[k], 1e-6) << "the corner";
}

TEST_F(Environment, AFileThatCannotBeReadIsAnErrorNamingIt) {
    const fs::path file = fs::path(SHADEGRAPH_TEST_OUTPUT_DIR) / "environment_not_an_image.exr";
    std::ofstream(file) << "not an image";
    std::string error;
    EXPECT_FALSE(render::readEnvironmentFile(file, &error));
    EXPECT_NE(error.find("environment_not_an_image.exr"), std::string::npos) << error;
}

}  // namespace
