// The whole pipeline, as the command line runs it, for render tests.
#include "tests/render/graph_render.h"

#include <cmath>

#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "graph/json_io.h"
#include "graph/validate.h"
#include "render/camera.h"

namespace rendertest {

render::Renderer& renderer() {
    static render::Renderer instance;
    return instance;
}

std::optional<render::Image> renderGraph(const graph::Graph& graph, int size, int samples) {
    codegen::Result generated = codegen::generate(graph, graph::NodeRegistry::builtin());
    if (!generated.ok()) {
        ADD_FAILURE() << generated.diagnostics[0].format();
        return std::nullopt;
    }
    render::RenderSettings settings;
    settings.width = settings.height = size;
    settings.samples = samples;
    settings.detail = graph.preview.detail == "coarse" ? render::MeshDetail::Coarse : render::MeshDetail::Fine;
    std::string error;
    auto image = renderer().render(generated.program, graph::scenePreview(graph), settings, &error);
    if (!image) ADD_FAILURE() << error << "\n" << generated.program.fragmentSource;
    return image;
}

std::optional<render::Image> renderGraphFile(const std::string& path, int size, int samples) {
    graph::LoadResult loaded = graph::loadGraphFile(path);
    if (!loaded.ok()) {
        ADD_FAILURE() << loaded.diagnostics[0].format();
        return std::nullopt;
    }
    auto problems = graph::validateGraph(loaded.graph, graph::NodeRegistry::builtin());
    if (!problems.empty()) {
        ADD_FAILURE() << problems[0].format();
        return std::nullopt;
    }
    return renderGraph(loaded.graph, size, samples);
}

std::optional<glm::dvec3> spherePoint(const graph::Camera& camera, int x, int y, int size) {
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(render::projectionMatrix(camera, 1.0f)));
    const glm::dvec4 p = inverse * glm::dvec4((x + 0.5) / size * 2 - 1, 1 - (y + 0.5) / size * 2, 1, 1);
    const glm::dvec3 d = glm::normalize(glm::dvec3(p) / p.w), eye(0, 0, camera.distance);
    const double b = glm::dot(d, eye), disc = b * b - glm::dot(eye, eye) + 1;
    if (disc < 0.05) return std::nullopt;
    return eye + d * (-b - std::sqrt(disc));
}

graph::Graph graphFrom(const std::string& nodes, const std::string& preview) {
    const std::string text = R"({"format": "shadegraph", "version": 1, )" +
                             (preview.empty() ? "" : "\"preview\": " + preview + ", ") + "\"nodes\": [" + nodes + "]}";
    graph::LoadResult r = graph::parseGraph(text);
    EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
    return r.graph;
}

}  // namespace rendertest
