// Node layout: header, optional thumbnail, one row per output, then one row per input.
#include "editor/node_layout.h"

namespace editor {

NodeLayout layoutNode(const graph::Node& node, const graph::NodeDefinition* def, bool thumbnail) {
    NodeLayout layout;
    layoutNode(node, def, thumbnail, layout);
    return layout;
}

void layoutNode(const graph::Node& node, const graph::NodeDefinition* def, bool thumbnail, NodeLayout& layout, bool collapsed) {
    const ImVec2 origin(static_cast<float>(node.pos[0]), static_cast<float>(node.pos[1]));
    layout.min = origin;
    layout.collapsed = false;
    if (def && def->type == graph::kRerouteType) {
        const float middle = origin.y + kRerouteHeight * 0.5f;
        layout.toggleMin = layout.toggleMax = layout.thumbnailMin = layout.thumbnailMax = ImVec2();
        layout.outputs.assign(1, {def->outputs[0].name, 0, ImVec2(origin.x + kRerouteWidth, middle)});
        layout.inputs.assign(1, {def->inputs[0].name, 0, ImVec2(origin.x, middle)});
        layout.max = ImVec2(origin.x + kRerouteWidth, origin.y + kRerouteHeight);
        return;
    }
    layout.toggleMin = ImVec2(origin.x + kNodeWidth - 20.0f, origin.y + 4.0f);
    layout.toggleMax = ImVec2(origin.x + kNodeWidth - 4.0f, origin.y + kHeaderHeight - 4.0f);
    float y = origin.y + kHeaderHeight;
    layout.thumbnailMin = layout.thumbnailMax = ImVec2();
    layout.outputs.clear();
    layout.inputs.clear();
    if (collapsed && def) {
        layout.collapsed = true;
        layout.toggleMin = layout.toggleMax = ImVec2();
        const float middle = origin.y + kHeaderHeight * 0.5f;
        for (size_t i = 0; i < def->outputs.size(); ++i)
            layout.outputs.push_back({def->outputs[i].name, static_cast<int>(i), ImVec2(origin.x + kNodeWidth, middle)});
        for (size_t i = 0; i < def->inputs.size(); ++i)
            layout.inputs.push_back({def->inputs[i].name, static_cast<int>(i), ImVec2(origin.x, middle)});
        layout.max = ImVec2(origin.x + kNodeWidth, origin.y + kHeaderHeight);
        return;
    }
    if (thumbnail) {
        const float x = origin.x + (kNodeWidth - kThumbnailSize) * 0.5f;
        layout.thumbnailMin = ImVec2(x, y + 4.0f);
        layout.thumbnailMax = ImVec2(x + kThumbnailSize, y + 4.0f + kThumbnailSize);
        y += kThumbnailSize + 8.0f;
    }
    if (def) {
        layout.outputs.reserve(def->outputs.size());
        layout.inputs.reserve(def->inputs.size());
        for (size_t i = 0; i < def->outputs.size(); ++i, y += kRowHeight)
            layout.outputs.push_back({def->outputs[i].name, static_cast<int>(i), ImVec2(origin.x + kNodeWidth, y + kRowHeight * 0.5f)});
        for (size_t i = 0; i < def->inputs.size(); ++i, y += kRowHeight)
            layout.inputs.push_back({def->inputs[i].name, static_cast<int>(i), ImVec2(origin.x, y + kRowHeight * 0.5f)});
    }
    layout.max = ImVec2(origin.x + kNodeWidth, y + 6.0f);
}

}  // namespace editor
