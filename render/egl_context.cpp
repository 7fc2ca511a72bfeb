// EGL surfaceless context creation through libepoxy.
#include "render/egl_context.h"

#include <cstdio>
#include <mutex>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include "render/set_error.h"

namespace render {

namespace {

std::string eglErrorText(const char* what) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04x)", what, static_cast<unsigned>(eglGetError()));
    return buf;
}

// Contexts alive on the surfaceless display: EGL gives every caller the same one, and
// eglTerminate ends it for all of them.
std::mutex& displayUsersMutex() {
    static std::mutex mutex;
    return mutex;
}
int& displayUsers() {
    static int users = 0;
    return users;
}

}  // namespace

bool EglContext::platformAvailable(std::string* why) {
    // Without this check epoxy aborts the process at the first EGL call.
    if (!epoxy_has_egl()) {
        setError(why, "EGL is not available (libEGL could not be loaded); install Mesa's libegl1");
        return false;
    }
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!clientExtensions || !epoxy_extension_in_string(clientExtensions, "EGL_EXT_platform_base") ||
        !epoxy_extension_in_string(clientExtensions, "EGL_MESA_platform_surfaceless")) {
        setError(why, "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless); a Mesa EGL is needed");
        return false;
    }
    return true;
}

std::unique_ptr<EglContext> EglContext::create(std::string* error) {
    if (!platformAvailable(error)) return nullptr;
    std::unique_ptr<EglContext> context(new EglContext);
    // The EXT variant: the core eglGetPlatformDisplay through epoxy aborts on EGL 1.4 loaders.
    EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) {
        setError(error, eglErrorText("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)"));
        return nullptr;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        setError(error, eglErrorText("eglInitialize"));
        return nullptr;
    }
    {
        std::lock_guard<std::mutex> lock(displayUsersMutex());
        ++displayUsers();
    }
    context->m_display = display;  // from here on the destructor releases the display

    if (!epoxy_has_egl_extension(display, "EGL_KHR_no_config_context") &&
        !epoxy_has_egl_extension(display, "EGL_MESA_configless_context")) {
        setError(error, "EGL display cannot create a context without a config (EGL_KHR_no_config_context)");
        return nullptr;
    }
    if (!epoxy_has_egl_extension(display, "EGL_KHR_surfaceless_context")) {
        setError(error, "EGL display cannot make a context current without a surface (EGL_KHR_surfaceless_context)");
        return nullptr;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        setError(error, eglErrorText("eglBindAPI(EGL_OPENGL_API)"));
        return nullptr;
    }
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3,
                                 EGL_CONTEXT_MINOR_VERSION, 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    EGLContext glContext = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (glContext == EGL_NO_CONTEXT) {
        setError(error, eglErrorText("eglCreateContext(OpenGL 3.3 core)"));
        return nullptr;
    }
    context->m_context = glContext;
    if (!context->makeCurrent(error)) return nullptr;
    if (epoxy_gl_version() < 33) {
        setError(error, "the EGL context offers OpenGL " + context->version() + ", 3.3 core is needed");
        return nullptr;
    }
    return context;
}

EglContext::~EglContext() {
    if (!m_display) return;
    eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (m_context) eglDestroyContext(m_display, m_context);
    // The display is the process's one surfaceless display: terminated with its last context, or
    // it would take another thread's current context with it.
    std::lock_guard<std::mutex> lock(displayUsersMutex());
    if (--displayUsers() == 0) eglTerminate(m_display);
}

bool EglContext::makeCurrent(std::string* error) {
    if (!eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, m_context)) {
        setError(error, eglErrorText("eglMakeCurrent(surfaceless)"));
        return false;
    }
    return true;
}

std::string EglContext::renderer() const {
    const auto* text = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return text ? text : "";
}

std::string EglContext::version() const {
    const auto* text = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return text ? text : "";
}

}  // namespace render
