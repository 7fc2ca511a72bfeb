// Texture files to linear-light MIP levels: read through OpenImageIO's ImageCache a band of rows at a
// time, each level filtered from the one before in bands, so that no level but the next one is
// ever whole in memory.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace render {

// A texture's levels on the CPU, in linear light, RGBA float, each level's rows bottom-up (GL's
// order: the image's top row ends up at t = 1, so a picture stands upright on the plane).
struct MipChain {
    struct Level {
        int width = 0;
        int height = 0;
        std::vector<float> rgba;
    };
    std::vector<Level> levels;  // level 0 is the image; each next one halves (floor), down to 1x1
    bool srgb = false;          // uploaded as GL_SRGB8_ALPHA8 (else RGBA16F or RGBA32F)
    bool floatSource = false;   // the file holds 16-bit+ integers or 32-bit floats: keep RGBA32F
};

// What one texture may be. The side is GL's usual maximum; the pixel budget keeps the driver's copy
// of the levels (16 bytes a texel for a float file) and the next level as floats, the two things
// a load holds whole, under about 1.5 GB. A file's header is checked against both before anything
// is allocated.
constexpr int kMaxTextureSide = 16384;
constexpr long long kMaxTexturePixels = 8192LL * 8192LL;

// "" when a width x height image fits the limits above, else the error that names `path`.
std::string checkTextureSize(const std::string& path, long long width, long long height);

// What a texture file becomes, known from its header before any pixel is read.
struct MipFormat {
    int width = 0;
    int height = 0;
    int levels = 0;           // down to 1x1
    int fileLevels = 1;       // how many of them come from the file's own MIP levels, as they are
    bool srgb = false;        // see MipChain
    bool floatSource = false;
};

// Receives a texture's levels while they are made. begin() comes first, once. rows() then gives
// rows [first, first + count) of a level (row 0 at the bottom, as GL counts them): count x width
// RGBA floats in linear light with straight alpha. Every row of every level comes exactly once,
// level 0 first; within a level the bands come in any order, and the pointer is valid only during
// the call. Either callback returning false stops the load (it fills `error` with why).
struct MipSink {
    std::function<bool(const MipFormat& format, std::string* error)> begin;
    std::function<bool(int level, int first, int count, const float* rgba, std::string* error)> rows;
};

// Reads `path` (PNG, JPEG, TIFF, EXR, HDR, anything OpenImageIO reads) and makes its whole MIP
// chain. colorspace "srgb" decodes the file's values to linear before filtering (averaging encoded
// values would darken); "linear" takes them as they are. Grey and grey+alpha become RGBA. A file
// with MIP levels of its own (a tiled TIFF or OpenEXR from maketx) gives those levels, as far as
// their sizes are GL's (each half the last, rounded down); the others are filtered from the level
// before with a Blackman-Harris kernel on alpha-premultiplied values. Never throws: an image over
// the limits, an unreadable one, or memory running out, is an error naming the file.
bool streamMipLevels(const std::string& path, const std::string& colorspace, const MipSink& sink, std::string* error);

// The same levels, all kept (tests and small previews: this is 21 bytes a pixel).
std::optional<MipChain> loadMipChain(const std::string& path, const std::string& colorspace, std::string* error);

}  // namespace render
