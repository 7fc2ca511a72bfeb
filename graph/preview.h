// The preview scene a graph is shown in: mesh, camera, lights, model transform, background.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace graph {

using Vec3d = std::array<double, 3>;

struct Camera {
    double yaw = 0.0;       // degrees about +Y; 0 puts the camera on +Z
    double pitch = 0.0;     // degrees, raises the camera
    double distance = 3.0;  // from the origin
    double fov = 45.0;      // vertical, degrees
};

enum class LightType { Point, Directional, Spot };

// A light in world coordinates; the renderer carries it into eye space.
struct Light {
    LightType type = LightType::Point;
    Vec3d position{2.0, 3.0, 4.0};      // point, spot
    Vec3d direction{0.0, -1.0, -1.0};   // directional, spot: the way the light travels
    Vec3d color{1.0, 1.0, 1.0};
    double intensity = 1.0;
    Vec3d attenuation{1.0, 0.0, 0.0};   // constant, linear, quadratic (OpenGL's model)
    double spotAngle = 30.0;            // spot: half-angle of the cone, degrees
    double spotBlend = 0.15;            // spot: fraction of the cone that fades out
};

struct ModelTransform {
    Vec3d scale{1.0, 1.0, 1.0};
    Vec3d rotation{0.0, 0.0, 0.0};  // degrees about X, then Y, then Z
};

inline const std::vector<std::string>& meshNames() {
    static const std::vector<std::string> names = {"sphere", "plane", "cube", "torus"};
    return names;
}

struct Preview {
    std::string mesh = "sphere";
    std::string detail = "fine";  // mesh tessellation: "fine", or "coarse" to show per-vertex shading
    Camera camera;
    std::vector<Light> lights{Light{}};
    Vec3d background{0.1, 0.1, 0.12};
    ModelTransform model;
};

}  // namespace graph
