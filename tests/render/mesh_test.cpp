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

// Along every triangle edge, p(b) - p(a) must equal the trapezoid rule over the tangents,
// (J(a) + J(b))/2 * (uv(b) - uv(a)) with J = [dp/ds dp/dt]: a finite difference of position
// in (s,t) that is second-order exact, so a wrong scale, sign or direction stands out.
TEST(RenderMesh, TangentsAreFiniteDifferencesOfPosition) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        const Mesh m = c.make(64);
        double worst = 0.0;
        for (std::size_t k = 0; k < m.indices.size(); k += 3) {
            for (int e = 0; e < 3; ++e) {
                const std::uint32_t a = m.indices[k + static_cast<std::size_t>(e)];
                const std::uint32_t b = m.indices[k + static_cast<std::size_t>((e + 1) % 3)];
                const glm::dvec2 duv = glm::dvec2(m.texcoords[b]) - glm::dvec2(m.texcoords[a]);
                const glm::dvec3 dp = glm::dvec3(m.positions[b]) - glm::dvec3(m.positions[a]);
                const glm::dvec3 predicted =
                    0.5 * (glm::dvec3(m.tangents[a]) + glm::dvec3(m.tangents[b])) * duv.x +
                    0.5 * (glm::dvec3(m.bitangents[a]) + glm::dvec3(m.bitangents[b])) * duv.y;
                // Relative to the edge's length in (s,t) times the typical derivative size.
                const double scale = glm::length(duv) *
                                     std::max({glm::length(glm::dvec3(m.tangents[a])),
                                               glm::length(glm::dvec3(m.bitangents[a])), 1.0});
                worst = std::max(worst, glm::length(dp - predicted) / scale);
            }
        }
        EXPECT_LT(worst, 0.005);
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
