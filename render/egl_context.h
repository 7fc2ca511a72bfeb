// A headless OpenGL 3.3+ core context on EGL's surfaceless Mesa platform (no display, no window).
#pragma once

#include <memory>
#include <string>

namespace render {

// Owns a config-less, surface-less GL context on EGL's surfaceless display. Rendering goes into
// FBOs. libepoxy resolves every GL and EGL entry point, so nothing else must load GL. EGL hands
// every caller the same display: it is terminated when its last context goes (two editor
// windows' render workers each hold one).
class EglContext {
public:
    // Creates the context and makes it current on this thread. On failure returns nullptr and
    // says why in *error (no EGL library, no surfaceless platform, no GL 3.3 core, ...).
    static std::unique_ptr<EglContext> create(std::string* error);

    // Whether libEGL loads and offers the surfaceless platform at all; tests skip when it does
    // not, while any later failure of create() is a real error.
    static bool platformAvailable(std::string* why = nullptr);

    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    // Makes the context current on the calling thread (create() already did so on its thread).
    bool makeCurrent(std::string* error = nullptr);

    // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6".
    std::string renderer() const;
    std::string version() const;

private:
    EglContext() = default;
    void* m_display = nullptr;  // EGLDisplay; void* keeps EGL's headers out of this one
    void* m_context = nullptr;  // EGLContext
};

}  // namespace render
