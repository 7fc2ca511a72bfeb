// Parametric mesh generation: every vertex is evaluated from its (s,t) with analytic derivatives.
#include "render/mesh.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "graph/preview.h"

namespace render {

namespace {

constexpr float kPi = 3.14159265358979323846f;

struct SurfacePoint {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec3 dpds;
    glm::vec3 dpdt;
};

using Surface = std::function<SurfacePoint(float s, float t)>;

// Appends a (columns x rows)-quad grid over [0,1]^2 of `surface`, dropping triangles that
// collapse to a line (the sphere's pole rows), so the index list has no degenerate triangles.
void appendGrid(Mesh& mesh, int columns, int rows, const Surface& surface) {
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (int j = 0; j <= rows; ++j) {
        for (int i = 0; i <= columns; ++i) {
            const float s = static_cast<float>(i) / static_cast<float>(columns);
            const float t = static_cast<float>(j) / static_cast<float>(rows);
            const SurfacePoint p = surface(s, t);
            mesh.positions.push_back(p.position);
            mesh.normals.push_back(p.normal);
            mesh.texcoords.emplace_back(s, t);
            mesh.tangents.push_back(p.dpds);
            mesh.bitangents.push_back(p.dpdt);
        }
    }
    const auto stride = static_cast<std::uint32_t>(columns + 1);
    auto addTriangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const glm::vec3& pa = mesh.positions[a];
        const glm::vec3& pb = mesh.positions[b];
        const glm::vec3& pc = mesh.positions[c];
        if (glm::length(glm::cross(pb - pa, pc - pa)) < 1e-12f) return;
        mesh.indices.insert(mesh.indices.end(), {a, b, c});
    };
    for (int j = 0; j < rows; ++j) {
        for (int i = 0; i < columns; ++i) {
            // Counter-clockwise in (s,t) is counter-clockwise seen from the normal's side,
            // because dp/ds x dp/dt is the outward normal.
            const std::uint32_t v00 = base + static_cast<std::uint32_t>(j) * stride + static_cast<std::uint32_t>(i);
            const std::uint32_t v10 = v00 + 1;
            const std::uint32_t v01 = v00 + stride;
            const std::uint32_t v11 = v01 + 1;
            addTriangle(v00, v10, v11);
            addTriangle(v00, v11, v01);
        }
    }
}

int atLeast(int value, int minimum) { return std::max(value, minimum); }

}  // namespace

Mesh makeSphere(int resolution) {
    const int segments = atLeast(resolution, 3);
    const int rings = atLeast(resolution / 2, 2);
    Mesh mesh;
    appendGrid(mesh, segments, rings, [](float s, float t) {
        // theta from the south pole, phi around +Y with phi = pi (s = 0.5) facing +Z.
        const float theta = kPi * t;
        const float phi = 2.0f * kPi * s + kPi;
        const float sinTheta = std::sin(theta), cosTheta = std::cos(theta);
        const float sinPhi = std::sin(phi), cosPhi = std::cos(phi);
        SurfacePoint p;
        p.position = {sinTheta * sinPhi, -cosTheta, sinTheta * cosPhi};
        // The exact evaluation at t = 0, 1 leaves sinTheta ~ 1e-8 and x, z ~ 1e-8: snap the poles.
        if (t == 0.0f || t == 1.0f) p.position = {0.0f, t == 0.0f ? -1.0f : 1.0f, 0.0f};
        p.normal = p.position;
        p.dpds = 2.0f * kPi * sinTheta * glm::vec3(cosPhi, 0.0f, -sinPhi);
        p.dpdt = kPi * glm::vec3(cosTheta * sinPhi, sinTheta, cosTheta * cosPhi);
        if (t == 0.0f || t == 1.0f) p.dpds = glm::vec3(0.0f);
        return p;
    });
    return mesh;
}

Mesh makePlane(int resolution) {
    const int cells = atLeast(resolution / 2, 1);
    Mesh mesh;
    appendGrid(mesh, cells, cells, [](float s, float t) {
        return SurfacePoint{{2.0f * s - 1.0f, 2.0f * t - 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f},
                            {2.0f, 0.0f, 0.0f}, {0.0f, 2.0f, 0.0f}};
    });
    return mesh;
}

Mesh makeCube(int resolution) {
    const int cells = atLeast(resolution / 4, 1);
    // Per face: outward normal N, and axes U (along s) and V (along t) with U x V = N.
    struct Face {
        glm::vec3 n, u, v;
    };
    const Face faces[] = {
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},    // +Z
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},  // -Z
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},   // +X
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},   // -X
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},   // +Y
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},   // -Y
    };
    Mesh mesh;
    for (const Face& f : faces) {
        appendGrid(mesh, cells, cells, [&f](float s, float t) {
            return SurfacePoint{f.n + (2.0f * s - 1.0f) * f.u + (2.0f * t - 1.0f) * f.v, f.n, 2.0f * f.u, 2.0f * f.v};
        });
    }
    return mesh;
}

Mesh makeTorus(int resolution) {
    const int segments = atLeast(resolution, 3);
    const int sides = atLeast(resolution / 2, 3);
    Mesh mesh;
    appendGrid(mesh, segments, sides, [](float s, float t) {
        constexpr float major = 1.0f, minor = kTorusMinorRadius;
        const float u = 2.0f * kPi * s, v = 2.0f * kPi * t;
        const float cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
        const float ring = major + minor * cv;
        SurfacePoint p;
        p.position = {ring * cu, ring * su, minor * sv};
        p.normal = {cv * cu, cv * su, sv};
        p.dpds = 2.0f * kPi * ring * glm::vec3(-su, cu, 0.0f);
        p.dpdt = 2.0f * kPi * minor * glm::vec3(-sv * cu, -sv * su, cv);
        return p;
    });
    return mesh;
}

std::optional<Mesh> makeMesh(const std::string& name, int resolution, std::string* error) {
    if (name == "sphere") return makeSphere(resolution);
    if (name == "plane") return makePlane(resolution);
    if (name == "cube") return makeCube(resolution);
    if (name == "torus") return makeTorus(resolution);
    if (error) {
        std::string valid;
        for (const std::string& n : graph::meshNames()) valid += (valid.empty() ? "" : ", ") + n;
        *error = "unknown mesh \"" + name + "\" (expected one of: " + valid + ")";
    }
    return std::nullopt;
}

}  // namespace render
