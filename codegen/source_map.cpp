// Source map lookup: generated line -> node id.
#include "codegen/program.h"

namespace codegen {

const std::string& SourceMap::nodeAt(Stage stage, int line) const {
    static const std::string none;
    const auto& lines = stage == Stage::Vertex ? vertexLines : fragmentLines;
    if (line < 1 || line > static_cast<int>(lines.size())) return none;
    return lines[line - 1];
}

}  // namespace codegen
