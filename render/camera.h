// Preview scene transforms (DESIGN.md "Preview scene conventions"): view, projection, model, normal matrix, eye-space lights.
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "graph/preview.h"

namespace render {

// World-space position of the camera: yaw 0, pitch 0 is (0, 0, distance); yaw turns it about +Y
// (positive yaw towards +X), pitch raises it towards +Y.
glm::vec3 cameraPosition(const graph::Camera& camera);

// World -> eye. The camera looks at the origin with +Y as up; built from rotations rather than
// lookAt so that pitch = +-90 degrees stays well defined.
glm::mat4 viewMatrix(const graph::Camera& camera);

// Perspective with camera.fov as the vertical field of view; near and far planes scale with the
// camera distance so that depth precision does not depend on how far away the mesh is.
glm::mat4 projectionMatrix(const graph::Camera& camera, float aspect);

// Object -> world: scale first, then rotate about X, then Y, then Z (degrees).
glm::mat4 modelMatrix(const graph::ModelTransform& model);

// (M)^-T of the upper 3x3 of a model-view matrix: what carries normals, so that they stay
// perpendicular to surfaces under non-uniform scale.
glm::mat3 normalMatrix(const glm::mat4& modelView);

// Eye space to an environment map's frame: the view's inverse rotation, then the map turned by
// `rotation` degrees about +Y (so the picture on the map turns that way around the scene).
glm::mat3 environmentFromEye(const graph::Camera& camera, double rotation);

// The scene's lights as the uniforms of shaders/lib/scene.glsl expect them, in eye space.
constexpr int kMaxLights = 4;  // SG_MAX_LIGHTS
struct EyeLights {
    int count = 0;  // lights beyond kMaxLights are dropped
    std::array<int, kMaxLights> type{};  // SG_LIGHT_POINT, _DIRECTIONAL, _SPOT
    std::array<glm::vec3, kMaxLights> position{};
    std::array<glm::vec3, kMaxLights> direction{};  // the way the light travels
    std::array<glm::vec3, kMaxLights> color{};      // colour times intensity
    std::array<glm::vec3, kMaxLights> attenuation{};
    std::array<glm::vec2, kMaxLights> spot{};  // cos(outer half-angle), cos(inner half-angle)
};
// Positions are carried by the view matrix, directions by its rotation part.
EyeLights eyeSpaceLights(const std::vector<graph::Light>& lights, const glm::mat4& view);

}  // namespace render
