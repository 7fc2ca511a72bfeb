// Mesh files through Assimp, written by the tests: fitted into the unit sphere, smooth normals and
// dp/ds, dp/dt against the analytic sphere and cube, glTF, PLY and FBX, and every bad file a clear error.
#include <algorithm>
#include <cmath>
#include <utility>
#include <filesystem>
#include <fstream>
#include <string>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include "render/mesh.h"
#include "render/mesh_file.h"

namespace {

namespace fs = std::filesystem;

fs::path folder() {
    const fs::path dir = fs::path(SHADEGRAPH_TEST_OUTPUT_DIR) / "mesh_files";
    fs::create_directories(dir);
    return dir;
}

fs::path writeText(const std::string& name, const std::string& text) {
    const fs::path file = folder() / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
}

// `mesh` as OBJ, each vertex moved by `offset` and scaled by `scale`; normals and texture
// coordinates only if asked (so the loader must make what is missing).
fs::path writeObj(const std::string& name, const render::Mesh& mesh, bool normals, bool texcoords,
                  glm::vec3 offset = glm::vec3(0), float scale = 1.0f) {
    std::string text = "# written by mesh_file_test\n";
    char line[160];
    for (const glm::vec3& p : mesh.positions) {
        const glm::vec3 q = p * scale + offset;
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", q.x, q.y, q.z);
        text += line;
    }
    for (const glm::vec2& t : mesh.texcoords) {
        if (!texcoords) break;
        std::snprintf(line, sizeof line, "vt %.9g %.9g\n", t.x, t.y);
        text += line;
    }
    for (const glm::vec3& n : mesh.normals) {
        if (!normals) break;
        std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n", n.x, n.y, n.z);
        text += line;
    }
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        text += "f";
        for (size_t k = 0; k < 3; ++k) {
            const unsigned v = mesh.indices[i + k] + 1;
            if (normals && texcoords) std::snprintf(line, sizeof line, " %u/%u/%u", v, v, v);
            else if (texcoords) std::snprintf(line, sizeof line, " %u/%u", v, v);
            else if (normals) std::snprintf(line, sizeof line, " %u//%u", v, v);
            else std::snprintf(line, sizeof line, " %u", v);
            text += line;
        }
        text += "\n";
    }
    return writeText(name, text);
}

render::MeshFile load(const fs::path& file) {
    std::string error;
    std::optional<render::MeshFile> loaded = render::loadMeshFile(file, &error);
    EXPECT_TRUE(loaded) << error;
    return loaded ? std::move(*loaded) : render::MeshFile{};
}

