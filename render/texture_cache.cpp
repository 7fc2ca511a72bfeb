// Texture loading (OpenImageIO), CPU MIP chains in linear light, level-by-level upload, sampler objects.
#include "render/texture_cache.h"

#include <algorithm>
#include <cstddef>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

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

// Wraps RGBA float pixels in an ImageBuf without copying.
OIIO::ImageBuf wrap(MipChain::Level& level) {
    return OIIO::ImageBuf(OIIO::ImageSpec(level.width, level.height, 4, OIIO::TypeDesc::FLOAT), level.rgba.data());
}

MipChain::Level fromImageBuf(const OIIO::ImageBuf& buf) {
    MipChain::Level level;
    level.width = buf.spec().width;
    level.height = buf.spec().height;
    level.rgba.resize(static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height) * 4);
    buf.get_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, level.rgba.data());
    return level;
}

}  // namespace

namespace {

std::optional<MipChain> loadMipChainOrThrow(const std::string& path, const std::string& colorspace, std::string* error) {
    if (colorspace != "srgb" && colorspace != "linear") {
        setError(error, "texture \"" + path + "\": unknown colorspace \"" + colorspace +
                            "\" (expected one of: srgb, linear)");
        return std::nullopt;
    }
    // Colour with straight alpha is what a texture node outputs: ask the reader not to
    // premultiply (PNG), and undo the premultiplication of files that store it (EXR) below.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto input = OIIO::ImageInput::open(path, &config);
    if (!input) {
        std::string reason = OIIO::geterror();
        setError(error, "cannot read texture \"" + path + "\": " + (reason.empty() ? "unreadable file" : reason));
        return std::nullopt;
    }
    const OIIO::ImageSpec spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
        setError(error, "cannot read texture \"" + path + "\": empty image");
        return std::nullopt;
    }
    // The header's claim is checked before anything is allocated: a small file may claim any size.
    if (std::string tooLarge = checkTextureSize(path, spec.width, spec.height); !tooLarge.empty()) {
        setError(error, tooLarge);
        return std::nullopt;
    }
    // Channels past the fourth are never used (and a header may claim thousands): not read.
    const int channels = std::min(spec.nchannels, 4);
    const auto pixelCount = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height);
    MipChain chain;
    chain.srgb = colorspace == "srgb";
    const OIIO::TypeDesc::BASETYPE base = static_cast<OIIO::TypeDesc::BASETYPE>(spec.format.basetype);
    chain.floatSource = base != OIIO::TypeDesc::UINT8 && base != OIIO::TypeDesc::INT8 && base != OIIO::TypeDesc::HALF;
    const bool hasAlpha = channels == 2 || channels >= 4;
    const bool premultiplied = hasAlpha && spec.get_int_attribute("oiio:UnassociatedAlpha", 0) == 0;

    // Expand to RGBA, decode sRGB (colour only: alpha is linear coverage) and flip the rows. A
    // scanline file is read in strips, so the file's own values never take a whole image of memory.
    MipChain::Level level0;
    level0.width = spec.width;
    level0.height = spec.height;
    level0.rgba.resize(pixelCount * 4);
    const bool tiled = spec.tile_width > 0;
    const int strip = tiled ? spec.height : std::min(spec.height, 64);
    const std::size_t rowValues = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(channels);
    std::vector<float> file(rowValues * static_cast<std::size_t>(strip));
    for (int first = 0; first < spec.height; first += strip) {
        const int end = std::min(spec.height, first + strip);
        const bool read = tiled ? input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, file.data())
                                : input->read_scanlines(0, 0, spec.y + first, spec.y + end, 0, 0, channels,
                                                        OIIO::TypeDesc::FLOAT, file.data());
        if (!read) {
            setError(error, "cannot read texture \"" + path + "\": " + input->geterror());
            return std::nullopt;
        }
        for (int row = first; row < end; ++row) {
            const float* src = file.data() + static_cast<std::size_t>(row - first) * rowValues;
            float* dst = level0.rgba.data() + static_cast<std::size_t>(spec.height - 1 - row) * static_cast<std::size_t>(spec.width) * 4;
            for (int x = 0; x < spec.width; ++x, src += channels, dst += 4) {
                const bool grey = channels < 3;
                dst[0] = src[0];
                dst[1] = grey ? src[0] : src[1];
                dst[2] = grey ? src[0] : src[2];
                dst[3] = channels == 2 ? src[1] : (channels >= 4 ? src[3] : 1.0f);
                if (premultiplied && dst[3] > 0.0f) {
                    for (int c = 0; c < 3; ++c) dst[c] /= dst[3];
                }
                if (chain.srgb) {
                    for (int c = 0; c < 3; ++c) dst[c] = srgbToLinear(dst[c]);
                }
            }
        }
    }
    input->close();
    chain.levels.push_back(std::move(level0));

    // Each level from the previous one; premultiplied so transparent texels lend no colour.
    while (chain.levels.back().width > 1 || chain.levels.back().height > 1) {
        MipChain::Level& previous = chain.levels.back();
        OIIO::ImageBuf source = wrap(previous);
        if (hasAlpha) source = OIIO::ImageBufAlgo::premult(source);
        const int width = std::max(1, previous.width / 2);
        const int height = std::max(1, previous.height / 2);
        OIIO::ImageBuf smaller = OIIO::ImageBufAlgo::resize(source, "blackman-harris", 0.0f,
                                                            OIIO::ROI(0, width, 0, height, 0, 1, 0, 4));
        if (smaller.has_error()) {
            setError(error, "texture \"" + path + "\": building the MIP chain failed: " + smaller.geterror());
            return std::nullopt;
        }
        if (hasAlpha) smaller = OIIO::ImageBufAlgo::unpremult(smaller);
        MipChain::Level next = fromImageBuf(smaller);
        // Negative light is meaningless and a byte cannot hold it; the filter is nearly positive anyway.
        for (float& v : next.rgba) v = std::max(v, 0.0f);
        chain.levels.push_back(std::move(next));
    }
    return chain;
}

}  // namespace

