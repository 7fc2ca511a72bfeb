// A mesh file in the whole pipeline: an OBJ cube written here renders like the built-in cube (bump
// mapping included, so dp/ds and dp/dt too), through the renderer and the live evaluator; a file
// changed on disk is read again; a missing one is an error naming it.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "codegen/pass_plan.h"
#include "gl_fixture.h"
#include "graph/node_registry.h"
#include "graph/validate.h"
#include "graph_render.h"
#include "render/evaluator.h"
#include "render/mesh.h"

namespace {

namespace fs = std::filesystem;

class RenderMeshFile : public rendertest::GlTest {};

void writeObj(const fs::path& file, const render::Mesh& mesh) {
    std::ofstream out(file);
    out.precision(9);
    for (const glm::vec3& p : mesh.positions) out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const glm::vec2& t : mesh.texcoords) out << "vt " << t.x << ' ' << t.y << '\n';
    for (const glm::vec3& n : mesh.normals) out << "vn " << n.x << ' ' << n.y << ' ' << n.z << '\n';
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        out << 'f';
        for (size_t k = 0; k < 3; ++k) {
            const unsigned v = mesh.indices[i + k] + 1;
            out << ' ' << v << '/' << v << '/' << v;
        }
        out << '\n';
    }
}

// The bumpy orange's shading: texture coordinates, dp/ds and dp/dt all show in the picture.
graph::Graph bumpyGraph(const std::string& mesh, double scale) {
    graph::Graph g = rendertest::graphFrom(
        R"({"id": "uv", "type": "uv_transform", "inputs": {"scale": [2, 1]}},
           {"id": "n", "type": "noise", "inputs": {"uv": {"link": "uv.uv"}, "scale": 12}},
           {"id": "bump", "type": "bump", "inputs": {"height": {"link": "n.value"}, "strength": 0.05}},
           {"id": "c", "type": "checker", "inputs": {"scale": 4}},
           {"id": "shade", "type": "blinn_phong", "inputs": {"kd": {"link": "c.color"}, "normal": {"link": "bump.normal"}}},
           {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})",
        R"({"camera": {"yaw": 35, "pitch": 25, "distance": 4.5}})");
    g.preview.mesh = mesh;
    g.preview.model.scale = {scale, scale, scale};
    return g;
}

// Pixels of `a` and `b` more than 1/512 apart.
int differing(const render::Image& a, const render::Image& b) {
    int count = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c)
                if (std::abs(a.at(x, y)[static_cast<size_t>(c)] - b.at(x, y)[static_cast<size_t>(c)]) > 1.0f / 512.0f) {
                    ++count;
                    break;
                }
    return count;
}

fs::path folder() {
    const fs::path dir = fs::path(SHADEGRAPH_TEST_OUTPUT_DIR) / "mesh_file_render";
    fs::create_directories(dir);
    return dir;
}

TEST_F(RenderMeshFile, AnObjCubeRendersLikeTheBuiltInCube) {
    const fs::path obj = folder() / "cube.obj";
    writeObj(obj, render::makeCube(16));
    // The file's cube is fitted into the unit sphere (scaled by 1 / sqrt(3)); the model scale
    // puts it back at the built-in cube's size.
    const auto builtIn = rendertest::renderGraph(bumpyGraph("cube", 1.0), 128);
    const auto fromFile = rendertest::renderGraph(bumpyGraph(obj.string(), std::sqrt(3.0)), 128);
    ASSERT_TRUE(builtIn && fromFile);
    int covered = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) covered += builtIn->at(x, y)[0] != fromFile->at(0, 0)[0];
    EXPECT_GT(covered, 4000) << "the cube covers a good part of the picture";
    // Only silhouette pixels may flip (the two meshes' corners differ in the last bit).
    EXPECT_LE(differing(*builtIn, *fromFile), 40);
}

TEST_F(RenderMeshFile, TheEvaluatorDrawsAnObjCubeLikeTheBuiltInCube) {
    const fs::path obj = folder() / "cube_evaluated.obj";
    writeObj(obj, render::makeCube(16));
    render::Evaluator evaluator(rendertest::renderer());
    render::RenderSettings settings;
    settings.width = settings.height = 96;
    std::optional<render::Image> pictures[2];
    for (const bool file : {false, true}) {
        const graph::Graph g = file ? bumpyGraph(obj.string(), std::sqrt(3.0)) : bumpyGraph("cube", 1.0);
        const codegen::PassPlanResult planned = codegen::planPasses(g, graph::NodeRegistry::builtin());
        ASSERT_TRUE(planned.ok()) << planned.fallback;
        std::string error;
        pictures[file] = evaluator.render(planned.plan, graph::scenePreview(g), settings, &error);
        ASSERT_TRUE(pictures[file]) << error;
    }
    int covered = 0;
    for (int y = 0; y < 96; ++y)
        for (int x = 0; x < 96; ++x) covered += pictures[1]->at(x, y)[0] != pictures[1]->at(0, 0)[0];
    EXPECT_GT(covered, 1500) << "the file's cube covers a good part of the picture";
    EXPECT_LE(differing(*pictures[0], *pictures[1]), 30);
}

TEST_F(RenderMeshFile, AFileChangedOnDiskIsReadAgainAndAMissingOneIsAnError) {
    const fs::path obj = folder() / "changing.obj";
    writeObj(obj, render::makeCube(4));
    const auto cube = rendertest::renderGraph(bumpyGraph(obj.string(), 1.0), 64);
    writeObj(obj, render::makeSphere(32));
    const auto sphere = rendertest::renderGraph(bumpyGraph(obj.string(), 1.0), 64);
    ASSERT_TRUE(cube && sphere);
    EXPECT_GT(differing(*cube, *sphere), 200) << "the second render shows the file's new mesh";

    graph::Preview preview;
    preview.mesh = (folder() / "no_such.obj").string();
    const codegen::Program program = rendertest::makeProgram("void main() { frag_color = vec4(1.0); }\n");
    std::string error;
    render::RenderSettings settings;
    settings.width = settings.height = 16;
    EXPECT_FALSE(rendertest::renderer().render(program, preview, settings, &error));
    EXPECT_NE(error.find("no_such.obj"), std::string::npos) << error;
    EXPECT_TRUE(rendertest::renderer().lastFailureIsTheGraphs());
}

}  // namespace
