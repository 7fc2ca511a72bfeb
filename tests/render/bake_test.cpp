// `shadegraph bake`'s drawing (codegen's Options::bake): each pixel is one texel of texture space,
// shaded at its centre; a checker's and a stripe pattern's bakes equal their closed forms per texel,
// the exact box-filtered average over the texel when anti-aliased.
#include <cmath>

#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "tests/render/gl_fixture.h"
#include "tests/render/graph_render.h"

namespace {

class Bake : public rendertest::GlTest {};

constexpr int kSize = 64;

std::optional<render::Image> bake(const graph::Graph& g, const std::string& node, const std::string& output) {
    codegen::Options options;
    options.root = graph::Link{node, output};
    options.bake = true;
    const codegen::Result generated = codegen::generate(g, graph::NodeRegistry::builtin(), options);
    EXPECT_TRUE(generated.ok()) << (generated.diagnostics.empty() ? "" : generated.diagnostics[0].format());
    if (!generated.ok()) return std::nullopt;
    graph::Preview preview = g.preview;
    preview.mesh = "plane";
    render::RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.samples = 1;
    settings.detail = render::MeshDetail::Coarse;
    std::string error;
    auto image = rendertest::renderer().render(generated.program, preview, settings, &error);
    EXPECT_TRUE(image) << error;
    return image;
}

// Texel (x, y) of a kSize bake (row 0 at the top) spans s in [x, x + 1] / kSize and t in
// [kSize - 1 - y, kSize - y] / kSize.
double s0(int x) { return static_cast<double>(x) / kSize; }
double t0(int y) { return static_cast<double>(kSize - 1 - y) / kSize; }
constexpr double kTexel = 1.0 / kSize;

// The checker's square wave (+1 on [0, 1), -1 on [1, 2), period 2) averaged over [a, b], or at
// the midpoint when not filtered.
double checkerWave(double a, double b, bool filtered) {
    auto integral = [](double x) { return 1.0 - std::abs(2.0 * (0.5 * x - std::floor(0.5 * x)) - 1.0); };
    if (!filtered) {
        const double m = 0.5 * (a + b);
        return (0.5 * m - std::floor(0.5 * m)) < 0.5 ? 1.0 : -1.0;
    }
    return (integral(b) - integral(a)) / (b - a);
}

TEST_F(Bake, ACheckerBakesToItsClosedFormPerTexel) {
    for (const double antialias : {0.0, 1.0}) {
        SCOPED_TRACE(antialias);
        const graph::Graph g = rendertest::graphFrom(
            R"({"id": "c", "type": "checker", "inputs": {"scale": 5, "color_a": [1, 0.5, 0], "color_b": [0, 0.25, 1], "antialias": )" +
            std::to_string(antialias) + R"(}}, {"id": "out", "type": "output", "inputs": {"color": {"link": "c.color"}}})");
        const auto image = bake(g, "c", "color");
        ASSERT_TRUE(image);
        ASSERT_EQ(image->width, kSize);
        double worst = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const double scale = 5.0;
                const double wave = checkerWave(s0(x) * scale, (s0(x) + kTexel) * scale, antialias > 0) *
                                    checkerWave(t0(y) * scale, (t0(y) + kTexel) * scale, antialias > 0);
                const double k = 0.5 + 0.5 * wave;  // mix(color_b, color_a, k)
                const std::array<double, 3> want{k, 0.25 + 0.25 * k, 1.0 - k};
                const auto got = image->at(x, y);
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(got[static_cast<size_t>(c)] - want[static_cast<size_t>(c)]));
            }
        EXPECT_LT(worst, 2e-4) << "the largest difference from the closed form";
    }
}

TEST_F(Bake, StripesBakeToTheirBoxFilteredClosedForm) {
    const graph::Graph g = rendertest::graphFrom(
        R"({"id": "s", "type": "stripes", "inputs": {"scale": 7, "width": 0.3, "color_a": [1, 1, 1], "color_b": [0, 0, 0]}},
           {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}}})");
    const auto image = bake(g, "s", "color");
    ASSERT_TRUE(image);
    auto integral = [](double x) { return std::floor(x) * 0.3 + std::min(x - std::floor(x), 0.3); };
    double worst = 0;
    for (int x = 0; x < kSize; ++x) {
        const double a = s0(x) * 7, b = (s0(x) + kTexel) * 7;
        const double want = (integral(b) - integral(a)) / (b - a);
        for (int y = 0; y < kSize; y += 9) worst = std::max(worst, static_cast<double>(std::abs(image->at(x, y)[0] - want)));
    }
    EXPECT_LT(worst, 2e-4);
}

TEST_F(Bake, TheTextureCoordinateOfEachTexelIsItsCentre) {
    const graph::Graph g = rendertest::graphFrom(
        R"({"id": "st", "type": "texcoord"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "st.uv"}}})");
    const auto image = bake(g, "st", "uv");
    ASSERT_TRUE(image);
    for (const auto& [x, y] : {std::pair{0, 0}, std::pair{kSize - 1, kSize - 1}, std::pair{17, 40}}) {
        EXPECT_NEAR(image->at(x, y)[0], s0(x) + 0.5 * kTexel, 1e-5) << x << "," << y;
        EXPECT_NEAR(image->at(x, y)[1], t0(y) + 0.5 * kTexel, 1e-5) << x << "," << y << ": row 0 is the top, t near 1";
    }
}

}  // namespace
