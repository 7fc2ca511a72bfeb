// Writing rendered images: PNG/JPEG sRGB-encoded 8-bit, EXR linear and unclamped; atomically.
#pragma once

#include <string>

#include "render/image.h"

namespace render {

struct WriteOptions {
    bool exrHalf = true;  // EXR channels as half floats (else 32-bit float)
};

// Writes `image` to `path`, the format chosen by the extension (case-insensitive): .png (RGBA)
// and .jpg/.jpeg (RGB, quality 95) through the sRGB transfer function, clamped to [0,1], alpha
// left linear; .exr holds the linear values as they are. The file is written next to its
// destination under a temporary name and renamed over it, so a failure never leaves a
// truncated image (nor the temporary) behind. Unknown extensions and I/O failures return false.
bool writeImage(const std::string& path, const Image& image, std::string* error,
                const WriteOptions& options = WriteOptions{});

}  // namespace render
