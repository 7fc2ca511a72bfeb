// sRGB encoding pass (one full-screen triangle), the error checker texture and the thumbnails' atlas.
#include "editor/display_texture.h"

#include <atomic>
#include <cassert>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace editor {

namespace {

constexpr const char* kVertex = R"(#version 330 core
out vec2 v_uv;
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    v_uv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
})";

// The exact sRGB transfer function, as render/srgb.h applies it to PNG output.
constexpr const char* kFragment = R"(#version 330 core
in vec2 v_uv;
out vec4 frag_color;
uniform sampler2D u_linear;
vec3 encode(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
void main() {
    vec4 c = texture(u_linear, v_uv);
    frag_color = vec4(encode(c.rgb), 1.0);
})";

GLuint compile(GLenum stage, const char* source) {
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        fprintf(stderr, "shadegraph-editor: display shader does not compile:\n%s\n", log);
    }
    return shader;
}

}  // namespace

// The program and an empty vertex array (core profile needs one bound).
struct EncodePass {
    GLuint program = 0, vao = 0;
    EncodePass() {
        program = glCreateProgram();
        const GLuint vs = compile(GL_VERTEX_SHADER, kVertex), fs = compile(GL_FRAGMENT_SHADER, kFragment);
        glAttachShader(program, vs);
        glAttachShader(program, fs);
        glLinkProgram(program);
        glDeleteShader(vs);
        glDeleteShader(fs);
        glGenVertexArrays(1, &vao);
    }
    ~EncodePass() {
        glDeleteProgram(program);
        glDeleteVertexArrays(1, &vao);
    }
    EncodePass(const EncodePass&) = delete;
    EncodePass& operator=(const EncodePass&) = delete;
};

namespace {

std::shared_ptr<const EncodePass> sharedEncodePass() {
    static std::weak_ptr<const EncodePass> shared;
    std::shared_ptr<const EncodePass> pass = shared.lock();
    if (!pass) shared = pass = std::make_shared<const EncodePass>();
    return pass;
}

std::atomic<unsigned long long> g_generation{0};

}  // namespace

unsigned long long displayTextureGeneration() { return g_generation.load(); }

DisplayTexture::~DisplayTexture() {
    if (m_fbo) glDeleteFramebuffers(1, &m_fbo);
    if (m_texture) glDeleteTextures(1, &m_texture);
}

ImTextureID DisplayTexture::imguiId() const { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(m_texture)); }

void DisplayTexture::allocate(int width, int height, const void* pixels, bool tiled) {
    ++g_generation;
    if (!m_texture) glGenTextures(1, &m_texture);
    glBindTexture(GL_TEXTURE_2D, m_texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, tiled ? GL_NEAREST : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, tiled ? GL_NEAREST : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, tiled ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, tiled ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    m_width = width;
    m_height = height;
}

void DisplayTexture::makeChecker() {
    constexpr int kSize = 64, kCell = 8;
    std::vector<std::uint32_t> pixels(kSize * kSize);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            pixels[static_cast<size_t>(y * kSize + x)] = ((x / kCell + y / kCell) % 2) ? 0xffff00ffu : 0xff200020u;
    allocate(kSize, kSize, pixels.data(), true);
}

void DisplayTexture::upload(const unsigned char* rgba, int width, int height) {
    ++g_generation;
    if (m_texture && width == m_width && height == m_height) {
        glBindTexture(GL_TEXTURE_2D, m_texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        glBindTexture(GL_TEXTURE_2D, 0);
        return;
    }
    allocate(width, height, rgba, false);
}

void DisplayTexture::encode(GLuint linear, int width, int height) {
    ++g_generation;
    if (!m_pass) m_pass = sharedEncodePass();
    if (width != m_width || height != m_height || !m_fbo) {
        allocate(width, height, nullptr, false);
        if (!m_fbo) glGenFramebuffers(1, &m_fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_texture, 0);
    }
    const EncodePass& pass = *m_pass;
    glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glUseProgram(pass.program);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, linear);
    glBindSampler(0, 0);
    glUniform1i(glGetUniformLocation(pass.program, "u_linear"), 0);
    glBindVertexArray(pass.vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

ThumbnailAtlas::~ThumbnailAtlas() {
    if (!m_pages.empty()) glDeleteTextures(static_cast<GLsizei>(m_pages.size()), m_pages.data());
}

int ThumbnailAtlas::allocate() {
    if (!m_free.empty()) {
        const int cell = m_free.back();
        m_free.pop_back();
        return cell;
    }
    const int cell = static_cast<int>(m_sizes.size());
    m_sizes.emplace_back(0.0f, 0.0f);
    if (cell % cellsPerPage() != 0) return cell;
    // A new page: empty cells, and a white corner past the last column (the rest of the page's
    // width) for AtlasImage::white.
    GLuint page = 0;
    glGenTextures(1, &page);
    glBindTexture(GL_TEXTURE_2D, page);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kPageSize, kPageSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    const std::vector<std::uint32_t> white(kWhite * kWhite, 0xffffffffu);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexSubImage2D(GL_TEXTURE_2D, 0, kPageSize - kWhite, 0, kWhite, kWhite, GL_RGBA, GL_UNSIGNED_BYTE, white.data());
    glBindTexture(GL_TEXTURE_2D, 0);
    m_pages.push_back(page);
    return cell;
}

void ThumbnailAtlas::release(int cell) {
    assert(cell >= 0 && cell < static_cast<int>(m_sizes.size()) && "release() takes a cell allocate() gave");
    m_sizes[static_cast<size_t>(cell)] = ImVec2(0.0f, 0.0f);
    m_free.push_back(cell);
}

void ThumbnailAtlas::upload(int cell, const unsigned char* rgba, int width, int height) {
    assert(cell >= 0 && cell < static_cast<int>(m_sizes.size()) && "upload() takes a cell allocate() gave");
    assert(width <= m_cellSize && height <= m_cellSize && "a picture larger than the atlas's cells");
    ++g_generation;
    const int index = cell % cellsPerPage();
    glBindTexture(GL_TEXTURE_2D, m_pages[static_cast<size_t>(cell / cellsPerPage())]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexSubImage2D(GL_TEXTURE_2D, 0, index % cellsPerRow() * m_cellSize, index / cellsPerRow() * m_cellSize, width,
                    height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glBindTexture(GL_TEXTURE_2D, 0);
    m_sizes[static_cast<size_t>(cell)] = ImVec2(static_cast<float>(width), static_cast<float>(height));
}

AtlasImage ThumbnailAtlas::image(int cell) const {
    const ImVec2 size = m_sizes[static_cast<size_t>(cell)];
    if (size.x <= 0.0f) return {};
    const int index = cell % cellsPerPage();
    const float x = static_cast<float>(index % cellsPerRow() * m_cellSize);
    const float y = static_cast<float>(index / cellsPerRow() * m_cellSize);
    const float texel = 1.0f / kPageSize;
    AtlasImage image;
    const GLuint page = m_pages[static_cast<size_t>(cell / cellsPerPage())];
    image.texture = reinterpret_cast<ImTextureID>(static_cast<intptr_t>(page));
    // Half a texel inside the cell, so that linear filtering never reads the neighbours'; rows
    // are bottom-up, so the top of the picture is its last row.
    image.uvMin = ImVec2((x + 0.5f) * texel, (y + size.y - 0.5f) * texel);
    image.uvMax = ImVec2((x + size.x - 0.5f) * texel, (y + 0.5f) * texel);
    image.white = ImVec2((kPageSize - 2) * texel, 2 * texel);
    return image;
}

}  // namespace editor
