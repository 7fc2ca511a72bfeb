// Named widget rectangles, kept from the frame that drew them until they are drawn again.
#include "editor/probe.h"

#include <map>

namespace editor::probe {

namespace {
struct Recorded {
    Rect rect;
    unsigned long long frame = 0;
};
std::map<std::string, Recorded>& rects() {
    static std::map<std::string, Recorded> all;
    return all;
}
unsigned long long g_frame = 0;
}  // namespace

void recordItem(const std::string& name) { record(name, ImGui::GetItemRectMin(), ImGui::GetItemRectMax()); }
void record(const std::string& name, ImVec2 min, ImVec2 max) { rects()[name] = Recorded{Rect{min, max}, g_frame}; }
void beginFrame() { ++g_frame; }

bool drawnThisFrame(const std::string& name) {
    auto found = rects().find(name);
    return found != rects().end() && found->second.frame == g_frame;
}

std::optional<Rect> find(const std::string& name) {
    auto found = rects().find(name);
    if (found == rects().end()) return std::nullopt;
    return found->second.rect;
}

}  // namespace editor::probe
