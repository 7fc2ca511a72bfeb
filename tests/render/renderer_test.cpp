// Renderer on llvmpipe: analytic eye-space normals, the normal matrix under non-uniform scale, uniforms, MSAA, errors.
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "render/renderer.h"

namespace {

using rendertest::makeProgram;

class RenderRenderer : public rendertest::GlTest {};

// Eye-space normal, encoded into [0,1]; blue 0 cannot occur on a visible surface.
const char* kNormalShader =
    "void main() {\n"
    "    vec3 n = normalize(v_normal) * (gl_FrontFacing ? 1.0 : -1.0);\n"
    "    frag_color = vec4(n * 0.5 + 0.5, 1.0);\n"
    "}\n";

render::RenderSettings small(int samples = 1) {
    render::RenderSettings s;
    s.width = 64;
    s.height = 64;
    s.samples = samples;
    return s;
}

void expectPixel(const std::array<float, 4>& actual, const std::array<float, 3>& expected, float tolerance) {
    EXPECT_NEAR(actual[0], expected[0], tolerance);
    EXPECT_NEAR(actual[1], expected[1], tolerance);
    EXPECT_NEAR(actual[2], expected[2], tolerance);
}

TEST_F(RenderRenderer, EyeSpaceNormalsOfSphereAndPlane) {
    render::Renderer renderer;
    const codegen::Program program = makeProgram(kNormalShader);
    graph::Preview preview;
    preview.background = {0.25, 0.0, 0.0};
    std::string error;

    auto sphere = renderer.render(program, preview, small(), &error);
    ASSERT_TRUE(sphere) << error;
    ASSERT_EQ(sphere->width, 64);
    ASSERT_EQ(sphere->pixels.size(), 64u * 64u * 4u);
    // The pixel nearest the centre sees the sphere head on: normal (0, 0, 1).
    expectPixel(sphere->at(32, 32), {0.5f, 0.5f, 1.0f}, 0.02f);
    // Every pixel against a ray cast through its centre at the ideal sphere (eye space: centre
    // (0, 0, -3), radius 1); row 0 is the top. Rays grazing the silhouette see the polygon
    // rather than the sphere, so they are left out.
    const float tanHalf = std::tan(glm::radians(22.5f));
    int compared = 0;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            const glm::vec3 dir = glm::normalize(
                glm::vec3(((x + 0.5f) / 32.0f - 1.0f) * tanHalf, (1.0f - (y + 0.5f) / 32.0f) * tanHalf, -1.0f));
            const glm::vec3 centre(0, 0, -3);
            const float along = glm::dot(centre, dir);
            const float miss = glm::length(centre - along * dir);  // ray's closest approach
            if (miss > 1.0f) {
                expectPixel(sphere->at(x, y), {0.25f, 0.0f, 0.0f}, 0.0f);  // background, exactly
                continue;
            }
            if (miss > 0.95f) continue;
            const glm::vec3 n = (along - std::sqrt(1.0f - miss * miss)) * dir - centre;
            SCOPED_TRACE(testing::Message() << "pixel " << x << "," << y);
            expectPixel(sphere->at(x, y), {0.5f * n.x + 0.5f, 0.5f * n.y + 0.5f, 0.5f * n.z + 0.5f}, 0.01f);
            ++compared;
        }
    }
    EXPECT_GT(compared, 1500);

    preview.mesh = "plane";
    auto plane = renderer.render(program, preview, small(), &error);
    ASSERT_TRUE(plane) << error;
    expectPixel(plane->at(32, 32), {0.5f, 0.5f, 1.0f}, 1e-5f);

    // The camera yawed by 30 degrees about +Y sees the plane's +Z normal turned the other way.
    preview.camera.yaw = 30;
    auto turned = renderer.render(program, preview, small(), &error);
    ASSERT_TRUE(turned) << error;
    expectPixel(turned->at(32, 32), {0.5f - 0.25f, 0.5f, 0.5f + 0.5f * std::cos(glm::radians(30.0f))}, 1e-4f);

    // From behind, the front-facing flip turns the normal towards the viewer again.
    preview.camera.yaw = 180;
    auto back = renderer.render(program, preview, small(), &error);
    ASSERT_TRUE(back) << error;
    expectPixel(back->at(32, 32), {0.5f, 0.5f, 1.0f}, 1e-4f);
    EXPECT_EQ(renderer.programs().size(), 1u);
}

TEST_F(RenderRenderer, EveryMeshAndTheCoarseDetail) {
    render::Renderer renderer;
    const codegen::Program program = makeProgram(kNormalShader);
    graph::Preview preview;
    preview.background = {0, 0, 0};
    std::string error;

    preview.mesh = "cube";
    auto cube = renderer.render(program, preview, small(), &error);
    ASSERT_TRUE(cube) << error;
    expectPixel(cube->at(32, 32), {0.5f, 0.5f, 1.0f}, 1e-5f);  // the +Z face, flat

    preview.mesh = "torus";
    auto torus = renderer.render(program, preview, small(), &error);
    ASSERT_TRUE(torus) << error;
    expectPixel(torus->at(32, 32), {0, 0, 0}, 0.0f);  // the hole faces the camera
    // Over the tube's centre line (x = 1) the ray meets the tube's front head on.
    const int tube = 32 + static_cast<int>(std::lround(32.0 * 1.0 / (3.0 - render::kTorusMinorRadius) /
                                                        std::tan(glm::radians(22.5))));
    expectPixel(torus->at(tube, 32), {0.5f, 0.5f, 1.0f}, 0.05f);

    // The coarse sphere is visibly a polygon: its silhouette, inscribed in the circle, covers less.
    auto coverage = [](const render::Image& image) {
        int covered = 0;
        for (std::size_t i = 2; i < image.pixels.size(); i += 4) covered += image.pixels[i] > 0.0f;
        return covered;
    };
    preview.mesh = "sphere";
    auto fine = renderer.render(program, preview, small(), &error);
    ASSERT_TRUE(fine) << error;
    render::RenderSettings coarseSettings = small();
    coarseSettings.detail = render::MeshDetail::Coarse;
    auto coarse = renderer.render(program, preview, coarseSettings, &error);
    ASSERT_TRUE(coarse) << error;
    EXPECT_LT(coverage(*coarse), coverage(*fine) - 20);
}

