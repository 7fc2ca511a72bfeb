// Finds where a JSON pointer's value starts in JSON text, so that any diagnostic gets a line.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "graph/diagnostic.h"

namespace graph {

// 1-based line and column of the value at `pointer` ("/nodes/2/inputs/kd") in `text`; for a
// pointer whose last step is missing, where its parent starts. Nothing if the text is not JSON
// enough to get there. Iterative: nesting depth is not stack depth.
std::optional<std::pair<int, int>> locateJsonPointer(std::string_view text, const std::string& pointer);

// Fills line and column of every diagnostic that has a JSON path and no line yet.
void addLineNumbers(std::vector<Diagnostic>& diagnostics, std::string_view text);

}  // namespace graph
