// Height map -> tangent-space normal map, consistent with the bump node on the same height.
#pragma once

#include <string>
#include <vector>

namespace render {

struct HeightField {
    int width = 0;
    int height = 0;
    std::vector<float> values;  // row 0 at the top of the image (t = 1), as images are stored
};

// The tangent-space normal of Blinn's formula for a surface whose texture spans `extent` units
// along s and t (|dp/ds| = |dp/dt| = extent; the preview plane's is 2): with b = strength * h,
// n = normalize(-b_s / extent, -b_t / extent, 1), b_s and b_t by central differences (wrapping,
// as the texture repeats). Returns RGB = (n + 1) / 2 per pixel, rows as in `field`.
std::vector<float> bakeNormalMap(const HeightField& field, double strength, double extent);

// Reads the first channel of an image as heights (as stored, no colour decoding), bakes, and
// writes RGB atomically: 16-bit for PNG and TIFF, float for EXR. False with *error on failure.
bool bakeNormalMapFile(const std::string& heightPath, const std::string& normalPath, double strength, double extent,
                       std::string* error);

}  // namespace render