// With non-uniform scale, normals carried by M^-T stay perpendicular to the surface (whose
// directions are dFdx/dFdy of the eye-space position); carried by M they do not. The second
// program is the control that shows the check can fail.
TEST_F(RenderRenderer, NormalMatrixKeepsNormalsPerpendicularUnderNonUniformScale) {
    const std::string body =
        "void main() {\n"
        "    vec3 n = normalize(v_normal);\n"
        "    frag_color = vec4(abs(dot(n, normalize(dFdx(v_position)))),\n"
        "                      abs(dot(n, normalize(dFdy(v_position)))), 1.0, 1.0);\n"
        "}\n";
    codegen::Program right = makeProgram(body);
    codegen::Program wrong = right;
    wrong.vertexSource = rendertest::vertexSource(330, "mat3(u_model_view) * a_normal");

    graph::Preview preview;
    preview.background = {0, 0, 0};
    preview.model.scale = {2.0, 0.5, 1.0};
    preview.model.rotation = {20, 30, 10};
    preview.camera.distance = 5;
    render::Renderer renderer;
    auto worstDot = [&](const codegen::Program& program) {
        std::string error;
        auto image = renderer.render(program, preview, small(), &error);
        EXPECT_TRUE(image) << error;
        float worst = 0.0f;
        int covered = 0;
        for (int y = 0; image && y < image->height; ++y) {
            for (int x = 0; x < image->width; ++x) {
                const auto p = image->at(x, y);
                if (p[2] != 1.0f) continue;  // background
                ++covered;
                worst = std::max({worst, p[0], p[1]});
            }
        }
        EXPECT_GT(covered, 200);
        return worst;
    };
    EXPECT_LT(worstDot(right), 0.1f);
    EXPECT_GT(worstDot(wrong), 0.3f);
}

TEST_F(RenderRenderer, UniformTableTimeAndMultisampling) {
    codegen::Program program = makeProgram(
        "uniform vec3 u_shade_kd;\n"
        "uniform float u_unused;  // optimised out: must be skipped silently\n"
        "void main() { frag_color = vec4(u_shade_kd, u_time); }\n");
    program.uniforms.push_back({"u_shade_kd", graph::ValueType::Vec3, {0.25f, 0.5f, 0.75f, 0.0f}, "shade", "kd"});
    program.uniforms.push_back({"u_unused", graph::ValueType::Float, {3.0f, 0, 0, 0}, "n", "x"});
    graph::Preview preview;
    preview.background = {0, 0, 0};
    render::Renderer renderer;
    renderer.setTime(0.5);
    std::string error;

    auto single = renderer.render(program, preview, small(1), &error);
    ASSERT_TRUE(single) << error;
    const auto centre = single->at(32, 32);
    EXPECT_EQ(centre[0], 0.25f);
    EXPECT_EQ(centre[1], 0.5f);
    EXPECT_EQ(centre[2], 0.75f);
    EXPECT_EQ(centre[3], 0.5f);
    bool anyPartial = false;
    for (std::size_t i = 0; i < single->pixels.size(); i += 4) {
        anyPartial |= single->pixels[i] != 0.0f && single->pixels[i] != 0.25f;
    }
    EXPECT_FALSE(anyPartial) << "one sample per pixel: every pixel is sphere or background";

    auto multi = renderer.render(program, preview, small(4), &error);
    ASSERT_TRUE(multi) << error;
    int partial = 0;
    for (std::size_t i = 0; i < multi->pixels.size(); i += 4) {
        partial += multi->pixels[i] > 0.0f && multi->pixels[i] < 0.25f;
    }
    EXPECT_GT(partial, 20) << "4x MSAA resolves the silhouette into partial coverage";
}

TEST_F(RenderRenderer, UnknownMeshAndBadSizeAreErrors) {
    render::Renderer renderer;
    const codegen::Program program = makeProgram("void main() { frag_color = vec4(1.0); }\n");
    graph::Preview preview;
    preview.mesh = "teapot";
    std::string error;
    EXPECT_FALSE(renderer.render(program, preview, small(), &error));
    EXPECT_NE(error.find("unknown mesh \"teapot\""), std::string::npos) << error;

    preview.mesh = "cube";
    render::RenderSettings zero = small();
    zero.width = 0;
    EXPECT_FALSE(renderer.render(program, preview, zero, &error));
    EXPECT_NE(error.find("render size"), std::string::npos) << error;
}

TEST_F(RenderRenderer, CompileErrorsReachTheCaller) {
    render::Renderer renderer;
    codegen::Program program = makeProgram("void main() { frag_color = vec4(oops); }\n");
    for (int line = 1; line <= 200; ++line) program.sourceMap.setLine(codegen::Stage::Fragment, line, "broken");
    std::string error;
    EXPECT_FALSE(renderer.render(program, graph::Preview{}, small(), &error));
    EXPECT_NE(error.find("node \"broken\": "), std::string::npos) << error;
}

}  // namespace
