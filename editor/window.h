// The platform side: a GLFW window with a GL 3.3 core context, Dear ImGui on it, file drops,
// and back-buffer capture. The renderer and the UI share this one context.
#pragma once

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

class Window {
public:
    // Opens the window, makes its context current and sets ImGui up; nullptr and *error on failure.
    static std::unique_ptr<Window> create(int width, int height, std::string* error);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // Polls events and starts an ImGui frame (with `input` replacing the real mouse and keys).
    void beginFrame(SyntheticInput* input = nullptr);
    // Renders ImGui into the back buffer; then capture() may read it; then present() swaps.
    void render();
    void present();
    Screenshot capture() const;

    bool closeRequested() const;
    void cancelClose();
    void setTitle(const std::string& title);
    void setVsync(bool on);
    // Paths dropped on the window since the last call.
    std::vector<std::string> takeDrops();

private:
    Window() = default;
    GLFWwindow* m_window = nullptr;
    std::string m_title;
    std::vector<std::string> m_drops;
};

}  // namespace editor
