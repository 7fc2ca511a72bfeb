// The command line's node libraries (see libraries.h).
#include "cli/libraries.h"

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "graph/validate.h"

namespace cli {

namespace {

std::unique_ptr<graph::Library>& current() {
    static std::unique_ptr<graph::Library> library;
    return library;
}

}  // namespace

void useLibraries(const std::vector<std::string>& folders) {
    current() = std::make_unique<graph::Library>(
        graph::loadLibrary(graph::librarySearchPath(folders, std::getenv("SHADEGRAPH_LIBRARY_PATH"))));
    for (const graph::Diagnostic& d : current()->problems) std::fprintf(stderr, "%s\n", d.format().c_str());
}

const graph::Library& libraries() {
    if (!current()) useLibraries({});
    return *current();
}

graph::LoadResult loadGraph(const std::string& path) {
    graph::LoadResult loaded = graph::loadGraphFile(path);
    if (!loaded.ok()) return loaded;
    for (graph::Diagnostic& d : graph::addLibraryGroups(loaded.graph, libraries())) {
        d.file = path;
        loaded.diagnostics.push_back(std::move(d));
    }
    return loaded;
}

std::vector<graph::Diagnostic> validateWithLibraries(const graph::Graph& graph) {
    std::vector<graph::Diagnostic> problems = graph::validateGraph(graph, libraries().types());
    graph::noteLibrarySearchPath(problems, libraries());
    return problems;
}

}  // namespace cli
