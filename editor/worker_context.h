// The render worker's GL context, and the worker thread's share of the CPU.
//
// llvmpipe rasterizes the scenes of every context on one display in a single queue: with the
// worker's context on the window's X display, each UI frame waited behind the preview or
// thumbnail atlas in hand (frames of 35-310 ms for the examples on this 2-core machine, with the UI
// thread's own work under 8 ms). So the worker gets a display of its own, EGL's surfaceless one,
// where Mesa offers it (only pixels cross between the threads, so no context needs sharing); a
// hidden GLFW window's context on the window's display otherwise.
#pragma once

#include <memory>
#include <string>

#include "editor/window.h"
#include "render/egl_context.h"

namespace editor {

class WorkerContext {
public:
    // On the UI thread, before the worker starts: decides which context the worker gets and makes
    // the GLFW one if that is the one (GLFW creates windows on the main thread only).
    explicit WorkerContext(Window& window);
    ~WorkerContext();
    WorkerContext(const WorkerContext&) = delete;
    WorkerContext& operator=(const WorkerContext&) = delete;

    // The worker's ThreadContext (editor/render_worker.h). Entering lowers the calling thread's
    // priority first, so that its display's rasterizer threads, which it starts, inherit it and
    // the UI's frames come first on a busy machine; then creates or makes current the context.
    bool enter(bool enter, std::string* error);

private:
    bool m_useEgl = false;
    std::unique_ptr<render::EglContext> m_egl;  // made and destroyed on the worker's thread
    std::unique_ptr<OffscreenContext> m_glfw;
    std::string m_glfwError;
};

}  // namespace editor
