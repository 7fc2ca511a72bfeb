// The canvas's colours: one per node category, one per value type (Blender's conventions).
#pragma once

#include <string>

#include <imgui.h>

#include "graph/value_type.h"

namespace editor {

ImU32 categoryColor(const std::string& category);
ImU32 typeColor(graph::ValueType type);
// The node whose output the main preview shows (Ctrl+Shift+click): its ring, and the preview's note.
constexpr ImU32 kViewedColour = IM_COL32(80, 200, 230, 255);

}  // namespace editor
