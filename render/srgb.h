// The sRGB transfer function (IEC 61966-2-1), both ways, for texture decoding and image encoding.
#pragma once

#include <cmath>

namespace render {

// Encoded sRGB value in [0,1] -> linear light.
inline float srgbToLinear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

// Linear light -> encoded sRGB; clamps to [0,1] first, as an 8-bit image can hold nothing else.
inline float linearToSrgb(float v) {
    v = v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
    return v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

// NaN-safe rounding to a byte of a value in [0,1] (clamped).
inline unsigned char toByte(float v) {
    if (!(v > 0.0f)) return 0;
    if (v >= 1.0f) return 255;
    return static_cast<unsigned char>(v * 255.0f + 0.5f);
}

}  // namespace render
