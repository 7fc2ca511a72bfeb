// Scripted mouse and keyboard state fed to ImGui through its 1.86 input API (io.MousePos,
// io.MouseDown[], io.KeysDown[], io.AddInputCharacter), for tests and benchmarks.
#pragma once

#include <set>
#include <string>

#include <imgui.h>

namespace editor {

struct SyntheticInput {
    ImVec2 mouse{-1.0f, -1.0f};
    bool buttons[3] = {false, false, false};  // left, right, middle
    float wheel = 0.0f;                        // consumed by the next frame
    std::set<int> keys;                        // GLFW key codes held down (ImGui's KeyMap uses them)
    std::string text;                          // characters typed, consumed by the next frame

    // Overwrites ImGui's input with this state; call between the backend's NewFrame and ImGui::NewFrame.
    void apply(ImGuiIO& io);
};

}  // namespace editor
