// Where named widgets were drawn this frame, so that a scripted test can aim real mouse events
// at them (ImGui 1.86 as Debian builds it has no test-engine hooks).
#pragma once

#include <optional>
#include <string>

#include <imgui.h>

namespace editor::probe {

struct Rect {
    ImVec2 min, max;
    ImVec2 center() const { return ImVec2((min.x + max.x) * 0.5f, (min.y + max.y) * 0.5f); }
};

// Records the last ImGui item's rectangle under `name`.
void recordItem(const std::string& name);
void record(const std::string& name, ImVec2 min, ImVec2 max);
std::optional<Rect> find(const std::string& name);
// Whether `name` was drawn in the frame last begun (App::frame calls beginFrame()): what find()
// cannot tell, since it keeps a rectangle until it is drawn again.
bool drawnThisFrame(const std::string& name);
void beginFrame();

}  // namespace editor::probe
