// The texture cache: MIP levels uploaded band by band as mip_chain makes them, LRU eviction, sampler objects.
#include "render/texture_cache.h"

#include <algorithm>
#include <cstddef>

#include "render/srgb.h"
#include "render/set_error.h"

namespace render {

namespace {

// Name -> GL enum tables; the order is the one error messages list.
using NameTable = std::vector<std::pair<const char*, GLenum>>;

const NameTable& minFilters() {
    static const NameTable table = {{"nearest", GL_NEAREST},
                                    {"linear", GL_LINEAR},
                                    {"nearest_mipmap_nearest", GL_NEAREST_MIPMAP_NEAREST},
                                    {"linear_mipmap_nearest", GL_LINEAR_MIPMAP_NEAREST},
                                    {"nearest_mipmap_linear", GL_NEAREST_MIPMAP_LINEAR},
                                    {"linear_mipmap_linear", GL_LINEAR_MIPMAP_LINEAR}};
    return table;
}

const NameTable& magFilters() {
    static const NameTable table = {{"nearest", GL_NEAREST}, {"linear", GL_LINEAR}};
    return table;
}

const NameTable& wraps() {
    static const NameTable table = {
        {"repeat", GL_REPEAT}, {"clamp_to_edge", GL_CLAMP_TO_EDGE}, {"mirrored_repeat", GL_MIRRORED_REPEAT}};
    return table;
}

std::optional<GLenum> lookup(const NameTable& table, const std::string& name, const codegen::SamplerInfo& info,
                             const char* setting, std::string* error) {
    for (const auto& [n, value] : table) {
        if (name == n) return value;
    }
    std::string valid;
    for (const auto& entry : table) valid += (valid.empty() ? "" : ", ") + std::string(entry.first);
    setError(error, "node \"" + info.node + "\": unknown " + setting + " \"" + name + "\" (expected one of: " +
                        valid + ")");
    return std::nullopt;
}

}  // namespace

std::optional<SamplerState> parseSamplerState(const codegen::SamplerInfo& info, std::string* error) {
    SamplerState state;
    auto minFilter = lookup(minFilters(), info.minFilter, info, "min_filter", error);
    if (!minFilter) return std::nullopt;
    auto magFilter = lookup(magFilters(), info.magFilter, info, "mag_filter", error);
    if (!magFilter) return std::nullopt;
    auto wrapS = lookup(wraps(), info.wrapS, info, "wrap_s", error);
    if (!wrapS) return std::nullopt;
    auto wrapT = lookup(wraps(), info.wrapT, info, "wrap_t", error);
    if (!wrapT) return std::nullopt;
    static const NameTable anisotropies = {{"1", 1}, {"2", 2}, {"4", 4}, {"8", 8}, {"16", 16}};
    auto anisotropy = lookup(anisotropies, info.anisotropy, info, "anisotropy", error);
    if (!anisotropy) return std::nullopt;
    state.anisotropy = static_cast<int>(*anisotropy);
    state.minFilter = *minFilter;
    state.magFilter = *magFilter;
    state.wrapS = *wrapS;
    state.wrapT = *wrapT;
    return state;
}

TextureCache::TextureCache() {
    if (epoxy_gl_version() >= 46 || epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic") ||
        epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic")) {
        GLfloat maximum = 1.0f;
        glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &maximum);
        m_maxAnisotropy = std::clamp(maximum, 1.0f, 16.0f);
    }
}

TextureCache::~TextureCache() { clear(); }

const Texture* TextureCache::texture(const std::string& path, const std::string& colorspace, std::string* error) {
    auto key = std::make_pair(path, colorspace);
    auto found = m_textures.find(key);
    if (found == m_textures.end()) {
        found = m_textures.emplace(std::move(key), load(path, colorspace)).first;
        m_bytes += found->second.bytes;
        found->second.lastUse = m_draw;
        evictPastBudget();
    }
    found->second.lastUse = m_draw;
    if (found->second.texture.id == 0) {
        setError(error, found->second.error);
        return nullptr;
    }
    return &found->second.texture;
}

// Each band of each level goes to GL as it is made: nothing but the level being filtered from is
// ever whole on the CPU.
TextureCache::Entry TextureCache::load(const std::string& path, const std::string& colorspace) {
    Entry entry;
    Texture t;
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    // Uploading must not disturb the texture bound for an earlier sampler on this unit.
    GLint previousBinding = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previousBinding);
    std::vector<unsigned char> bytes;
    MipSink sink;
    sink.begin = [&](const MipFormat& format, std::string* error) {
        if (format.width > maxSize || format.height > maxSize) {
            setError(error, "texture \"" + path + "\" is " + std::to_string(format.width) + "x" +
                                std::to_string(format.height) + ", larger than this GL's limit of " + std::to_string(maxSize));
            return false;
        }
        t.width = format.width;
        t.height = format.height;
        t.levels = format.levels;
        t.internalFormat = format.srgb ? GL_SRGB8_ALPHA8 : (format.floatSource ? GL_RGBA32F : GL_RGBA16F);
        const std::size_t texelBytes = format.srgb ? 4 : (format.floatSource ? 16 : 8);
        glGenTextures(1, &t.id);
        glBindTexture(GL_TEXTURE_2D, t.id);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, t.levels - 1);
        for (int i = 0; i < t.levels; ++i) {
            const int width = std::max(1, t.width >> i);
            const int height = std::max(1, t.height >> i);
            glTexImage2D(GL_TEXTURE_2D, i, static_cast<GLint>(t.internalFormat), width, height, 0, GL_RGBA,
                         format.srgb ? GL_UNSIGNED_BYTE : GL_FLOAT, nullptr);
            entry.bytes += texelBytes * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
        }
        return true;
    };
    sink.rows = [&](int level, int first, int count, const float* rgba, std::string*) {
        const int width = std::max(1, t.width >> level);
        if (t.internalFormat == GL_SRGB8_ALPHA8) {
            // Re-encode so that GL's sRGB decode on lookup gives back the linear values.
            bytes.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(count) * 4);
            for (std::size_t k = 0; k < bytes.size(); ++k)
                bytes[k] = toByte(k % 4 == 3 ? rgba[k] : linearToSrgb(rgba[k]));
            glTexSubImage2D(GL_TEXTURE_2D, level, 0, first, width, count, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
        } else {
            glTexSubImage2D(GL_TEXTURE_2D, level, 0, first, width, count, GL_RGBA, GL_FLOAT, rgba);
        }
        return true;
    };
    const bool loaded = streamMipLevels(path, colorspace, sink, &entry.error);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previousBinding));
    if (loaded) {
        entry.texture = t;
    } else {
        if (t.id) glDeleteTextures(1, &t.id);
        entry.bytes = 0;
    }
    return entry;
}

