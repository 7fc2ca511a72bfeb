// Category and type colours. Unknown categories get a stable colour from their name, so a new
// category in the catalogue needs no editor change.
#include "editor/canvas_style.h"

#include <functional>
#include <map>

namespace editor {

ImU32 categoryColor(const std::string& category) {
    static const std::map<std::string, ImU32> known = {
        {"Geometry", IM_COL32(140, 40, 45, 255)},   {"Input", IM_COL32(140, 40, 45, 255)},
        {"Texture", IM_COL32(200, 120, 30, 255)},   {"Procedural", IM_COL32(190, 100, 40, 255)},
        {"Math", IM_COL32(40, 90, 140, 255)},       {"Shading", IM_COL32(40, 130, 70, 255)},
        {"Normals", IM_COL32(100, 60, 150, 255)},   {"Output", IM_COL32(90, 90, 90, 255)},
    };
    if (auto found = known.find(category); found != known.end()) return found->second;
    const size_t h = std::hash<std::string>{}(category);
    return IM_COL32(60 + h % 120, 60 + (h / 120) % 120, 60 + (h / 14400) % 120, 255);
}

ImU32 typeColor(graph::ValueType type) {
    switch (type) {
        case graph::ValueType::Float: return IM_COL32(160, 160, 160, 255);
        case graph::ValueType::Vec2: return IM_COL32(100, 160, 230, 255);
        case graph::ValueType::Vec3: return IM_COL32(230, 200, 40, 255);
        case graph::ValueType::Vec4: return IM_COL32(200, 110, 220, 255);
    }
    return IM_COL32_WHITE;
}

}  // namespace editor
