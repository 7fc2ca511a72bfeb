// Textures for the samplers of a Program: levels from mip_chain uploaded as they are made, GL sampler state.
#pragma once

#include <algorithm>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <epoxy/gl.h>

#include "codegen/program.h"
#include "graph/diagnostic.h"
#include "render/mip_chain.h"

namespace render {

// GL memory the texture cache keeps before it frees the least recently used: room for dozens of
// 2048^2 colour textures, or one at the pixel budget.
constexpr std::size_t kDefaultTextureBudget = std::size_t(512) << 20;

// GL sampler parameters, as parsed from SamplerInfo's names.
struct SamplerState {
    GLenum minFilter = GL_LINEAR_MIPMAP_LINEAR;
    GLenum magFilter = GL_LINEAR;
    GLenum wrapS = GL_REPEAT;
    GLenum wrapT = GL_REPEAT;
    int anisotropy = 1;  // as the user set it; applied only with a mipmapped minFilter
    bool operator<(const SamplerState& o) const {
        return std::tie(minFilter, magFilter, wrapS, wrapT, anisotropy) <
               std::tie(o.minFilter, o.magFilter, o.wrapS, o.wrapT, o.anisotropy);
    }
};

// Parses min/mag filter and wrap names and the anisotropy; an unknown value gives an error naming
// the node, the setting and the valid values.
std::optional<SamplerState> parseSamplerState(const codegen::SamplerInfo& info, std::string* error);

struct Texture {
    GLuint id = 0;
    int width = 0;
    int height = 0;
    int levels = 0;
    GLenum internalFormat = 0;
};

// Textures cached by (resolved path, colorspace), sampler objects by state. Past a memory budget
// (GL memory of the levels, kDefaultTextureBudget unless set) the least recently used textures
// are freed, never one the current draw uses: a batch of graphs with their own textures stays
// bounded. Needs a current GL context for its whole life (the destructor deletes the GL objects).
class TextureCache {
public:
    TextureCache();
    ~TextureCache();
    TextureCache(const TextureCache&) = delete;
    TextureCache& operator=(const TextureCache&) = delete;

    // The texture, loaded and uploaded on first use; the pointer stays valid until invalidate(),
    // clear() or a later draw's eviction. A failure is remembered too (so a missing file is not
    // retried every frame).
    const Texture* texture(const std::string& path, const std::string& colorspace, std::string* error);

    // A sampler object with exactly this state. The state's anisotropy is applied when the min
    // filter is mipmapped and the driver has anisotropic filtering, clamped to the driver's
    // maximum; nothing turns it on that the user did not ask for.
    GLuint sampler(const SamplerState& state);

    // The anisotropy `requested` gets on this driver (1 without the extension), and what to tell
    // the user when that is less than asked ("" when it is not).
    float appliedAnisotropy(int requested) const;
    std::string anisotropyNote(const std::string& node, int requested) const;
    // The notes of every sampler of a program whose anisotropy this driver clamps (warnings on
    // their nodes): what `render` prints and the editor lists.
    std::vector<graph::Diagnostic> anisotropyNotes(const std::vector<codegen::SamplerInfo>& samplers) const;

    // Binds info's texture and sampler to texture unit info.unit. Errors name the node and file.
    bool bind(const codegen::SamplerInfo& info, std::string* error);

    // Forgets every colorspace of `path` so that the next use reloads it (the file changed).
    void invalidate(const std::string& path);
    void clear();

    // 1 when anisotropic filtering is unavailable.
    float maxAnisotropy() const { return m_maxAnisotropy; }
    // Behaves as a driver whose maximum anisotropy is `maximum` (below the real one): for tests of
    // what a user with a lesser GPU sees.
    void limitAnisotropy(float maximum) { m_maxAnisotropy = std::clamp(maximum, 1.0f, m_maxAnisotropy); }

    // A new draw begins: textures used before it may be evicted from now on.
    void beginDraw() { ++m_draw; }
    void setBudget(std::size_t bytes) {
        m_budget = bytes;
        evictPastBudget();
    }
    std::size_t bytes() const { return m_bytes; }  // GL memory the cached textures take
    std::size_t count() const { return m_textures.size(); }

private:
    struct Entry {
        Texture texture;  // id 0 when loading failed
        std::string error;
        std::size_t bytes = 0;
        unsigned long long lastUse = 0;  // the draw that last asked for it
    };
    Entry load(const std::string& path, const std::string& colorspace);
    void evictPastBudget();

    std::map<std::pair<std::string, std::string>, Entry> m_textures;
    std::map<SamplerState, GLuint> m_samplers;
    float m_maxAnisotropy = 1.0f;
    std::size_t m_bytes = 0;
    std::size_t m_budget = kDefaultTextureBudget;
    unsigned long long m_draw = 0;
};

}  // namespace render
