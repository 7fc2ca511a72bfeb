// CPU meshes of the preview scene (sphere, plane, cube, torus) with normals, (s,t) and tangents dp/ds, dp/dt.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace render {

// Indexed triangles, counter-clockwise seen from outside (so gl_FrontFacing means "outside").
// tangents[i] = dp/ds and bitangents[i] = dp/dt are the true partial derivatives of the position
// with respect to the texture coordinate: not normalised, so bump mapping gets the right scale.
// dp/ds x dp/dt points along the outward normal.
struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // unit
    std::vector<glm::vec2> texcoords;
    std::vector<glm::vec3> tangents;    // dp/ds
    std::vector<glm::vec3> bitangents;  // dp/dt
    std::vector<std::uint32_t> indices;
};

// `resolution` is the number of segments around a sphere's equator or a torus's ring; the
// other meshes derive their grids from it (see each function). kFineResolution keeps a sphere
// silhouette smooth at 1024 px; kCoarseResolution shows Gouraud shading's facets and highlights.
constexpr int kFineResolution = 128;
constexpr int kCoarseResolution = 16;
// For pictures of about 100 px (thumbnails): the sphere's silhouette within 0.2 px of a circle, at
// a sixteenth of the fine mesh's triangles, whose setup is most of a small MSAA draw on llvmpipe.
constexpr int kThumbnailResolution = 32;
// For pictures up to about 600 px (the editor's preview): the silhouette within 0.4 px, a quarter
// of the fine mesh's triangles, whose setup is half of a 512 px MSAA draw on llvmpipe.
constexpr int kMediumResolution = 64;

// Radius 1. s runs once around the equator (the seam at -Z, s = 0.5 facing +Z), t from the
// south pole (t = 0, y = -1) to the north pole. resolution x resolution/2 quads. At the poles
// dp/ds is the true derivative, zero; normals come from the position, so nothing is NaN.
Mesh makeSphere(int resolution = kFineResolution);

// The square [-1,1]^2 in the XY plane facing +Z, s along +X, t along +Y; a grid of
// (resolution/2)^2 quads so that per-vertex shading has vertices to work with.
Mesh makePlane(int resolution = kFineResolution);

// Edge 2 centred on the origin; each face has its own [0,1]^2 (s,t), upright seen from outside
// (t up the side faces; on the top face t runs towards -Z, on the bottom towards +Z);
// (resolution/4)^2 quads per face.
Mesh makeCube(int resolution = kFineResolution);

// Major radius 1, minor radius kTorusMinorRadius, around the Z axis (facing the default camera,
// hole visible). s runs around the major ring, t around the tube (t = 0 on the outer equator).
// resolution x resolution/2 quads.
constexpr float kTorusMinorRadius = 0.4f;
Mesh makeTorus(int resolution = kFineResolution);

// The mesh named by graph::meshNames() ("sphere", "plane", "cube", "torus"); an unknown name
// returns nothing and an error listing the valid names.
std::optional<Mesh> makeMesh(const std::string& name, int resolution, std::string* error);

}  // namespace render
