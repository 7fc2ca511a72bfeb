// Preview camera, model and light transforms with GLM.
#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace render {

namespace {

glm::vec3 toVec3(const graph::Vec3d& v) {
    return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

// Camera -> world: a camera at (0, 0, distance) looking down -Z, pitched up, then yawed.
glm::mat4 cameraToWorld(const graph::Camera& camera) {
    glm::mat4 m(1.0f);
    m = glm::rotate(m, glm::radians(static_cast<float>(camera.yaw)), glm::vec3(0, 1, 0));
    // Rotating about +X by -pitch lifts a point on +Z towards +Y.
    m = glm::rotate(m, glm::radians(-static_cast<float>(camera.pitch)), glm::vec3(1, 0, 0));
    m = glm::translate(m, glm::vec3(0.0f, 0.0f, static_cast<float>(camera.distance)));
    return m;
}

}  // namespace

glm::vec3 cameraPosition(const graph::Camera& camera) { return glm::vec3(cameraToWorld(camera)[3]); }

glm::mat4 viewMatrix(const graph::Camera& camera) { return glm::affineInverse(cameraToWorld(camera)); }

glm::mat4 projectionMatrix(const graph::Camera& camera, float aspect) {
    const float distance = std::max(static_cast<float>(camera.distance), 1e-3f);
    // The meshes fit in a radius of about 2 (more under model scale): the near plane is well in
    // front of them and the far plane well behind.
    const float nearPlane = distance * 0.01f;
    const float farPlane = distance * 10.0f + 100.0f;
    return glm::perspective(glm::radians(static_cast<float>(camera.fov)), aspect, nearPlane, farPlane);
}

glm::mat4 modelMatrix(const graph::ModelTransform& model) {
    const glm::vec3 r = toVec3(model.rotation);
    glm::mat4 m(1.0f);
    // Matrices compose right to left: the scale acts first, the Z rotation last.
    m = glm::rotate(m, glm::radians(r.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(r.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(r.x), glm::vec3(1, 0, 0));
    m = glm::scale(m, toVec3(model.scale));
    return m;
}

glm::mat3 normalMatrix(const glm::mat4& modelView) { return glm::inverseTranspose(glm::mat3(modelView)); }

EyeLights eyeSpaceLights(const std::vector<graph::Light>& lights, const glm::mat4& view) {
    EyeLights eye;
    eye.count = std::min(static_cast<int>(lights.size()), kMaxLights);
    const glm::mat3 rotation(view);
    for (int i = 0; i < eye.count; ++i) {
        const graph::Light& light = lights[static_cast<std::size_t>(i)];
        switch (light.type) {
            case graph::LightType::Point: eye.type[i] = 0; break;
            case graph::LightType::Directional: eye.type[i] = 1; break;
            case graph::LightType::Spot: eye.type[i] = 2; break;
        }
        eye.position[i] = glm::vec3(view * glm::vec4(toVec3(light.position), 1.0f));
        eye.direction[i] = rotation * toVec3(light.direction);
        eye.color[i] = toVec3(light.color) * static_cast<float>(light.intensity);
        eye.attenuation[i] = toVec3(light.attenuation);
        const float outer = glm::radians(static_cast<float>(light.spotAngle));
        const float inner = outer * (1.0f - static_cast<float>(light.spotBlend));
        eye.spot[i] = {std::cos(outer), std::cos(inner)};
    }
    return eye;
}

glm::mat3 environmentFromEye(const graph::Camera& camera, double rotation) {
    const glm::mat3 worldFromEye = glm::transpose(glm::mat3(viewMatrix(camera)));
    const float a = glm::radians(static_cast<float>(-rotation));
    // Column-major: rotation about +Y by a.
    const glm::mat3 turn(std::cos(a), 0.0f, -std::sin(a), 0.0f, 1.0f, 0.0f, std::sin(a), 0.0f, std::cos(a));
    return turn * worldFromEye;
}

}  // namespace render
