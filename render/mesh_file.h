// A user's mesh file (OBJ, glTF 2.0, PLY, FBX, ... through Assimp) made into a preview Mesh that
// keeps the scene conventions: triangles only, centred on the origin, scaled into the unit sphere.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/mesh.h"

namespace render {

// Past these a file is refused rather than read: Assimp holds the whole file and its scene in
// memory, and llvmpipe would take minutes a frame.
constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{1} << 30;
constexpr std::size_t kMaxMeshTriangles = 8'000'000;

struct MeshFile {
    Mesh mesh;
    std::vector<std::string> warnings;  // e.g. no texture coordinates: (s, t) is 0 everywhere
};

// Every triangle of every mesh in the file, with the file's node transforms applied. Normals
// are the file's, or smooth ones where it has none. dp/ds and dp/dt are each triangle's
// derivatives of the position by (s, t), averaged at its vertices weighted by area: Assimp's
// tangent-space construction before it normalises them, kept at their length so that bump
// mapping gets the scale the built-in meshes give it. (Normal maps baked with MikkTSpace may
// differ slightly.) Errors name the file: unreadable, no triangles, too large.
std::optional<MeshFile> loadMeshFile(const std::filesystem::path& file, std::string* error);

}  // namespace render