std::optional<MipChain> loadMipChain(const std::string& path, const std::string& colorspace, std::string* error) {
    try {
        return loadMipChainOrThrow(path, colorspace, error);
    } catch (const std::bad_alloc&) {
        // Within the pixel budget this means the machine is short of memory, not a bad file.
        setError(error, "texture \"" + path + "\": not enough memory to load it");
        return std::nullopt;
    }
}

std::string checkTextureSize(const std::string& path, long long width, long long height) {
    if (width <= kMaxTextureSide && height <= kMaxTextureSide && width * height <= kMaxTexturePixels) return "";
    const long long megapixels = (width * height + 500000) / 1000000;
    return "texture \"" + path + "\" is " + std::to_string(width) + "x" + std::to_string(height) + " (" +
           std::to_string(megapixels) + " megapixels), over the limit of " + std::to_string(kMaxTextureSide) +
           " pixels a side and " + std::to_string(kMaxTexturePixels / 1000000) +
           " megapixels (8192x8192) a texture: scale it down";
}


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
        Entry entry;
        std::optional<MipChain> chain = loadMipChain(path, colorspace, &entry.error);
        GLint maxSize = 0;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
        if (chain && (chain->levels[0].width > maxSize || chain->levels[0].height > maxSize)) {
            entry.error = "texture \"" + path + "\" is " + std::to_string(chain->levels[0].width) + "x" +
                          std::to_string(chain->levels[0].height) + ", larger than this GL's limit of " +
                          std::to_string(maxSize);
            chain.reset();
        }
        if (chain) {
            Texture& t = entry.texture;
            t.width = chain->levels[0].width;
            t.height = chain->levels[0].height;
            t.levels = static_cast<int>(chain->levels.size());
            t.internalFormat = chain->srgb ? GL_SRGB8_ALPHA8 : (chain->floatSource ? GL_RGBA32F : GL_RGBA16F);
            const std::size_t texelBytes = chain->srgb ? 4 : (chain->floatSource ? 16 : 8);
            for (const MipChain::Level& level : chain->levels)
                entry.bytes += texelBytes * static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height);
            // Uploading must not disturb the texture bound for an earlier sampler on this unit.
            GLint previousBinding = 0;
            glGetIntegerv(GL_TEXTURE_BINDING_2D, &previousBinding);
            glGenTextures(1, &t.id);
            glBindTexture(GL_TEXTURE_2D, t.id);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, t.levels - 1);
            std::vector<unsigned char> bytes;
            for (int i = 0; i < t.levels; ++i) {
                const MipChain::Level& level = chain->levels[static_cast<std::size_t>(i)];
                if (chain->srgb) {
                    // Re-encode so that GL's sRGB decode on lookup gives back the linear values.
                    bytes.resize(level.rgba.size());
                    for (std::size_t k = 0; k < level.rgba.size(); ++k) {
                        bytes[k] = toByte(k % 4 == 3 ? level.rgba[k] : linearToSrgb(level.rgba[k]));
                    }
                    glTexImage2D(GL_TEXTURE_2D, i, static_cast<GLint>(t.internalFormat), level.width, level.height, 0,
                                 GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
                } else {
                    glTexImage2D(GL_TEXTURE_2D, i, static_cast<GLint>(t.internalFormat), level.width, level.height, 0,
                                 GL_RGBA, GL_FLOAT, level.rgba.data());
                }
            }
            glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
            glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previousBinding));
        }
        m_bytes += entry.bytes;
        found = m_textures.emplace(std::move(key), std::move(entry)).first;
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
