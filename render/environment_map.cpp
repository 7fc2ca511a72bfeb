// Environment images: the procedural sky and files through OpenImageIO.
#include "render/environment_map.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <new>

#include <OpenImageIO/imageio.h>

namespace render {

namespace {

constexpr float kPi = 3.14159265358979323846f;

glm::vec3 sunDirection() { return glm::normalize(glm::vec3(0.45f, 0.55f, 0.7f)); }

}  // namespace

glm::vec3 proceduralSky(const glm::vec3& d) {
    const glm::vec3 horizon(0.85f, 0.88f, 0.92f), zenith(0.18f, 0.36f, 0.8f), ground(0.24f, 0.21f, 0.18f);
    const float up = std::clamp(d.y, -1.0f, 1.0f);
    const glm::vec3 sky = glm::mix(horizon, zenith, std::sqrt(std::max(up, 0.0f)));
    const glm::vec3 below = glm::mix(horizon * 0.5f, ground, std::min(1.0f, std::sqrt(std::max(-up, 0.0f)) * 2.0f));
    // A soft horizon line a few degrees wide, rather than a step the MIP levels would ring on.
    const float t = std::clamp((up + 0.02f) / 0.04f, 0.0f, 1.0f);
    glm::vec3 c = glm::mix(below, sky, t * t * (3.0f - 2.0f * t));
    const float sun = std::max(glm::dot(d, sunDirection()), 0.0f);
    c += glm::vec3(1.0f, 0.92f, 0.8f) * (0.35f * std::pow(sun, 32.0f) + (sun > std::cos(0.05f) ? 12.0f : 0.0f));
    return c;
}

glm::vec3 equirectDirection(float s, float t) {
    const float phi = (s - 0.5f) * 2.0f * kPi, theta = t * kPi;
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

glm::vec2 equirectCoordinates(const glm::vec3& d) {
    const glm::vec3 n = glm::normalize(d);
    return {0.5f + std::atan2(n.x, -n.z) / (2.0f * kPi), std::acos(std::clamp(n.y, -1.0f, 1.0f)) / kPi};
}

Image makeProceduralSky() {
    Image image;
    image.width = kSkyWidth;
    image.height = kSkyHeight;
    image.pixels.resize(static_cast<size_t>(kSkyWidth) * kSkyHeight * 4);
    for (int y = 0; y < kSkyHeight; ++y)
        for (int x = 0; x < kSkyWidth; ++x) {
            const glm::vec3 c = proceduralSky(equirectDirection((x + 0.5f) / kSkyWidth, (y + 0.5f) / kSkyHeight));
            float* p = &image.pixels[(static_cast<size_t>(y) * kSkyWidth + x) * 4];
            p[0] = c.r;
            p[1] = c.g;
            p[2] = c.b;
            p[3] = 1.0f;
        }
    return image;
}

std::optional<Image> readEnvironmentFile(const std::filesystem::path& file, std::string* error) {
    auto fail = [&](const std::string& why) -> std::optional<Image> {
        if (error) *error = "environment file " + file.string() + ": " + why;
        return std::nullopt;
    };
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(file.string());
    if (!in) return fail(OIIO::geterror().empty() ? "cannot be read" : OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.width > kMaxEnvironmentSide || spec.height > kMaxEnvironmentSide ||
        spec.nchannels <= 0)
        return fail(std::to_string(spec.width) + "x" + std::to_string(spec.height) + " is outside 1 to " +
                    std::to_string(kMaxEnvironmentSide) + " texels a side");
    const int channels = spec.nchannels;
    std::vector<float> data;
    Image image;
    try {
        data.resize(static_cast<size_t>(spec.width) * spec.height * channels);
        image.pixels.resize(static_cast<size_t>(spec.width) * spec.height * 4);
    } catch (const std::bad_alloc&) {
        return fail("not enough memory for " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " texels");
    }
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data())) return fail(in->geterror());
    image.width = spec.width;
    image.height = spec.height;
    for (size_t i = 0; i < static_cast<size_t>(spec.width) * spec.height; ++i) {
        const float* s = &data[i * channels];
        for (int c = 0; c < 3; ++c) {
            const float v = s[channels >= 3 ? c : 0];
            // Negative or not-a-number radiance would spread through every MIP level.
            image.pixels[i * 4 + c] = std::isfinite(v) ? std::max(v, 0.0f) : 0.0f;
        }
        image.pixels[i * 4 + 3] = 1.0f;
    }
    return image;
}

std::array<float, 9> sphericalHarmonicsBasis(const glm::vec3& d) {
    const float x = d.x, y = d.y, z = d.z;
    return {0.282095f,         0.488603f * y,     0.488603f * z,
            0.488603f * x,     1.092548f * x * y, 1.092548f * y * z,
            0.315392f * (3.0f * z * z - 1.0f), 1.092548f * x * z, 0.546274f * (x * x - y * y)};
}

SphericalHarmonics9 projectOntoSphericalHarmonics(const Image& map) {
    // Sums in double: a 8192 x 4096 map adds 33M terms per coefficient.
    std::array<glm::dvec3, 9> sum{};
    const double dPhi = 2.0 * kPi / map.width;
    for (int y = 0; y < map.height; ++y) {
        // A texel row spans theta in [y, y + 1] * pi / height: its solid angle is
        // dphi * (cos theta0 - cos theta1), exact however coarse the map is.
        const double solidAngle =
            dPhi * (std::cos(kPi * static_cast<double>(y) / map.height) - std::cos(kPi * static_cast<double>(y + 1) / map.height));
        for (int x = 0; x < map.width; ++x) {
            const auto basis = sphericalHarmonicsBasis(equirectDirection((x + 0.5f) / map.width, (y + 0.5f) / map.height));
            const auto texel = map.at(x, y);
            const glm::dvec3 radiance(texel[0], texel[1], texel[2]);
            for (int k = 0; k < 9; ++k) sum[k] += radiance * (solidAngle * basis[k]);
        }
    }
    SphericalHarmonics9 coefficients;
    for (int k = 0; k < 9; ++k) coefficients[k] = glm::vec3(sum[k]);
    return coefficients;
}

SphericalHarmonics9 diffuseCoefficients(const SphericalHarmonics9& radiance) {
    SphericalHarmonics9 diffuse = radiance;
    for (int k = 1; k < 4; ++k) diffuse[k] *= 2.0f / 3.0f;
    for (int k = 4; k < 9; ++k) diffuse[k] *= 0.25f;
    return diffuse;
}

glm::vec3 diffuseLight(const SphericalHarmonics9& diffuse, const glm::vec3& n) {
    const auto basis = sphericalHarmonicsBasis(n);
    glm::vec3 sum(0.0f);
    for (int k = 0; k < 9; ++k) sum += diffuse[k] * basis[k];
    return glm::max(sum, glm::vec3(0.0f));
}

}  // namespace render
