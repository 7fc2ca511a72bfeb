// Drives the real editor in its real GLFW window with scripted input: every event goes through
// ImGui's input (mouse position, buttons, keys, characters), frame by frame, as a user's would.
#pragma once

#include <chrono>
#include <ctime>
#include <thread>
#include <vector>

#define GLFW_INCLUDE_NONE  // GL comes from libepoxy
#include <GLFW/glfw3.h>

#include "editor/app.h"
#include "editor/probe.h"
#include "editor/screenshot.h"

namespace editor_test {

class WindowDriver {
public:
    explicit WindowDriver(editor::App& app) : m_app(app) {}

    void frames(int n) {
        for (int i = 0; i < n; ++i) {
            const auto start = std::chrono::steady_clock::now();
            const double cpu = threadCpuSeconds();
            m_app.frame(&m_input);
            m_frameSeconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
            m_frameCpuSeconds.push_back(threadCpuSeconds() - cpu);
        }
    }
    // Wall time of every frame run so far, and the CPU time the UI thread itself spent in each
    // (what other processes on a busy machine cannot inflate). Clear both to time a stretch.
    std::vector<double>& frameSeconds() { return m_frameSeconds; }
    std::vector<double>& frameCpuSeconds() { return m_frameCpuSeconds; }
    static double threadCpuSeconds() {
        timespec t{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
        return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
    }
    // Runs frames until `done()` holds; false if that took over `seconds`.
    template <typename Done>
    bool framesUntil(Done done, double seconds = 10.0) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        do {
            frames(1);
            if (done()) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        } while (std::chrono::steady_clock::now() < deadline);
        return false;
    }
    // Runs frames until the preview and the thumbnails show what the graph is now (the worker
    // renders them on its thread), then one more to draw them; false if that took over `seconds`.
    bool settle(double seconds = 30.0) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        do {
            frames(1);
            if (!m_app.rendering()) {
                frames(1);
                return true;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        } while (std::chrono::steady_clock::now() < deadline);
        return false;
    }
    void moveTo(ImVec2 p, int steps = 4) {
        const ImVec2 from = m_input.mouse.x < 0 ? p : m_input.mouse;
        for (int i = 1; i <= steps; ++i) {
            const float t = static_cast<float>(i) / static_cast<float>(steps);
            m_input.mouse = ImVec2(from.x + (p.x - from.x) * t, from.y + (p.y - from.y) * t);
            frames(1);
        }
    }
    void press(int button = 0) {
        m_input.buttons[button] = true;
        frames(1);
    }
    void release(int button = 0) {
        m_input.buttons[button] = false;
        frames(2);
    }
    void click(ImVec2 p) {
        moveTo(p, 2);
        press();
        release();
    }
    void drag(ImVec2 from, ImVec2 to, int steps = 12) {
        moveTo(from, 2);
        press();
        moveTo(to, steps);
        release();
    }
    // Holds `modifiers` and taps `key`.
    void key(int key, std::initializer_list<int> modifiers = {}) {
        for (int m : modifiers) m_input.keys.insert(m);
        frames(1);
        m_input.keys.insert(key);
        frames(1);
        m_input.keys.erase(key);
        for (int m : modifiers) m_input.keys.erase(m);
        frames(2);
    }
    void type(const std::string& text) {
        m_input.text = text;
        frames(2);
    }
    // Renders a frame and writes it as PNG (for looking at what a failing step saw).
    void screenshot(const std::string& path) {
        editor::Screenshot shot;
        m_app.frame(&m_input, &shot);
        editor::writeScreenshotPng(path, shot, nullptr);
    }
    editor::SyntheticInput& input() { return m_input; }

private:
    editor::App& m_app;
    editor::SyntheticInput m_input;
    std::vector<double> m_frameSeconds;
    std::vector<double> m_frameCpuSeconds;
};

}  // namespace editor_test
