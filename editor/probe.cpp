// Named widget rectangles, kept from the frame that drew them until they are drawn again.
#include "editor/probe.h"

#include <map>

namespace editor::probe {

namespace {
std::map<std::string, Rect>& rects() {
    static std::map<std::string, Rect> all;
    return all;
}
}  // namespace

void recordItem(const std::string& name) { record(name, ImGui::GetItemRectMin(), ImGui::GetItemRectMax()); }
void record(const std::string& name, ImVec2 min, ImVec2 max) { rects()[name] = Rect{min, max}; }

std::optional<Rect> find(const std::string& name) {
    auto found = rects().find(name);
    if (found == rects().end()) return std::nullopt;
    return found->second;
}

}  // namespace editor::probe
