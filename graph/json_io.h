// Graph files: JSON load (every structural problem reported, never a throw) and canonical save
// (stable key order, two-space indent, short values inline) so load-then-save is byte-stable.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "graph/atomic_file.h"
#include "graph/diagnostic.h"
#include "graph/graph.h"

namespace graph {

// The newest file format version this build reads. Files are written at the oldest version that
// holds them (formatVersionNeeded).
constexpr int kFormatVersion = 2;

struct LoadResult {
    Graph graph;
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return !hasErrors(diagnostics); }
};

// Parses graph JSON. `file` names the source in messages; relative paths resolve against `baseDir`.
LoadResult parseGraph(std::string_view text, const std::string& file = "",
                      const std::filesystem::path& baseDir = {});
LoadResult loadGraphFile(const std::filesystem::path& path);

// The canonical text of a graph, ending in a newline.
std::string serializeGraph(const Graph& graph);

// The canonical text of a library group file (graph/library.h): the format, version 2 and
// `groups` (any that came from a library left out).
std::string serializeGroupFile(const std::vector<Group>& groups);

// Saves the canonical text atomically (writeFileAtomically: through links, mode kept).
bool saveGraphFile(const Graph& graph, const std::filesystem::path& path, std::string* error,
                   const AtomicWriteOptions& options = {});

// 1-based line and column of a byte offset in `text`.
std::pair<int, int> lineAndColumn(std::string_view text, size_t offset);

}  // namespace graph
