// Scripted input written into ImGui's IO exactly as the GLFW backend would write real input.
#include "editor/synthetic_input.h"

#define GLFW_INCLUDE_NONE  // GL comes from libepoxy
#include <GLFW/glfw3.h>

namespace editor {

void SyntheticInput::apply(ImGuiIO& io) {
    io.MousePos = mouse;
    for (int i = 0; i < 3; ++i) io.MouseDown[i] = buttons[i];
    io.MouseWheel += wheel;
    wheel = 0.0f;
    for (bool& down : io.KeysDown) down = false;
    for (int key : keys)
        if (key >= 0 && key < IM_ARRAYSIZE(io.KeysDown)) io.KeysDown[key] = true;
    io.KeyCtrl = keys.count(GLFW_KEY_LEFT_CONTROL) || keys.count(GLFW_KEY_RIGHT_CONTROL);
    io.KeyShift = keys.count(GLFW_KEY_LEFT_SHIFT) || keys.count(GLFW_KEY_RIGHT_SHIFT);
    io.KeyAlt = keys.count(GLFW_KEY_LEFT_ALT) || keys.count(GLFW_KEY_RIGHT_ALT);
    io.KeySuper = false;
    for (char c : text) io.AddInputCharacter(static_cast<unsigned char>(c));
    text.clear();
}

}  // namespace editor
