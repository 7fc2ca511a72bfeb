// The preview's environment light as an image: the procedural sky the project makes, or an
// equirectangular HDR/EXR file (row 0 straight up, +Y; the centre column looks along -Z).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "render/image.h"

namespace render {

// Radiance of the procedural sky along unit direction `d` (the map's frame): a ground below the
// horizon, a sky brightening towards it, and a sun behind the default camera, up and to the right,
// so that a mirror sphere seen from the front shows it.
glm::vec3 proceduralSky(const glm::vec3& d);
constexpr int kSkyWidth = 512;
constexpr int kSkyHeight = 256;

// Equirectangular coordinates (s, t in [0, 1], t = 0 the top row) to a unit direction and back.
glm::vec3 equirectDirection(float s, float t);
glm::vec2 equirectCoordinates(const glm::vec3& d);

// proceduralSky() over a kSkyWidth x kSkyHeight map, sampled at texel centres.
Image makeProceduralSky();

// An environment file read as linear RGB (alpha 1); errors name the file. Past kMaxEnvironmentSide
// texels a side it is refused: 8192 x 4096 is already 512 MiB of floats held twice while it loads.
constexpr int kMaxEnvironmentSide = 8192;
std::optional<Image> readEnvironmentFile(const std::filesystem::path& file, std::string* error);

}  // namespace render
