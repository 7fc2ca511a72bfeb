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

// The built-in meshes.
inline const std::vector<std::string>& meshNames() {
    static const std::vector<std::string> names = {"sphere", "plane", "cube", "torus"};
    return names;
}

// The mesh files the preview reads (through Assimp), by extension in lower case.
inline const std::vector<std::string>& meshFileExtensions() {
    static const std::vector<std::string> extensions = {".obj", ".gltf", ".glb", ".ply", ".fbx"};
    return extensions;
}

// A preview.mesh that is not a built-in name is a mesh file's path (a version 2 feature).
bool isMeshFile(const std::string& mesh);
// The file's extension in lower case, with its dot (".obj"); "" if none.
std::string lowerExtension(const std::string& path);
// Whether `path` ends in one of meshFileExtensions(), in any case.
bool hasMeshFileExtension(const std::string& path);

// Light from all around (DESIGN.md, "Meshes and environment light"): an equirectangular image
// whose top row is straight up (+Y) and whose centre column looks along -Z, or with no file the
// procedural sky the renderer makes. Format version 2.
struct Environment {
    bool enabled = false;
    std::string file;        // "" for the procedural sky; else relative to the graph's folder
    double rotation = 0.0;   // degrees about +Y
    double intensity = 1.0;  // scales its radiance
    bool background = false; // shown behind the mesh instead of Preview::background
    bool operator==(const Environment& o) const {
        return enabled == o.enabled && file == o.file && rotation == o.rotation && intensity == o.intensity &&
               background == o.background;
    }
    bool operator!=(const Environment& o) const { return !(*this == o); }
};

struct Preview {
    std::string mesh = "sphere";  // a built-in name, or a mesh file relative to the graph's folder
    std::string detail = "fine";  // mesh tessellation: "fine", or "coarse" to show per-vertex shading
    Camera camera;
    std::vector<Light> lights{Light{}};
    Vec3d background{0.1, 0.1, 0.12};
    ModelTransform model;
    Environment environment;
};

}  // namespace graph