GLuint TextureCache::sampler(const SamplerState& state) {
    auto found = m_samplers.find(state);
    if (found != m_samplers.end()) return found->second;
    GLuint id = 0;
    glGenSamplers(1, &id);
    glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(state.minFilter));
    glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(state.magFilter));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_S, static_cast<GLint>(state.wrapS));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_T, static_cast<GLint>(state.wrapT));
    // Only when asked: anisotropic filtering is the driver's own filter (llvmpipe's replaces the
    // nearest choices with linear ones, and it made isolated specks along the far rows of a
    // grazing checker when it was on by default), so it is never switched on behind the user's back.
    const bool mipmapped = state.minFilter != GL_NEAREST && state.minFilter != GL_LINEAR;
    if (mipmapped && appliedAnisotropy(state.anisotropy) > 1.0f)
        glSamplerParameterf(id, GL_TEXTURE_MAX_ANISOTROPY_EXT, appliedAnisotropy(state.anisotropy));
    m_samplers.emplace(state, id);
    return id;
}

float TextureCache::appliedAnisotropy(int requested) const {
    return std::min(static_cast<float>(std::max(requested, 1)), m_maxAnisotropy);
}

std::string TextureCache::anisotropyNote(const std::string& node, int requested) const {
    if (appliedAnisotropy(requested) >= static_cast<float>(requested)) return "";
    const int applied = static_cast<int>(appliedAnisotropy(requested));
    return "node \"" + node + "\": anisotropy " + std::to_string(requested) + " is clamped to " + std::to_string(applied) +
           (applied > 1 ? ", this driver's maximum" : " (this driver has no anisotropic filtering)");
}

std::vector<graph::Diagnostic> TextureCache::anisotropyNotes(const std::vector<codegen::SamplerInfo>& samplers) const {
    std::vector<graph::Diagnostic> notes;
    for (const codegen::SamplerInfo& sampler : samplers) {
        std::string ignored;
        const std::optional<SamplerState> state = parseSamplerState(sampler, &ignored);
        const std::string note = state ? anisotropyNote(sampler.node, state->anisotropy) : "";
        if (!note.empty()) notes.push_back({graph::Severity::Warning, note, sampler.node, "anisotropy", "", ""});
    }
    return notes;
}

bool TextureCache::bind(const codegen::SamplerInfo& info, std::string* error) {
    std::optional<SamplerState> state = parseSamplerState(info, error);
    if (!state) return false;
    std::string textureError;
    const Texture* t = texture(info.resolvedFile, info.colorspace, &textureError);
    if (!t) {
        setError(error, "node \"" + info.node + "\": " + textureError);
        return false;
    }
    const auto unit = static_cast<GLuint>(info.unit);
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, t->id);
    glBindSampler(unit, sampler(*state));
    glActiveTexture(GL_TEXTURE0);
    return true;
}

void TextureCache::evictPastBudget() {
    // Least recently used first; what the current draw uses stays whatever it costs.
    while (m_bytes > m_budget) {
        auto oldest = m_textures.end();
        for (auto it = m_textures.begin(); it != m_textures.end(); ++it)
            if (it->second.bytes > 0 && it->second.lastUse < m_draw && (oldest == m_textures.end() || it->second.lastUse < oldest->second.lastUse))
                oldest = it;
        if (oldest == m_textures.end()) return;
        glDeleteTextures(1, &oldest->second.texture.id);
        m_bytes -= oldest->second.bytes;
        m_textures.erase(oldest);
    }
}

void TextureCache::invalidate(const std::string& path) {
    for (auto it = m_textures.begin(); it != m_textures.end();) {
        if (it->first.first == path) {
            if (it->second.texture.id) glDeleteTextures(1, &it->second.texture.id);
            m_bytes -= it->second.bytes;
            it = m_textures.erase(it);
        } else {
            ++it;
        }
    }
}

void TextureCache::clear() {
    for (auto& [key, entry] : m_textures) {
        if (entry.texture.id) glDeleteTextures(1, &entry.texture.id);
    }
    m_textures.clear();
    m_bytes = 0;
    for (auto& [state, id] : m_samplers) glDeleteSamplers(1, &id);
    m_samplers.clear();
}

}  // namespace render