std::string loadError(const fs::path& file) {
    std::string error;
    EXPECT_FALSE(render::loadMeshFile(file, &error).has_value());
    return error;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

TEST(RenderMeshFile, AnObjCubeFarAwayAndLargeIsCentredAndFitsTheUnitSphere) {
    const render::Mesh cube = render::makeCube(8);
    const render::MeshFile file = load(writeObj("far_cube.obj", cube, true, true, glm::vec3(10, -4, 7), 5.0f));
    ASSERT_EQ(file.mesh.indices.size(), cube.indices.size());
    EXPECT_TRUE(file.warnings.empty());
    float farthest = 0.0f;
    for (const glm::vec3& p : file.mesh.positions) farthest = std::max(farthest, glm::length(p));
    EXPECT_NEAR(farthest, 1.0f, 1e-5f);
    // Each vertex is one of the built-in cube's scaled by 1 / sqrt(3) (its corners on the unit
    // sphere) with its normal and texture coordinate; on flat faces each triangle's derivatives
    // are the face's, so dp/ds and dp/dt are the built-in ones scaled too.
    ASSERT_EQ(file.mesh.positions.size(), cube.positions.size());
    const float scale = 1.0f / std::sqrt(3.0f);
    for (size_t i = 0; i < file.mesh.positions.size(); ++i) {
        size_t match = cube.positions.size();
        for (size_t j = 0; j < cube.positions.size(); ++j)
            if (glm::distance(file.mesh.positions[i], cube.positions[j] * scale) < 1e-5f &&
                glm::distance(file.mesh.normals[i], cube.normals[j]) < 1e-5f &&
                glm::distance(file.mesh.texcoords[i], cube.texcoords[j]) < 1e-5f)
                match = j;
        ASSERT_LT(match, cube.positions.size()) << "vertex " << i << " is none of the cube's";
        EXPECT_NEAR(glm::distance(file.mesh.tangents[i], cube.tangents[match] * scale), 0.0f, 1e-4f) << i;
        EXPECT_NEAR(glm::distance(file.mesh.bitangents[i], cube.bitangents[match] * scale), 0.0f, 1e-4f) << i;
    }
}

TEST(RenderMeshFile, AnObjSphereWithoutNormalsGetsTheAnalyticSpheresNormalsAndDerivatives) {
    const render::Mesh sphere = render::makeSphere(64);
    const render::MeshFile file = load(writeObj("sphere_no_normals.obj", sphere, false, true));
    ASSERT_EQ(file.mesh.positions.size(), file.mesh.normals.size());
    ASSERT_EQ(file.mesh.positions.size(), file.mesh.tangents.size());
    int compared = 0;
    for (size_t i = 0; i < file.mesh.positions.size(); ++i) {
        const glm::vec3 p = file.mesh.positions[i];
        ASSERT_TRUE(finite(file.mesh.normals[i]) && finite(file.mesh.tangents[i]) && finite(file.mesh.bitangents[i]));
        EXPECT_NEAR(glm::length(p), 1.0f, 1e-3f);
        // Smooth normals of a fine sphere point away from the centre.
        EXPECT_GT(glm::dot(file.mesh.normals[i], glm::normalize(p)), 0.999f) << i;
        // Away from the poles, where dp/ds goes to zero, the averaged triangle derivatives are
        // the analytic ones: dp/ds = 2 pi r (-cos s', 0, sin s') around, dp/dt = pi along the meridian.
        const float s = file.mesh.texcoords[i].x, t = file.mesh.texcoords[i].y;
        // On the seam (s = 0 and s = 1 are separate vertices) only one side's triangles meet,
        // so the average there is a one-sided difference, 5% off at 64 segments: left out.
        if (t < 0.15f || t > 0.85f || s < 1e-6f || s > 1.0f - 1e-6f) continue;
        const float ring = std::sqrt(p.x * p.x + p.z * p.z);
        const glm::vec3 around = glm::normalize(glm::cross(glm::vec3(0, 1, 0), p));
        const glm::vec3 dpds = file.mesh.tangents[i], dpdt = file.mesh.bitangents[i];
        EXPECT_NEAR(glm::length(dpds), 2.0f * 3.14159265f * ring, 0.02f * 2.0f * 3.14159265f) << "s " << s << " t " << t;
        EXPECT_GT(std::abs(glm::dot(glm::normalize(dpds), around)), 0.999f) << "s " << s << " t " << t;
        EXPECT_NEAR(glm::length(dpdt), 3.14159265f, 0.02f * 3.14159265f) << "s " << s << " t " << t;
        // dp/ds x dp/dt along the outward normal, as on the built-in meshes.
        EXPECT_GT(glm::dot(glm::cross(dpds, dpdt), p), 0.0f);
        ++compared;
    }
    EXPECT_GT(compared, 1000);
}

TEST(RenderMeshFile, TrianglesWoundAgainstTheirNormalsAreTurnedToFaceThem) {
    render::Mesh reversed = render::makeCube(4);
    for (size_t i = 0; i + 2 < reversed.indices.size(); i += 3) std::swap(reversed.indices[i + 1], reversed.indices[i + 2]);
    const render::MeshFile file = load(writeObj("clockwise_cube.obj", reversed, true, true));
    ASSERT_FALSE(file.mesh.indices.empty());
    for (size_t i = 0; i + 2 < file.mesh.indices.size(); i += 3) {
        const std::uint32_t a = file.mesh.indices[i], b = file.mesh.indices[i + 1], c = file.mesh.indices[i + 2];
        const glm::vec3 facing = glm::cross(file.mesh.positions[b] - file.mesh.positions[a], file.mesh.positions[c] - file.mesh.positions[a]);
        EXPECT_GT(glm::dot(facing, file.mesh.normals[a]), 0.0f) << "triangle " << i / 3 << " is wound clockwise";
    }
}

TEST(RenderMeshFile, NoTextureCoordinatesStillLoadWithAWarningAndAFiniteFrame) {
    const render::MeshFile file = load(writeObj("cube_no_uv.obj", render::makeCube(4), true, false));
    ASSERT_FALSE(file.mesh.indices.empty());
    ASSERT_EQ(file.warnings.size(), 1u);
    EXPECT_NE(file.warnings[0].find("no texture coordinates"), std::string::npos) << file.warnings[0];
    EXPECT_NE(file.warnings[0].find("cube_no_uv.obj"), std::string::npos) << file.warnings[0];
    for (size_t i = 0; i < file.mesh.positions.size(); ++i) {
        EXPECT_EQ(file.mesh.texcoords[i], glm::vec2(0.0f));
        EXPECT_NEAR(glm::length(file.mesh.tangents[i]), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(file.mesh.tangents[i], file.mesh.normals[i]), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(file.mesh.bitangents[i], file.mesh.normals[i]), 0.0f, 1e-5f);
    }
}

TEST(RenderMeshFile, GltfAndPlyFilesLoad) {
    // One triangle; glTF with its buffer in a data URI (three positions, then three indices).
    const std::string gltf = R"({"asset": {"version": "2.0"},
      "buffers": [{"byteLength": 42, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIA"}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})";
    const render::MeshFile fromGltf = load(writeText("triangle.gltf", gltf));
    EXPECT_EQ(fromGltf.mesh.indices.size(), 3u);
    const std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
    const render::MeshFile fromPly = load(writeText("quad.ply", ply));
    EXPECT_EQ(fromPly.mesh.indices.size(), 6u);  // the quad as two triangles
    for (const glm::vec3& n : fromPly.mesh.normals) EXPECT_NEAR(n.z, 1.0f, 1e-5f);
}

// FBX is Autodesk's; the test makes one with Assimp's own exporter from an OBJ sphere it wrote,
// and the loaded FBX is that sphere: as many triangles, on the unit sphere, normals outward. ASCII
// FBX: the binary files Assimp 5.2 writes are refused by its own reader ("FBX-Tokenize: block
// offset is out of range"), a writer's fault that says nothing of binary files from other tools.
TEST(RenderMeshFile, AnFbxFileLoadsAsTheSphereItWasExportedFrom) {
    const render::Mesh sphere = render::makeSphere(32);
    const fs::path obj = writeObj("fbx_source.obj", sphere, true, true);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(obj.string(), aiProcess_Triangulate);
    ASSERT_TRUE(scene) << importer.GetErrorString();
    const fs::path fbx = folder() / "sphere.fbx";
    Assimp::Exporter exporter;
    ASSERT_EQ(exporter.Export(scene, "fbxa", fbx.string()), AI_SUCCESS) << exporter.GetErrorString();
    const render::MeshFile file = load(fbx);
    EXPECT_EQ(file.mesh.indices.size(), sphere.indices.size());
    ASSERT_EQ(file.mesh.positions.size(), file.mesh.normals.size());
    for (size_t i = 0; i < file.mesh.positions.size(); ++i) {
        const glm::vec3 p = file.mesh.positions[i];
        EXPECT_NEAR(glm::length(p), 1.0f, 1e-3f) << i;
        EXPECT_GT(glm::dot(file.mesh.normals[i], glm::normalize(p)), 0.999f) << i;
    }
    EXPECT_TRUE(file.warnings.empty()) << "the texture coordinates came through";
}

TEST(RenderMeshFile, BadFilesAreErrorsThatNameTheFile) {
    const fs::path missing = folder() / "no_such_mesh.obj";
    EXPECT_NE(loadError(missing).find("no_such_mesh.obj"), std::string::npos);

    const std::string outOfRange = loadError(writeText("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"));
    EXPECT_NE(outOfRange.find("bad_index.obj"), std::string::npos) << outOfRange;

    const std::string lines = loadError(writeText("only_lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"));
    EXPECT_NE(lines.find("only_lines.obj"), std::string::npos) << lines;

    const std::string empty = loadError(writeText("empty.obj", ""));
    EXPECT_NE(empty.find("empty.obj"), std::string::npos) << empty;

    const char kGarbage[] = "glTF\x02\x00\x00\x00 not really";  // a glb header, then nonsense
    const std::string garbage = loadError(writeText("garbage.glb", std::string(kGarbage, sizeof kGarbage - 1)));
    EXPECT_NE(garbage.find("garbage.glb"), std::string::npos) << garbage;

    // Past the size limit without writing a gigabyte: a sparse file.
    const fs::path huge = folder() / "huge.obj";
    { std::ofstream(huge) << "v 0 0 0\n"; }
    fs::resize_file(huge, render::kMaxMeshFileBytes + 1);
    const std::string tooLarge = loadError(huge);
    EXPECT_NE(tooLarge.find("huge.obj"), std::string::npos) << tooLarge;
    EXPECT_NE(tooLarge.find("larger than"), std::string::npos) << tooLarge;
    fs::remove(huge);
}

}  // namespace
