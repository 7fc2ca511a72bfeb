// Source map lookup: generated line -> node id.
#include "codegen/program.h"

#include <algorithm>

namespace codegen {

const std::string& SourceMap::nodeAt(Stage stage, int line) const {
    static const std::string none;
    const auto& lines = stage == Stage::Vertex ? vertexLines : fragmentLines;
    if (line < 1 || line > static_cast<int>(lines.size())) return none;
    const int node = lines[static_cast<size_t>(line - 1)];
    return node == kNoNode ? none : nodes[static_cast<size_t>(node)];
}

int SourceMap::firstLineOf(Stage stage, const std::string& node) const {
    const auto& lines = stage == Stage::Vertex ? vertexLines : fragmentLines;
    for (size_t i = 0; i < lines.size(); ++i)
        if (lines[i] != kNoNode && nodes[static_cast<size_t>(lines[i])] == node) return static_cast<int>(i) + 1;
    return 0;
}

void SourceMap::setLine(Stage stage, int line, const std::string& node) {
    auto& lines = stage == Stage::Vertex ? vertexLines : fragmentLines;
    if (line < 1) return;
    if (static_cast<int>(lines.size()) < line) lines.resize(static_cast<size_t>(line), kNoNode);
    auto it = std::find(nodes.begin(), nodes.end(), node);
    if (it == nodes.end()) it = nodes.insert(nodes.end(), node);
    lines[static_cast<size_t>(line - 1)] = static_cast<int>(it - nodes.begin());
}

}  // namespace codegen
