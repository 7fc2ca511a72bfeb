// GLFW window and context, ImGui's GLFW and OpenGL3 backends, drops and screenshots.
#include "editor/window.h"

#include <cstring>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE  // GL comes from libepoxy
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <imgui_internal.h>

#include "editor/display_texture.h"
#include "editor/draw_callbacks.h"
#include "editor/wake.h"

namespace editor {

namespace {

void onGlfwError(int code, const char* message) { fprintf(stderr, "shadegraph-editor: GLFW error %d: %s\n", code, message); }

// ImGui 1.86 keeps the last text field's edit state (a copy of its text and its undo stack) after
// the field loses focus, and reuses it when the same field is focused again, even when the
// application changed the text meanwhile (an undo, a cleared search): Ctrl+Z then replays edits
// of the old text and writes out of bounds. Forgetting the state of a field that is not being
// edited makes every focus start fresh; only the cursor position is lost.
void forgetInactiveTextEditState() {
    ImGuiContext& g = *ImGui::GetCurrentContext();
    if (g.InputTextState.ID != 0 && g.InputTextState.ID != g.ActiveId) g.InputTextState.ID = 0;
}

void requestCoreContext() {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
}

}  // namespace

void Window::onDrop(GLFWwindow* glfwWindow, int count, const char** paths) {
    auto* self = static_cast<Window*>(glfwGetWindowUserPointer(glfwWindow));
    for (int i = 0; i < count; ++i) self->m_drops.emplace_back(paths[i]);
}

void Window::onKey(GLFWwindow* glfwWindow, int key, int scancode, int action, int mods) {
    auto* self = static_cast<Window*>(glfwGetWindowUserPointer(glfwWindow));
    if (action == GLFW_PRESS) self->m_keyWentDown = true;
    // After a press that no frame has seen yet, releases wait for the next frame: the pressed key
    // is then seen down for one frame, together with the modifiers held with it (xdotool's
    // "shift+a" may release Shift in the same poll as A goes down).
    if (action == GLFW_RELEASE && self->m_keyWentDown) {
        self->m_heldReleases.push_back(KeyEvent{key, scancode, mods});
        return;
    }
    ImGui_ImplGlfw_KeyCallback(glfwWindow, key, scancode, action, mods);
}

std::unique_ptr<Window> Window::create(int width, int height, std::string* error) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) {
        if (error) *error = "cannot initialise GLFW (is DISPLAY set? under CI use xvfb-run)";
        return nullptr;
    }
    glfwDefaultWindowHints();
    requestCoreContext();
    std::unique_ptr<Window> window(new Window);
    window->m_window = glfwCreateWindow(width, height, "shadegraph", nullptr, nullptr);
    if (!window->m_window) {
        if (error) *error = "cannot create a window with an OpenGL 3.3 core context";
        glfwTerminate();
        return nullptr;
    }
    glfwMakeContextCurrent(window->m_window);
    glfwSwapInterval(1);
    glfwSetWindowUserPointer(window->m_window, window.get());
    glfwSetDropCallback(window->m_window, onDrop);
    glfwSetWindowRefreshCallback(window->m_window, onRefresh);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed; nothing to remember between runs
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window->m_window, true);
    // In place of the backend's own key callback, which onKey passes the events on to.
    glfwSetKeyCallback(window->m_window, onKey);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    // A blinking cursor would need frames while nothing else happens.
    io.ConfigInputTextCursorBlink = false;
    setWakeHandler([] { glfwPostEmptyEvent(); });
    return window;
}

OffscreenContext::~OffscreenContext() { glfwDestroyWindow(m_window); }

bool OffscreenContext::makeCurrent(bool current, std::string* error) {
    glfwMakeContextCurrent(current ? m_window : nullptr);
    if (!current || glfwGetCurrentContext() == m_window) return true;
    if (error) *error = "cannot make the offscreen GL context current";
    return false;
}

std::unique_ptr<OffscreenContext> Window::createOffscreenContext(std::string* error) {
    glfwDefaultWindowHints();
    requestCoreContext();
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    std::unique_ptr<OffscreenContext> context(new OffscreenContext);
    context->m_window = glfwCreateWindow(1, 1, "shadegraph render worker", nullptr, nullptr);
    glfwDefaultWindowHints();
    if (!context->m_window) {
        if (error) *error = "cannot create an offscreen OpenGL 3.3 core context";
        return nullptr;
    }
    return context;
}

Window::~Window() {
    setWakeHandler(nullptr);
    releaseDrawCallbackObjects();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(m_window);
    glfwTerminate();
}

