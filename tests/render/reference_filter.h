// The lecture's ground truth for texture minification: each pixel the average of the texture over
// the pixel's footprint, computed on the CPU by supersampling the pixel (n x n stratified samples
// through the same camera, plane and uv transform as the GPU render, the texture read bilinearly
// at level 0 with GL's repeat wrap, averaged in linear light). MIP mapping and anisotropic
// filtering are approximations of exactly this.
#pragma once

#include <glm/glm.hpp>

#include "graph/preview.h"
#include "render/image.h"
#include "render/texture_cache.h"

namespace rendertest {

// The uv_transform node's inputs (shaders/nodes/uv_transform.glsl).
struct UvTransform {
    glm::dvec2 scale{1.0, 1.0};
    glm::dvec2 offset{0.0, 0.0};
    double rotationDegrees = 0.0;
};

struct ReferenceOptions {
    // Samples across and down each pixel. At a grazing angle a footprint is long down the screen:
    // it needs many more samples that way, or the reference aliases itself.
    int samplesX = 16, samplesY = 64;
    int firstRow = 0, endRow = -1;  // the rows computed (-1: to the bottom); the others stay black
};

// A size x size image (rows top to bottom, linear light) of `texture` (level 0 of its chain) on
// preview.mesh == "plane" seen through preview.camera with preview.model; pixels (and samples)
// that miss the plane show the background. `coverage`, if given, gets each pixel's fraction of
// samples that hit the plane.
render::Image referenceFilteredPlane(const render::MipChain& texture, const graph::Preview& preview,
                                     const UvTransform& uv, int size, const ReferenceOptions& options = {},
                                     std::vector<float>* coverage = nullptr);

}  // namespace rendertest
