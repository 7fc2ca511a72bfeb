// ImGui draw callbacks: the GL 3 backend runs them in order between its draw calls, with its own
// render state set up (blending on, scissor test on, no sampler object bound).
#include "editor/draw_callbacks.h"

#include <cmath>
#include <cstdint>

#include <epoxy/gl.h>

namespace editor {

namespace {

GLuint g_nearestSampler = 0;  // in the window's context; made at first use

void clearCommandRect(const ImDrawList*, const ImDrawCmd* cmd) {
    const ImDrawData* data = ImGui::GetDrawData();
    if (!data) return;
    // The backend's scissor convention: clip rectangles in display coordinates, GL's origin at
    // the bottom left of the framebuffer.
    const ImVec2 scale = data->FramebufferScale;
    const float framebufferHeight = data->DisplaySize.y * scale.y;
    const float x0 = std::floor((cmd->ClipRect.x - data->DisplayPos.x) * scale.x);
    const float y0 = std::floor((cmd->ClipRect.y - data->DisplayPos.y) * scale.y);
    const float x1 = std::floor((cmd->ClipRect.z - data->DisplayPos.x) * scale.x);
    const float y1 = std::floor((cmd->ClipRect.w - data->DisplayPos.y) * scale.y);
    if (x1 <= x0 || y1 <= y0) return;
    const ImVec4 colour = ImGui::ColorConvertU32ToFloat4(static_cast<ImU32>(reinterpret_cast<uintptr_t>(cmd->UserCallbackData)));
    glEnable(GL_SCISSOR_TEST);
    glScissor(static_cast<GLint>(x0), static_cast<GLint>(framebufferHeight - y1), static_cast<GLsizei>(x1 - x0),
              static_cast<GLsizei>(y1 - y0));
    glClearColor(colour.x, colour.y, colour.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

void opaqueNearest(const ImDrawList*, const ImDrawCmd*) {
    if (!g_nearestSampler) {
        glGenSamplers(1, &g_nearestSampler);
        glSamplerParameteri(g_nearestSampler, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glSamplerParameteri(g_nearestSampler, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glSamplerParameteri(g_nearestSampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glSamplerParameteri(g_nearestSampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    glDisable(GL_BLEND);
    glBindSampler(0, g_nearestSampler);  // the backend draws with texture unit 0
}

void blendedFiltered(const ImDrawList*, const ImDrawCmd*) {
    glEnable(GL_BLEND);
    glBindSampler(0, 0);
}

}  // namespace

void addClearedRect(ImDrawList* draw, ImVec2 min, ImVec2 max, ImU32 colour) {
    draw->PushClipRect(min, max, true);
    // The colour travels in the callback's pointer: nothing to keep alive, and it is part of the
    // command that the window's unchanged-frame signature hashes.
    draw->AddCallback(clearCommandRect, reinterpret_cast<void*>(static_cast<uintptr_t>(colour)));
    draw->PopClipRect();
}

void beginOpaqueNearest(ImDrawList* draw) { draw->AddCallback(opaqueNearest, nullptr); }
void endOpaqueNearest(ImDrawList* draw) { draw->AddCallback(blendedFiltered, nullptr); }

void releaseDrawCallbackObjects() {
    if (g_nearestSampler) glDeleteSamplers(1, &g_nearestSampler);
    g_nearestSampler = 0;
}

}  // namespace editor
