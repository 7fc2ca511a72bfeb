// Mesh files through Assimp: import, merge into one indexed triangle list, centre and scale into
// the unit sphere, then derive dp/ds and dp/dt.
#include "render/mesh_file.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <system_error>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace render {

namespace {

bool fail(std::string* error, const std::filesystem::path& file, const std::string& why) {
    if (error) *error = "mesh file " + file.string() + ": " + why;
    return false;
}

// Unit vectors perpendicular to `n` and to each other, for vertices whose (s, t) gives no
// direction (no texture coordinates, or only degenerate ones): normal mapping stays finite.
void perpendicularFrame(const glm::vec3& n, glm::vec3& a, glm::vec3& b) {
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    a = glm::normalize(glm::cross(axis, n));
    b = glm::cross(n, a);
}

// dp/ds and dp/dt of each vertex: the derivatives of its triangles (from the edges and their
// (s, t) differences), averaged weighted by the triangles' areas. Returns how many vertices
// got no derivative from any triangle (they get a frame perpendicular to the normal).
size_t deriveTangents(Mesh& mesh) {
    const size_t count = mesh.positions.size();
    std::vector<glm::vec3> dpds(count, glm::vec3(0)), dpdt(count, glm::vec3(0));
    std::vector<float> weight(count, 0.0f);
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
        const glm::vec3 e1 = mesh.positions[b] - mesh.positions[a], e2 = mesh.positions[c] - mesh.positions[a];
        const glm::vec2 d1 = mesh.texcoords[b] - mesh.texcoords[a], d2 = mesh.texcoords[c] - mesh.texcoords[a];
        const float det = d1.x * d2.y - d2.x * d1.y;
        const float area = 0.5f * glm::length(glm::cross(e1, e2));
        if (std::abs(det) < 1e-12f || !(area > 0.0f)) continue;
        const glm::vec3 s = (e1 * d2.y - e2 * d1.y) / det;
        const glm::vec3 t = (e2 * d1.x - e1 * d2.x) / det;
        if (!std::isfinite(s.x + s.y + s.z + t.x + t.y + t.z)) continue;
        for (const std::uint32_t v : {a, b, c}) {
            dpds[v] += area * s;
            dpdt[v] += area * t;
            weight[v] += area;
        }
    }
    size_t without = 0;
    mesh.tangents.resize(count);
    mesh.bitangents.resize(count);
    for (size_t v = 0; v < count; ++v) {
        if (weight[v] > 0.0f) {
            mesh.tangents[v] = dpds[v] / weight[v];
            mesh.bitangents[v] = dpdt[v] / weight[v];
        } else {
            perpendicularFrame(mesh.normals[v], mesh.tangents[v], mesh.bitangents[v]);
            ++without;
        }
    }
    return without;
}

// Moves the bounding box's centre to the origin and scales the farthest vertex to distance 1,
// so the preview's camera conventions frame any file.
void fitUnitSphere(Mesh& mesh) {
    glm::vec3 low(INFINITY), high(-INFINITY);
    for (const glm::vec3& p : mesh.positions) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    const glm::vec3 centre = 0.5f * (low + high);
    float radius = 0.0f;
    for (const glm::vec3& p : mesh.positions) radius = std::max(radius, glm::length(p - centre));
    const float scale = radius > 0.0f ? 1.0f / radius : 1.0f;
    for (glm::vec3& p : mesh.positions) p = (p - centre) * scale;
}

}  // namespace

std::optional<MeshFile> loadMeshFile(const std::filesystem::path& file, std::string* error) {
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
    if (ec || !std::filesystem::is_regular_file(file, ec)) {
        fail(error, file, "not found or not a file");
        return std::nullopt;
    }
    if (bytes > kMaxMeshFileBytes) {
        fail(error, file, std::to_string(bytes >> 20) + " MiB is larger than the " +
                              std::to_string(kMaxMeshFileBytes >> 20) + " MiB a preview mesh may be");
        return std::nullopt;
    }

    Assimp::Importer importer;
    // Points and lines go (the preview shades surfaces), and so do triangles collapsed to one.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    importer.SetPropertyBool(AI_CONFIG_PP_FD_REMOVE, true);
    const unsigned flags = aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                           aiProcess_PreTransformVertices | aiProcess_FindDegenerates | aiProcess_SortByPType |
                           aiProcess_FindInvalidData | aiProcess_ValidateDataStructure;
    const aiScene* scene = importer.ReadFile(file.string(), flags);
    if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
        const std::string why = importer.GetErrorString();
        fail(error, file, why.empty() ? "Assimp could not read it" : why);
        return std::nullopt;
    }

    MeshFile out;
    Mesh& mesh = out.mesh;
    size_t triangles = 0;
    bool someWithoutTexcoords = false;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh& part = *scene->mMeshes[m];
        if (!(part.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !part.HasNormals()) continue;
        triangles += part.mNumFaces;
        if (triangles > kMaxMeshTriangles) {
            fail(error, file, "more than " + std::to_string(kMaxMeshTriangles) + " triangles, too many for a preview");
            return std::nullopt;
        }
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        const bool texcoords = part.HasTextureCoords(0);
        someWithoutTexcoords |= !texcoords;
        for (unsigned v = 0; v < part.mNumVertices; ++v) {
            const aiVector3D& p = part.mVertices[v];
            const aiVector3D& n = part.mNormals[v];
            mesh.positions.emplace_back(p.x, p.y, p.z);
            const glm::vec3 normal(n.x, n.y, n.z);
            const float length = glm::length(normal);
            mesh.normals.push_back(length > 0.0f && std::isfinite(length) ? normal / length : glm::vec3(0, 0, 1));
            mesh.texcoords.push_back(texcoords ? glm::vec2(part.mTextureCoords[0][v].x, part.mTextureCoords[0][v].y)
                                               : glm::vec2(0.0f));
        }
        for (unsigned f = 0; f < part.mNumFaces; ++f) {
            const aiFace& face = part.mFaces[f];
            if (face.mNumIndices != 3) continue;
            std::uint32_t a = base + face.mIndices[0], b = base + face.mIndices[1], c = base + face.mIndices[2];
            // Counter-clockwise seen from where the normals point, as on the built-in meshes: the
            // shading context flips a back face's normal, so a file wound the other way (or
            // mirrored by a node transform) would be shaded inside out.
            const glm::vec3 facing = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
            if (glm::dot(facing, mesh.normals[a] + mesh.normals[b] + mesh.normals[c]) < 0.0f) std::swap(b, c);
            mesh.indices.insert(mesh.indices.end(), {a, b, c});
        }
    }
    if (mesh.indices.empty()) {
        fail(error, file, "has no triangles");
        return std::nullopt;
    }
    for (const glm::vec3& p : mesh.positions) {
        if (!std::isfinite(p.x + p.y + p.z)) {
            fail(error, file, "has a vertex position that is not a finite number");
            return std::nullopt;
        }
    }
    fitUnitSphere(mesh);
    const size_t without = deriveTangents(mesh);
    if (someWithoutTexcoords)
        out.warnings.push_back("mesh file " + file.string() +
                               " has no texture coordinates: (s, t) is (0, 0) everywhere, so what depends on "
                               "them (textures, patterns, bump and normal mapping) shows one value");
    else if (without > 0)
        out.warnings.push_back("mesh file " + file.string() + ": " + std::to_string(without) +
                               " vertices have only degenerate texture coordinates; dp/ds and dp/dt there are arbitrary");
    return out;
}

}  // namespace render
