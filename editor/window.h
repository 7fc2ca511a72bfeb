// The platform side: a GLFW window with a GL 3.3 core context, Dear ImGui on it, file drops,
// back-buffer capture, and a second, offscreen context for the render worker's thread.
//
// Keys: ImGui 1.86's GLFW backend keeps keys as state (io.KeysDown), so a key pressed and released
// within one event poll (a quick tap during a slow llvmpipe frame, or xdotool's "key shift+a") was
// never seen down, and Shift released in the poll where A went down made Shift+A a plain A. So once
// a key went down in a poll, the releases that follow it wait for the next frame.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "editor/synthetic_input.h"

struct GLFWwindow;

namespace editor {

// RGBA8 pixels, rows top to bottom.
struct Screenshot {
    int width = 0;
    int height = 0;
    std::vector<unsigned char> rgba;
};

// A GL 3.3 core context of its own (not shared) for another thread: GLFW makes contexts only with
// windows, so it is a hidden 1x1 one. Created and destroyed on the main thread, as GLFW requires;
// makeCurrent() works on any thread, and the context must be released before destruction.
class OffscreenContext {
public:
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    // Makes the context current on the calling thread, or with `current` false releases it there.
    bool makeCurrent(bool current, std::string* error);

private:
    friend class Window;
    OffscreenContext() = default;
    GLFWwindow* m_window = nullptr;
};

class Window {
public:
    // Opens the window, makes its context current and sets ImGui up; nullptr and *error on failure.
    static std::unique_ptr<Window> create(int width, int height, std::string* error);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // A context for a worker thread; nullptr and *error on failure. Destroy it before the Window.
    std::unique_ptr<OffscreenContext> createOffscreenContext(std::string* error);

    // Takes the events (waiting up to `waitSeconds` for one when that is positive and there is
    // no synthetic input; wakeMainLoop() ends the wait early) and starts an ImGui frame (with
    // `input` replacing the real mouse and keys).
    void beginFrame(SyntheticInput* input = nullptr, double waitSeconds = 0.0);
    // Renders ImGui into the back buffer; then capture() may read it; then present() swaps. A
    // frame that would draw exactly what is on screen already is neither drawn nor swapped
    // (returns false) unless `force` (a capture needs the back buffer drawn).
    bool render(bool force = false);
    void present();
    Screenshot capture() const;

    // The client area's top-left corner on the screen (for tests that send real X events).
    void position(int* x, int* y) const;

    // Minimised or hidden: nothing drawn is seen.
    bool hidden() const;
    bool closeRequested() const;
    void cancelClose();
    void setTitle(const std::string& title);
    void setVsync(bool on);
    // Paths dropped on the window since the last call.
    std::vector<std::string> takeDrops();

private:
    struct KeyEvent {
        int key = 0, scancode = 0, mods = 0;
    };
    static void onKey(GLFWwindow* glfwWindow, int key, int scancode, int action, int mods);
    static void onDrop(GLFWwindow* glfwWindow, int count, const char** paths);
    static void onRefresh(GLFWwindow* glfwWindow);

    Window() = default;
    GLFWwindow* m_window = nullptr;
    std::string m_title;
    std::vector<std::string> m_drops;
    bool m_keyWentDown = false;            // since this frame's events were polled
    std::vector<KeyEvent> m_heldReleases;  // passed on as the next frame begins
    uint64_t m_presented = 0;              // drawSignature() of the frame on screen
    bool m_damaged = true;                 // the window system asked for a redraw
    bool m_skipPresent = false;
};

}  // namespace editor
