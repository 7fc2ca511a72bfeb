// Texture previews: loadMipChain on a thread, the level that fits, sRGB-encoded on the CPU.
#include "editor/texture_preview.h"

#include <chrono>
#include <filesystem>

#include "editor/wake.h"
#include "render/srgb.h"
#include "render/texture_cache.h"

namespace editor {

TexturePreview loadTexturePreview(const std::string& path, const std::string& colorspace) {
    TexturePreview preview;
    std::string error;
    const std::optional<render::MipChain> chain = render::loadMipChain(path, colorspace, &error);
    if (!chain || chain->levels.empty()) {
        preview.error = error.empty() ? "cannot read " + path : error;
        return preview;
    }
    preview.width = chain->levels[0].width;
    preview.height = chain->levels[0].height;
    preview.levels = static_cast<int>(chain->levels.size());
    // The largest level that fits: the chain is already filtered in linear light.
    const render::MipChain::Level* level = &chain->levels.back();
    for (const auto& l : chain->levels)
        if (l.width <= TexturePreview::kSize && l.height <= TexturePreview::kSize) {
            level = &l;
            break;
        }
    preview.previewWidth = level->width;
    preview.previewHeight = level->height;
    preview.rgba.resize(level->rgba.size());
    for (size_t i = 0; i < level->rgba.size(); ++i) {
        preview.rgba[i] = render::toByte(i % 4 == 3 ? level->rgba[i] : render::linearToSrgb(level->rgba[i]));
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