void Window::beginFrame(SyntheticInput* input, double waitSeconds) {
    for (const KeyEvent& e : m_heldReleases) ImGui_ImplGlfw_KeyCallback(m_window, e.key, e.scancode, GLFW_RELEASE, e.mods);
    const bool releasesHeld = !m_heldReleases.empty();
    m_heldReleases.clear();
    m_keyWentDown = false;
    // Held key releases must reach ImGui in a frame of their own, so the loop may not sleep then.
    if (waitSeconds > 0.0 && !input && !releasesHeld) glfwWaitEventsTimeout(waitSeconds);
    else glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (input) input->apply(ImGui::GetIO());
    ImGui::NewFrame();
    forgetInactiveTextEditState();
}

namespace {

// FNV-1a over everything that decides the pixels of ImGui's draw data, and the generation of the
// textures it shows: equal signatures draw equal frames.
uint64_t drawSignature(const ImDrawData* data, int width, int height) {
    uint64_t hash = 14695981039346656037ull;
    auto mix = [&hash](const void* bytes, size_t size) {
        const auto* p = static_cast<const unsigned char*>(bytes);
        for (size_t i = 0; i < size; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
    };
    const unsigned long long generation = displayTextureGeneration();
    mix(&generation, sizeof generation);
    mix(&width, sizeof width);
    mix(&height, sizeof height);
    for (int l = 0; l < data->CmdListsCount; ++l) {
        const ImDrawList* list = data->CmdLists[l];
        mix(list->VtxBuffer.Data, static_cast<size_t>(list->VtxBuffer.Size) * sizeof(ImDrawVert));
        mix(list->IdxBuffer.Data, static_cast<size_t>(list->IdxBuffer.Size) * sizeof(ImDrawIdx));
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            mix(&cmd.ClipRect, sizeof cmd.ClipRect);
            mix(&cmd.TextureId, sizeof cmd.TextureId);
            mix(&cmd.VtxOffset, sizeof cmd.VtxOffset);
            mix(&cmd.IdxOffset, sizeof cmd.IdxOffset);
            mix(&cmd.ElemCount, sizeof cmd.ElemCount);
            mix(&cmd.UserCallback, sizeof cmd.UserCallback);
            mix(&cmd.UserCallbackData, sizeof cmd.UserCallbackData);
        }
    }
    return hash;
}

}  // namespace

bool Window::render(bool force) {
    ImGui::Render();
    int width = 0, height = 0;
    glfwGetFramebufferSize(m_window, &width, &height);
    // An idle editor redraws no unchanged picture: llvmpipe's draw of a whole window is most of
    // what an idle frame would cost. The front buffer keeps showing the last one.
    const uint64_t signature = drawSignature(ImGui::GetDrawData(), width, height);
    m_skipPresent = !force && !m_damaged && signature == m_presented;
    if (m_skipPresent) return false;
    m_presented = signature;
    m_damaged = false;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    // The editor's backdrop (App draws its main window without a background): ImGui's dark
    // WindowBg as it looked blended over this window's earlier clear colour.
    glClearColor(15.0f / 255.0f, 15.0f / 255.0f, 15.0f / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    return true;
}

void Window::present() {
    if (!m_skipPresent) glfwSwapBuffers(m_window);
}

void Window::onRefresh(GLFWwindow* glfwWindow) {
    // The window system lost our pixels (the window was uncovered): the next frame draws them.
    static_cast<Window*>(glfwGetWindowUserPointer(glfwWindow))->m_damaged = true;
}

Screenshot Window::capture() const {
    Screenshot shot;
    glfwGetFramebufferSize(m_window, &shot.width, &shot.height);
    const size_t row = static_cast<size_t>(shot.width) * 4;
    std::vector<unsigned char> bottomUp(row * static_cast<size_t>(shot.height));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, shot.width, shot.height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    shot.rgba.resize(bottomUp.size());
    for (int y = 0; y < shot.height; ++y)
        std::memcpy(shot.rgba.data() + static_cast<size_t>(y) * row,
                    bottomUp.data() + static_cast<size_t>(shot.height - 1 - y) * row, row);
    return shot;
}

void Window::position(int* x, int* y) const { glfwGetWindowPos(m_window, x, y); }

bool Window::hidden() const {
    return glfwGetWindowAttrib(m_window, GLFW_ICONIFIED) != 0 || glfwGetWindowAttrib(m_window, GLFW_VISIBLE) == 0;
}

bool Window::closeRequested() const { return glfwWindowShouldClose(m_window); }
void Window::cancelClose() { glfwSetWindowShouldClose(m_window, GLFW_FALSE); }
void Window::setVsync(bool on) { glfwSwapInterval(on ? 1 : 0); }

void Window::setTitle(const std::string& title) {
    if (title == m_title) return;
    m_title = title;
    glfwSetWindowTitle(m_window, title.c_str());
}

std::vector<std::string> Window::takeDrops() {
    std::vector<std::string> drops;
    drops.swap(m_drops);
    return drops;
}

}  // namespace editor
