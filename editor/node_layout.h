// Where a node's parts are, in grid units: body, header, thumbnail, pins. The canvas draws and
// hit-tests from this one layout, so what you see is what you click.
#pragma once

#include <string>
#include <vector>

#include <imgui.h>

#include "graph/graph.h"
#include "graph/node_definition.h"

namespace editor {

constexpr float kNodeWidth = 180.0f;
constexpr float kHeaderHeight = 24.0f;
constexpr float kRowHeight = 20.0f;
constexpr float kPinRadius = 5.5f;
constexpr float kThumbnailSize = 96.0f;
// A reroute is a small box on its link: its input pin on the left edge, its output on the right.
constexpr float kRerouteWidth = 36.0f;
constexpr float kRerouteHeight = 20.0f;

struct PinLayout {
    std::string name;
    int index = 0;  // in the definition's inputs or outputs
    ImVec2 pos;     // centre of the pin
};

struct NodeLayout {
    ImVec2 min, max;                   // the whole node
    ImVec2 thumbnailMin, thumbnailMax; // empty when the thumbnail is hidden
    ImVec2 toggleMin, toggleMax;       // the header button that shows or hides the thumbnail
    std::vector<PinLayout> outputs;    // on the right edge, first rows
    std::vector<PinLayout> inputs;     // on the left edge, after the outputs
    bool collapsed = false;            // header only, the pins at its edges without labels
    bool hasThumbnail() const { return thumbnailMax.x > thumbnailMin.x; }
};

// `def` may be null (unknown type): a header only.
NodeLayout layoutNode(const graph::Node& node, const graph::NodeDefinition* def, bool thumbnail);
// The same into `layout`, reusing the memory of its pin rows. A collapsed node (H) is its header
// alone, its inputs together on the left edge and its outputs on the right.
void layoutNode(const graph::Node& node, const graph::NodeDefinition* def, bool thumbnail, NodeLayout& layout,
                bool collapsed = false);

inline bool contains(ImVec2 min, ImVec2 max, ImVec2 p) { return p.x >= min.x && p.y >= min.y && p.x < max.x && p.y < max.y; }

}  // namespace editor
