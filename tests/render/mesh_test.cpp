// Mesh generation: tangents are the derivatives of position in (s,t), normals unit and perpendicular, winding outward.
#include <cmath>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "render/mesh.h"

namespace {

using render::Mesh;

struct Case {
    std::string name;
    std::function<Mesh(int)> make;
};

std::vector<Case> cases() {
    return {{"sphere", render::makeSphere},
            {"plane", render::makePlane},
            {"cube", render::makeCube},
            {"torus", render::makeTorus}};
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

TEST(RenderMesh, AttributesAreCompleteAndFinite) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        const Mesh m = c.make(render::kFineResolution);
        const std::size_t n = m.positions.size();
        ASSERT_GT(n, 0u);
        EXPECT_EQ(m.normals.size(), n);
        EXPECT_EQ(m.texcoords.size(), n);
        EXPECT_EQ(m.tangents.size(), n);
        EXPECT_EQ(m.bitangents.size(), n);
        ASSERT_EQ(m.indices.size() % 3, 0u);
        for (std::uint32_t i : m.indices) ASSERT_LT(i, n);
        for (std::size_t i = 0; i < n; ++i) {
            ASSERT_TRUE(finite(m.positions[i]) && finite(m.normals[i]) && finite(m.tangents[i]) &&
                        finite(m.bitangents[i]))
                << "vertex " << i;
        }
    }
}

// The Jacobian of each triangle (its position differences over its (s,t) differences) is a
// finite-difference dp/ds, dp/dt; it must match the mean of the vertices' tangents.
TEST(RenderMesh, TangentsAreFiniteDifferencesOfPosition) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        const Mesh m = c.make(64);
        double worst = 0.0;
        for (std::size_t k = 0; k < m.indices.size(); k += 3) {
            const std::uint32_t a = m.indices[k], b = m.indices[k + 1], d = m.indices[k + 2];
            const glm::dvec3 e1 = glm::dvec3(m.positions[b]) - glm::dvec3(m.positions[a]);
            const glm::dvec3 e2 = glm::dvec3(m.positions[d]) - glm::dvec3(m.positions[a]);
            const glm::dvec2 u1 = glm::dvec2(m.texcoords[b]) - glm::dvec2(m.texcoords[a]);
            const glm::dvec2 u2 = glm::dvec2(m.texcoords[d]) - glm::dvec2(m.texcoords[a]);
            const double det = u1.x * u2.y - u2.x * u1.y;
            ASSERT_GT(std::abs(det), 1e-12) << "triangle " << k / 3 << " is degenerate in (s,t)";
            const glm::dvec3 dpds = (e1 * u2.y - e2 * u1.y) / det;
            const glm::dvec3 dpdt = (e2 * u1.x - e1 * u2.x) / det;
            const glm::dvec3 meanS =
                (glm::dvec3(m.tangents[a]) + glm::dvec3(m.tangents[b]) + glm::dvec3(m.tangents[d])) / 3.0;
            const glm::dvec3 meanT =
                (glm::dvec3(m.bitangents[a]) + glm::dvec3(m.bitangents[b]) + glm::dvec3(m.bitangents[d])) / 3.0;
            // Relative to the size of the derivatives in this mesh (2 pi for the sphere's equator).
            const double scale = std::max({glm::length(dpds), glm::length(dpdt), 1.0});
            worst = std::max({worst, glm::length(dpds - meanS) / scale, glm::length(dpdt - meanT) / scale});
        }
        EXPECT_LT(worst, 0.01);
    }
}

TEST(RenderMesh, NormalsAreUnitPerpendicularAndOutward) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        const Mesh m = c.make(64);
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            const glm::vec3 n = m.normals[i], ps = m.tangents[i], pt = m.bitangents[i];
            ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << "vertex " << i;
            ASSERT_NEAR(glm::dot(n, ps), 0.0f, 1e-5f * std::max(1.0f, glm::length(ps))) << "vertex " << i;
            ASSERT_NEAR(glm::dot(n, pt), 0.0f, 1e-5f * std::max(1.0f, glm::length(pt))) << "vertex " << i;
            const glm::vec3 cross = glm::cross(ps, pt);
            if (glm::length(cross) > 1e-4f) {
                ASSERT_GT(glm::dot(cross, n), 0.0f) << "vertex " << i;
            }
        }
        // Counter-clockwise seen from outside, which is what gl_FrontFacing relies on.
        for (std::size_t k = 0; k < m.indices.size(); k += 3) {
            const glm::vec3 p0 = m.positions[m.indices[k]], p1 = m.positions[m.indices[k + 1]],
                            p2 = m.positions[m.indices[k + 2]];
            const glm::vec3 n = m.normals[m.indices[k]] + m.normals[m.indices[k + 1]] + m.normals[m.indices[k + 2]];
            ASSERT_GT(glm::dot(glm::cross(p1 - p0, p2 - p0), n), 0.0f) << "triangle " << k / 3;
        }
    }
}

TEST(RenderMesh, SphereFollowsTheSceneConventions) {
    const Mesh m = render::makeSphere(32);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        ASSERT_NEAR(glm::length(m.positions[i]), 1.0f, 1e-5f);
        ASSERT_NEAR(glm::length(m.normals[i] - m.positions[i]), 0.0f, 1e-5f);
        const glm::vec2 st = m.texcoords[i];
        // t runs from the south pole (t = 0) to the north pole; s = 0.5 faces +Z.
        ASSERT_NEAR(m.positions[i].y, -std::cos(st.y * 3.14159265f), 1e-5f);
        if (std::abs(st.x - 0.5f) < 1e-6f && std::abs(st.y - 0.5f) < 1e-6f) {
            EXPECT_NEAR(m.positions[i].z, 1.0f, 1e-5f);
            EXPECT_GT(m.tangents[i].x, 0.0f);    // s grows towards +X there
            EXPECT_GT(m.bitangents[i].y, 0.0f);  // t grows towards +Y
        }
    }
}

TEST(RenderMesh, PlaneAndCubeSpanTheirExtents) {
    const Mesh plane = render::makePlane(8);
    for (std::size_t i = 0; i < plane.positions.size(); ++i) {
        const glm::vec2 st = plane.texcoords[i];
        ASSERT_NEAR(glm::length(plane.positions[i] - glm::vec3(2 * st.x - 1, 2 * st.y - 1, 0)), 0.0f, 1e-6f);
        ASSERT_EQ(plane.normals[i], glm::vec3(0, 0, 1));
    }
    const Mesh cube = render::makeCube(8);
    for (const glm::vec3& p : cube.positions) {
        ASSERT_NEAR(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), 1.0f, 1e-6f);
    }
}

TEST(RenderMesh, ResolutionControlsTheTriangleCount) {
    EXPECT_GT(render::makeSphere(render::kFineResolution).indices.size(),
              8 * render::makeSphere(render::kCoarseResolution).indices.size());
    EXPECT_EQ(render::makeSphere(128).indices.size() / 3, 2u * 128 * 64 - 2 * 128);  // pole rows lose a triangle a quad
}

TEST(RenderMesh, UnknownMeshNameIsAnError) {
    std::string error;
    EXPECT_TRUE(render::makeMesh("torus", 16, &error).has_value());
    EXPECT_FALSE(render::makeMesh("teapot", 16, &error).has_value());
    EXPECT_NE(error.find("\"teapot\""), std::string::npos) << error;
    EXPECT_NE(error.find("sphere, plane, cube, torus"), std::string::npos) << error;
}

}  // namespace
