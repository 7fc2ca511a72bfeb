// Supersampled footprint averages: rays from the camera through sub-pixel positions onto the plane.
#include "reference_filter.h"

#include <algorithm>
#include <cmath>

#include "render/camera.h"

namespace rendertest {

namespace {

// GL's bilinear lookup at level 0 with GL_REPEAT: texel centres at (i + 0.5) / width.
glm::dvec3 bilinear(const render::MipChain::Level& level, glm::dvec2 uv) {
    const double x = uv.x * level.width - 0.5, y = uv.y * level.height - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const double ax = x - fx, ay = y - fy;
    auto texel = [&](long i, long j) {
        const long w = level.width, h = level.height;
        const long ii = ((i % w) + w) % w, jj = ((j % h) + h) % h;  // rows are bottom-up: t = 0 is row 0
        const float* p = &level.rgba[(static_cast<size_t>(jj) * static_cast<size_t>(w) + static_cast<size_t>(ii)) * 4];
        return glm::dvec3(p[0], p[1], p[2]);
    };
    const long i = static_cast<long>(fx), j = static_cast<long>(fy);
    return (1 - ay) * ((1 - ax) * texel(i, j) + ax * texel(i + 1, j)) + ay * ((1 - ax) * texel(i, j + 1) + ax * texel(i + 1, j + 1));
}

}  // namespace

render::Image referenceFilteredPlane(const render::MipChain& texture, const graph::Preview& preview, const UvTransform& uv,
                                     int size, const ReferenceOptions& options, std::vector<float>* coverage) {
    const glm::dmat4 model(render::modelMatrix(preview.model));
    const glm::dmat4 view(render::viewMatrix(preview.camera));
    const glm::dmat4 projection(render::projectionMatrix(preview.camera, 1.0f));
    // Clip space -> object space, so that rays meet the plane where it is defined: z = 0, |x|, |y| <= 1.
    const glm::dmat4 clipToObject = glm::inverse(projection * view * model);
    const double a = glm::radians(uv.rotationDegrees);
    const glm::dmat2 rotate(std::cos(a), std::sin(a), -std::sin(a), std::cos(a));
    const glm::dvec3 background(preview.background[0], preview.background[1], preview.background[2]);

    render::Image image;
    image.width = image.height = size;
    image.pixels.assign(static_cast<size_t>(size) * static_cast<size_t>(size) * 4, 0.0f);
    if (coverage) coverage->assign(static_cast<size_t>(size) * static_cast<size_t>(size), 0.0f);
    const int nx = options.samplesX, ny = options.samplesY;
    const int endRow = options.endRow < 0 ? size : std::min(size, options.endRow);
    for (int py = std::max(0, options.firstRow); py < endRow; ++py) {
        for (int px = 0; px < size; ++px) {
            glm::dvec3 sum(0.0);
            int hits = 0;
            for (int sy = 0; sy < ny; ++sy) {
                for (int sx = 0; sx < nx; ++sx) {
                    // Stratified: the centre of each of nx x ny cells of the pixel.
                    const double ndcX = (px + (sx + 0.5) / nx) / size * 2.0 - 1.0;
                    const double ndcY = 1.0 - (py + (sy + 0.5) / ny) / size * 2.0;
                    glm::dvec4 nearPoint = clipToObject * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
                    glm::dvec4 farPoint = clipToObject * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
                    const glm::dvec3 from = glm::dvec3(nearPoint) / nearPoint.w, to = glm::dvec3(farPoint) / farPoint.w;
                    const glm::dvec3 d = to - from;
                    const double t = std::abs(d.z) < 1e-15 ? -1.0 : -from.z / d.z;
                    const glm::dvec3 hit = from + t * d;
                    if (t < 0.0 || t > 1.0 || std::abs(hit.x) > 1.0 || std::abs(hit.y) > 1.0) {
                        sum += background;
                        continue;
                    }
                    ++hits;
                    const glm::dvec2 st((hit.x + 1.0) * 0.5, (hit.y + 1.0) * 0.5);  // the plane's (s, t)
                    const glm::dvec2 looked = rotate * ((st - 0.5) * uv.scale) + 0.5 + uv.offset;
                    sum += bilinear(texture.levels[0], looked);
                }
            }
            float* out = &image.pixels[(static_cast<size_t>(py) * static_cast<size_t>(size) + static_cast<size_t>(px)) * 4];
            const glm::dvec3 mean = sum / static_cast<double>(nx * ny);
            out[0] = static_cast<float>(mean.x);
            out[1] = static_cast<float>(mean.y);
            out[2] = static_cast<float>(mean.z);
            out[3] = 1.0f;
            if (coverage) (*coverage)[static_cast<size_t>(py) * static_cast<size_t>(size) + static_cast<size_t>(px)] =
                static_cast<float>(hits) / static_cast<float>(nx * ny);
        }
    }
    return image;
}

}  // namespace rendertest
