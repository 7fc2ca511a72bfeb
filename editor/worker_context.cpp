// The render worker's display and priority.
#include "editor/worker_context.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace editor {

namespace {

// SHADEGRAPH_WORKER_DISPLAY=window keeps the worker on the editor's display (to compare the two).
bool workerOnWindowDisplay() {
    const char* choice = std::getenv("SHADEGRAPH_WORKER_DISPLAY");
    return choice && std::strcmp(choice, "window") == 0;
}

// Lowers the calling thread's scheduling priority (nice `increment` more): threads it starts
// afterwards inherit it. False where the system refuses.
bool lowerThreadPriority(int increment) {
    // On Linux a nice value belongs to a thread: PRIO_PROCESS with a thread id sets that thread's.
    const id_t thread = static_cast<id_t>(::syscall(SYS_gettid));
    errno = 0;
    const int now = ::getpriority(PRIO_PROCESS, thread);
    if (now == -1 && errno != 0) return false;
    return ::setpriority(PRIO_PROCESS, thread, now + increment) == 0;
}

}  // namespace

WorkerContext::WorkerContext(Window& window) {
    m_useEgl = !workerOnWindowDisplay() && render::EglContext::platformAvailable();
    // Made either way: the EGL context may still fail on the worker's thread.
    m_glfw = window.createOffscreenContext(&m_glfwError);
}

WorkerContext::~WorkerContext() = default;

bool WorkerContext::enter(bool enter, std::string* error) {
    if (!enter) {
        m_egl.reset();
        if (m_glfw) m_glfw->makeCurrent(false, nullptr);
        return true;
    }
    // Nice 10: the scheduler then gives the UI's threads about ten times the worker's share of a
    // contended core. A refusal only costs smoothness.
    lowerThreadPriority(10);
    std::string eglError;
    if (m_useEgl) {
        m_egl = render::EglContext::create(&eglError);
        if (m_egl) return true;
        m_useEgl = false;
    }
    if (!m_glfw) {
        if (error) *error = m_glfwError + (eglError.empty() ? "" : "; " + eglError);
        return false;
    }
    return m_glfw->makeCurrent(true, error);
}

}  // namespace editor
