// The node libraries of one run of the command line: the --library folders, then
// SHADEGRAPH_LIBRARY_PATH's, read once; graphs are loaded with their groups.
#pragma once

#include <string>
#include <vector>

#include "graph/json_io.h"
#include "graph/library.h"

namespace cli {

// Reads the libraries (before any command runs) and prints their problems to stderr.
void useLibraries(const std::vector<std::string>& folders);
const graph::Library& libraries();

// loadGraphFile() with the libraries' groups given to the graph (their notes among its diagnostics).
graph::LoadResult loadGraph(const std::string& path);

// Validation's findings, an unknown type's saying where types were looked for.
std::vector<graph::Diagnostic> validateWithLibraries(const graph::Graph& graph);

}  // namespace cli
