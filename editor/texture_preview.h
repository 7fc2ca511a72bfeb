// The inspector's texture thumbnail, read off the UI thread: OpenImageIO and the MIP chain take a
// while for a large image (hundreds of ms), so each file is loaded on a thread of its own and
// shown once it is ready. Previews are kept per (file, colorspace, modification time), so an
// edited file is read again.
#pragma once

#include <future>
#include <map>
#include <string>
#include <vector>

namespace editor {

struct TexturePreview {
    std::string error;  // why the file could not be read; "" when it was
    int width = 0, height = 0, levels = 0;  // the texture as the renderer would have it
    // An sRGB-encoded RGBA8 copy at most kSize wide and high, rows bottom-up (GL's order).
    int previewWidth = 0, previewHeight = 0;
    std::vector<unsigned char> rgba;

    static constexpr int kSize = 128;
};

// The texture read as the renderer reads it (render::streamMipLevels), reduced to the MIP level
// that fits kSize and encoded for display; only that level is kept. Runs anywhere: no GL.
TexturePreview loadTexturePreview(const std::string& path, const std::string& colorspace);

class TexturePreviews {
public:
    // The preview of `path` read with `colorspace`, or null while it is being read.
    const TexturePreview* get(const std::string& path, const std::string& colorspace);

private:
    std::map<std::string, std::shared_future<TexturePreview>> m_loads;  // by path, colorspace, mtime
};

}  // namespace editor
