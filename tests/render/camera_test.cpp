// Camera, model, normal-matrix and light conventions of the preview scene (DESIGN.md), GLM only.
#include <cmath>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "render/camera.h"

namespace {

void expectNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

glm::vec3 transformPoint(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

graph::Camera camera(double yaw, double pitch, double distance = 3.0) {
    graph::Camera c;
    c.yaw = yaw;
    c.pitch = pitch;
    c.distance = distance;
    return c;
}

TEST(RenderCamera, YawZeroPitchZeroSitsOnPlusZLookingAtTheOrigin) {
    const graph::Camera c = camera(0, 0, 3.5);
    expectNear(render::cameraPosition(c), {0, 0, 3.5f});
    const glm::mat4 view = render::viewMatrix(c);
    expectNear(transformPoint(view, {0, 0, 3.5f}), {0, 0, 0});   // the eye is the eye-space origin
    expectNear(transformPoint(view, {0, 0, 0}), {0, 0, -3.5f});  // the origin straight ahead
    expectNear(glm::mat3(view) * glm::vec3(0, 1, 0), {0, 1, 0});  // +Y is up
}

TEST(RenderCamera, YawTurnsAboutPlusYAndPitchRaises) {
    expectNear(render::cameraPosition(camera(90, 0)), {3, 0, 0});
    expectNear(render::cameraPosition(camera(30, 0)), {3 * 0.5f, 0, 3 * std::sqrt(3.0f) / 2});
    expectNear(render::cameraPosition(camera(0, 30)), {0, 1.5f, 3 * std::sqrt(3.0f) / 2});
    expectNear(render::cameraPosition(camera(0, 90)), {0, 3, 0});
    for (double yaw : {-120.0, 0.0, 45.0, 200.0}) {
        for (double pitch : {-90.0, -20.0, 0.0, 60.0, 90.0}) {
            SCOPED_TRACE(testing::Message() << "yaw " << yaw << " pitch " << pitch);
            const glm::mat4 view = render::viewMatrix(camera(yaw, pitch));
            expectNear(transformPoint(view, {0, 0, 0}), {0, 0, -3});
            const glm::mat3 r(view);
            expectNear(glm::transpose(r) * r * glm::vec3(1, 2, 3), {1, 2, 3});  // rigid
            if (std::abs(pitch) < 90) {
                EXPECT_GT((r * glm::vec3(0, 1, 0)).y, 0.0f);
            }
        }
    }
}

TEST(RenderCamera, ProjectionUsesTheVerticalFieldOfView) {
    graph::Camera c = camera(0, 0);
    c.fov = 60;
    const glm::mat4 p = render::projectionMatrix(c, 2.0f);
    const float z = 3.0f, half = std::tan(glm::radians(30.0f));
    const glm::vec4 top = p * glm::vec4(0, half * z, -z, 1);
    const glm::vec4 right = p * glm::vec4(2.0f * half * z, 0, -z, 1);
    EXPECT_NEAR(top.y / top.w, 1.0f, 1e-5f);
    EXPECT_NEAR(right.x / right.w, 1.0f, 1e-5f);
    const glm::vec4 origin = p * glm::vec4(0, 0, -z, 1);
    EXPECT_GT(origin.z / origin.w, -1.0f);  // between the clip planes
    EXPECT_LT(origin.z / origin.w, 1.0f);
}

TEST(RenderCamera, ModelScalesFirstThenRotatesXThenYThenZ) {
    graph::ModelTransform scaleThenRotate;
    scaleThenRotate.scale = {2, 1, 1};
    scaleThenRotate.rotation = {0, 0, 90};
    expectNear(transformPoint(render::modelMatrix(scaleThenRotate), {1, 0, 0}), {0, 2, 0});

    graph::ModelTransform xThenY;
    xThenY.rotation = {90, 90, 0};
    // X first takes +Y to +Z, then Y takes +Z to +X (the other order would leave +Z).
    expectNear(transformPoint(render::modelMatrix(xThenY), {0, 1, 0}), {1, 0, 0});
}

TEST(RenderCamera, NormalMatrixOfNonUniformScaleIsTheInverseTranspose) {
    graph::ModelTransform model;
    model.scale = {2.0, 0.5, 1.0};
    model.rotation = {10, 30, 20};
    const glm::mat4 modelView = render::viewMatrix(camera(25, 15)) * render::modelMatrix(model);
    const glm::mat3 n = render::normalMatrix(modelView);
    const glm::mat3 m(modelView);
    // N = M^-T  <=>  N^T M = I.
    const glm::mat3 product = glm::transpose(n) * m;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(product[i][j], i == j ? 1.0f : 0.0f, 1e-5f);
    }
    float difference = 0.0f;
    for (int i = 0; i < 3; ++i) difference = std::max(difference, glm::length(n[i] - m[i]));
    EXPECT_GT(difference, 0.1f) << "with non-uniform scale M^-T must differ from M";
    // What it is for: a normal carried by N stays perpendicular to tangents carried by M.
    const glm::vec3 normal = glm::normalize(glm::vec3(1, 1, 1));
    const glm::vec3 tangent = glm::normalize(glm::vec3(1, -1, 0));
    EXPECT_NEAR(glm::dot(n * normal, m * tangent), 0.0f, 1e-5f);
    EXPECT_GT(std::abs(glm::dot(glm::normalize(m * normal), glm::normalize(m * tangent))), 0.1f);
}

TEST(RenderCamera, LightsAreCarriedIntoEyeSpace) {
    graph::Light point;
    point.position = {0, 0, 0};
    point.color = {1, 0.5, 0.25};
    point.intensity = 2.0;
    graph::Light directional;
    directional.type = graph::LightType::Directional;
    directional.direction = {-1, 0, 0};
    graph::Light spot;
    spot.type = graph::LightType::Spot;
    spot.spotAngle = 40;
    spot.spotBlend = 0.25;
    const std::vector<graph::Light> lights = {point, directional, spot, point, point};

    const render::EyeLights eye = render::eyeSpaceLights(lights, render::viewMatrix(camera(90, 0)));
    EXPECT_EQ(eye.count, 4);  // the fifth is dropped
    EXPECT_EQ(eye.type[0], 0);
    EXPECT_EQ(eye.type[1], 1);
    EXPECT_EQ(eye.type[2], 2);
    expectNear(eye.position[0], {0, 0, -3});
    expectNear(eye.color[0], {2, 1, 0.5f});
    // Seen from the camera on +X, light travelling towards -X goes straight away from it.
    expectNear(eye.direction[1], {0, 0, -1});
    EXPECT_NEAR(eye.spot[2].x, std::cos(glm::radians(40.0f)), 1e-6f);
    EXPECT_NEAR(eye.spot[2].y, std::cos(glm::radians(30.0f)), 1e-6f);
    expectNear(eye.attenuation[0], {1, 0, 0});
}

}  // namespace
