#include "tests/render/evaluator_parity.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "codegen/pass_plan.h"
#include "graph/groups.h"
#include "graph/validate.h"
#include "render/evaluator.h"
#include "tests/render/graph_render.h"

namespace rendertest {

render::Evaluator& evaluator() {
    static render::Evaluator e(renderer());
    return e;
}

namespace {

// Silhouettes (the compiled draw's 2x2 quads extrapolate the texture coordinate past the edge, the
// evaluator's neighbours are background), seams and creases (the coordinate or the surface jumps
// between neighbours, and a texture's level of detail comes from those differences) are left out.
std::vector<bool> comparable(const render::Image& position, const render::Image& texcoord) {
    std::vector<bool> mask(static_cast<size_t>(position.width * position.height), false);
    for (int y = 1; y + 1 < position.height; ++y)
        for (int x = 1; x + 1 < position.width; ++x) {
            bool ok = true;
            const auto p = position.at(x, y);
            const auto t = texcoord.at(x, y);
            for (int dy = -1; dy <= 1 && ok; ++dy)
                for (int dx = -1; dx <= 1 && ok; ++dx) {
                    const auto q = position.at(x + dx, y + dy);
                    const auto u = texcoord.at(x + dx, y + dy);
                    ok = q[3] > 0.5f && std::fabs(u[0] - t[0]) < 0.1f && std::fabs(u[1] - t[1]) < 0.1f &&
                         std::fabs(q[0] - p[0]) + std::fabs(q[1] - p[1]) + std::fabs(q[2] - p[2]) < 0.2f;
                }
            mask[static_cast<size_t>(y * position.width + x)] = ok;
        }
    return mask;
}

}  // namespace

std::vector<bool> comparablePixels(render::Evaluator& e) {
    return comparable(e.readGBuffer(render::GBufferTarget::Position), e.readGBuffer(render::GBufferTarget::Texcoord));
}

Parity evaluatorParity(const graph::Graph& g, int size, bool ownPrograms) {
    Parity parity;
    const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin());
    for (const graph::Diagnostic& d : planned.diagnostics) EXPECT_NE(d.severity, graph::Severity::Error) << d.format();
    parity.fallback = planned.fallback;
    if (!planned.ok()) return parity;
    parity.passes = static_cast<int>(planned.plan.passes.size());

    render::RenderSettings settings;
    settings.width = settings.height = size;
    settings.samples = 1;
    settings.detail = g.preview.detail == "coarse" ? render::MeshDetail::Coarse : render::MeshDetail::Fine;
    const auto types = graph::registryWithGroups(g, graph::NodeRegistry::builtin());
    const codegen::Result compiled = codegen::generate(g, *types);
    EXPECT_TRUE(compiled.ok());
    std::string error;
    const auto expected = renderer().render(compiled.program, graph::scenePreview(g), settings, &error);
    EXPECT_TRUE(expected) << error;
    if (!expected) return parity;
    evaluator().takeUnbuilt();  // earlier tests' passes (a broken node's among them)
    for (int round = 0; round < (ownPrograms ? 2 : 1); ++round) {
        const auto evaluated = evaluator().render(planned.plan, graph::scenePreview(g), settings, &error);
        EXPECT_TRUE(evaluated) << error;
        if (!evaluated) return parity;
        EXPECT_EQ(evaluator().passesDrawn(), parity.passes);
        const std::vector<bool> mask = comparablePixels(evaluator());
        int compared = 0, differing = 0;
        double total = 0.0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                if (!mask[static_cast<size_t>(y * size + x)]) continue;
                const auto a = expected->at(x, y), b = evaluated->at(x, y);
                double d = 0.0;
                // As an image shows them (the golden images are 8-bit): values past [0, 1], where a
                // graph's arithmetic overflows, are the same white or black either way.
                for (int c = 0; c < 4; ++c)
                    d = std::max(d, std::fabs(std::clamp(static_cast<double>(a[c]), 0.0, 1.0) -
                                              std::clamp(static_cast<double>(b[c]), 0.0, 1.0)));
                ++compared;
                total += d;
                parity.worst = std::max(parity.worst, d);
                if (d > kSameRounding) ++differing;
            }
        parity.compared = compared;
        parity.differing = std::max(parity.differing, differing);
        parity.mean = std::max(parity.mean, compared ? total / compared : 0.0);
        for (const codegen::Pass& pass : evaluator().takeUnbuilt())
            EXPECT_TRUE(evaluator().buildOwnProgram(pass, graph::scenePreview(g), settings, &error)) << error;
    }
    return parity;
}

bool takesDerivatives(const graph::Graph& g) {
    auto derivative = [](const std::vector<graph::Node>& nodes) {
        return std::any_of(nodes.begin(), nodes.end(), [](const graph::Node& n) {
            return n.type == "checker" || n.type == "stripes" || n.type == "texture";
        });
    };
    return derivative(g.nodes) ||
           std::any_of(g.groups.begin(), g.groups.end(), [&](const graph::Group& gr) { return derivative(gr.nodes); });
}

}  // namespace rendertest
