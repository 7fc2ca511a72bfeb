// Textures ImGui can show as they are: sRGB-encoded 8-bit copies of the renderer's linear float
// output (so the editor looks like `shadegraph render`'s PNGs), the error checker, and an atlas that
// holds many thumbnails in one texture.
#pragma once

#include <memory>
#include <vector>

#include <epoxy/gl.h>
#include <imgui.h>

namespace editor {

struct EncodePass;

// An RGBA8 texture with a framebuffer to draw into it; owns both. The encoding shader is shared
// by all display textures alive, and goes with the last of them (so with its GL context).
// Counts changes of any DisplayTexture's pixels: the window redraws a frame whose draw lists are
// unchanged only when this moved (a new preview image in the same texture).
unsigned long long displayTextureGeneration();

class DisplayTexture {
public:
    DisplayTexture() = default;
    ~DisplayTexture();
    DisplayTexture(const DisplayTexture&) = delete;
    DisplayTexture& operator=(const DisplayTexture&) = delete;

    // Copies `linear` (any GL texture holding linear light) into this texture, sRGB-encoded and
    // resized to width x height. Rows stay in GL order (bottom-up): show with flippedUv().
    void encode(GLuint linear, int width, int height);
    // Replaces it with width x height RGBA8 pixels as they are (already encoded; rows bottom-up).
    void upload(const unsigned char* rgba, int width, int height);
    // Fills it with a magenta and black checker: what is shown in place of a failed render.
    void makeChecker();
    GLuint id() const { return m_texture; }
    ImTextureID imguiId() const;
    bool valid() const { return m_texture != 0; }

private:
    // Filtered and clamped, or with `tiled` nearest and repeating (the checker).
    void allocate(int width, int height, const void* pixels, bool tiled);

    std::shared_ptr<const EncodePass> m_pass;
    GLuint m_texture = 0, m_fbo = 0;
    int m_width = 0, m_height = 0;
};

// A picture in a ThumbnailAtlas, as ImGui draws it.
struct AtlasImage {
    ImTextureID texture = nullptr;
    ImVec2 uvMin, uvMax;  // upright
    // A white texel of the same texture: plain rectangles drawn with it join the pictures' draw
    // command instead of alternating with ImGui's font texture.
    ImVec2 white;
    explicit operator bool() const { return texture != nullptr; }
};

// Small pictures of one size at most, many to a texture ("page"), so that ImGui draws a run of
// them as one draw command: llvmpipe's cost is per draw call, and one texture each made two per
// node. Owns its textures; needs the GL context for its whole life.
class ThumbnailAtlas {
public:
    // `cellSize`: the largest picture's width and height, in pixels.
    explicit ThumbnailAtlas(int cellSize) : m_cellSize(cellSize) {}
    ~ThumbnailAtlas();
    ThumbnailAtlas(const ThumbnailAtlas&) = delete;
    ThumbnailAtlas& operator=(const ThumbnailAtlas&) = delete;

    // A free cell, on a new page when the others are full.
    int allocate();
    void release(int cell);
    // Replaces the cell's picture with width x height RGBA8 pixels (encoded, rows bottom-up), at
    // most cellSize square.
    void upload(int cell, const unsigned char* rgba, int width, int height);
    AtlasImage image(int cell) const;

private:
    static constexpr int kPageSize = 2048, kWhite = 4;  // kWhite: the white corner's side
    int cellsPerRow() const { return (kPageSize - kWhite) / m_cellSize; }
    int cellsPerPage() const { return cellsPerRow() * cellsPerRow(); }

    int m_cellSize;
    std::vector<GLuint> m_pages;
    std::vector<int> m_free;      // cells released, to be handed out again
    std::vector<ImVec2> m_sizes;  // each cell's picture, in pixels
};

// ImGui::Image uvs that show a bottom-up GL texture upright.
inline ImVec2 flippedUvMin() { return ImVec2(0.0f, 1.0f); }
inline ImVec2 flippedUvMax() { return ImVec2(1.0f, 0.0f); }

}  // namespace editor
