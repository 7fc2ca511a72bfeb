// The preview's environment light as an image: the procedural sky the project makes, or an
// equirectangular HDR/EXR file (row 0 straight up, +Y; the centre column looks along -Z).
#pragma once

#include <array>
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

// Nine real spherical-harmonic coefficients (bands 0 to 2) of a map's radiance, per channel, in
// the order (l, m) = (0, 0), (1, -1), (1, 0), (1, 1), (2, -2), (2, -1), (2, 0), (2, 1), (2, 2).
using SphericalHarmonics9 = std::array<glm::vec3, 9>;

// The nine basis functions at unit direction `d` of the map's frame, in that order.
std::array<float, 9> sphericalHarmonicsBasis(const glm::vec3& d);

// The radiance of an equirectangular map projected onto the nine basis functions: each texel
// weighted by the exact solid angle it covers (its rows are bands of latitude).
SphericalHarmonics9 projectOntoSphericalHarmonics(const Image& map);

// The coefficients that give irradiance over pi when dotted with the basis: each band times
// A_l / pi, A_l the clamped cosine's own coefficients (Ramamoorthi and Hanrahan 2001: pi, 2 pi/3,
// pi/4). What shaders/lib/environment.glsl's u_environment_sh holds.
SphericalHarmonics9 diffuseCoefficients(const SphericalHarmonics9& radiance);

// Irradiance at unit normal `n` over pi: the light a Lambert surface of albedo 1 reflects there
// (1 everywhere under a uniform radiance of 1), from diffuseCoefficients() as the shader does it.
glm::vec3 diffuseLight(const SphericalHarmonics9& diffuse, const glm::vec3& n);

}  // namespace render
