// Texture previews: the MIP levels made on a thread, the one that fits kept, sRGB-encoded on the CPU.
#include "editor/texture_preview.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "editor/wake.h"
#include "render/srgb.h"
#include "render/mip_chain.h"

namespace editor {

TexturePreview loadTexturePreview(const std::string& path, const std::string& colorspace) {
    TexturePreview preview;
    int keep = -1;  // the largest level that fits: the levels are already filtered in linear light
    render::MipSink sink;
    sink.begin = [&](const render::MipFormat& format, std::string*) {
        preview.width = format.width;
        preview.height = format.height;
        preview.levels = format.levels;
        for (keep = 0; keep + 1 < format.levels; ++keep)
            if ((format.width >> keep) <= TexturePreview::kSize && (format.height >> keep) <= TexturePreview::kSize) break;
        preview.previewWidth = std::max(1, format.width >> keep);
        preview.previewHeight = std::max(1, format.height >> keep);
        preview.rgba.resize(static_cast<std::size_t>(preview.previewWidth) * static_cast<std::size_t>(preview.previewHeight) * 4);
        return true;
    };
    sink.rows = [&](int level, int first, int count, const float* rgba, std::string*) {
        if (level != keep) return true;
        const std::size_t offset = static_cast<std::size_t>(first) * static_cast<std::size_t>(preview.previewWidth) * 4;
        const std::size_t values = static_cast<std::size_t>(count) * static_cast<std::size_t>(preview.previewWidth) * 4;
        for (std::size_t i = 0; i < values; ++i)
            preview.rgba[offset + i] = render::toByte(i % 4 == 3 ? rgba[i] : render::linearToSrgb(rgba[i]));
        return true;
    };
    std::string error;
    if (!render::streamMipLevels(path, colorspace, sink, &error)) {
        preview = TexturePreview{};
        preview.error = error.empty() ? "cannot read " + path : error;
    }
    return preview;
}

const TexturePreview* TexturePreviews::get(const std::string& path, const std::string& colorspace) {
    std::error_code ec;
    const auto modified = std::filesystem::last_write_time(path, ec);
    const std::string key = path + '\0' + colorspace + '\0' +
                            (ec ? std::string("missing") : std::to_string(modified.time_since_epoch().count()));
    auto found = m_loads.find(key);
    if (found == m_loads.end())
        found = m_loads.emplace(key, std::async(std::launch::async, loadTexturePreview, path, colorspace).share()).first;
    if (found->second.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
        requestFrameWithin(0.05);  // the editor sleeps while idle: look again soon
        return nullptr;
    }
    return &found->second.get();
}

}  // namespace editor
