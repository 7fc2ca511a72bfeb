// Node libraries: folders of group files (JSON holding only "groups") and of node definitions
// (<type>.json + <type>.glsl, as in shaders/nodes/), found on a search path and read at start-up,
// so that a studio's own nodes need no rebuild.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "graph/diagnostic.h"
#include "graph/graph.h"
#include "graph/node_registry.h"

namespace graph {

struct Library {
    std::vector<std::filesystem::path> searchPath;  // in the order searched: the first of a name wins
    std::vector<Group> groups;                      // each with `library` naming its file
    // The built-in node types with the libraries' node definitions over them (null: none).
    std::unique_ptr<NodeRegistry> nodes;
    std::vector<std::pair<std::string, std::string>> nodeFiles;  // library node type -> its file
    std::vector<Diagnostic> problems;  // broken files and refused names, each naming its file

    // The node types to use: the built-in ones and the libraries' node definitions.
    const NodeRegistry& types() const { return nodes ? *nodes : NodeRegistry::builtin(); }
    // The search path as messages show it: "a:b", or how to set one.
    std::string describeSearchPath() const;
};

// `--library` folders in order, then SHADEGRAPH_LIBRARY_PATH's (`environment`, colon-separated).
std::vector<std::filesystem::path> librarySearchPath(const std::vector<std::string>& folders, const char* environment);

// Reads every folder of `searchPath` (its .json files, sorted by name; not its subfolders). A
// broken file is a problem naming it and the rest still load; a missing folder is a warning.
Library loadLibrary(const std::vector<std::filesystem::path>& searchPath);

// Gives the graph the library's groups (marked with their file: never saved with the graph) that
// it does not define itself; a group the file defines wins over a library group of its name, with
// a warning (returned) unless the two are the same group.
std::vector<Diagnostic> addLibraryGroups(Graph& graph, const Library& library);

// Saves group `name` of `graph` with the file's own groups it uses as `<folder>/<name>.json`, a
// group file loadLibrary() reads (atomically). Its nodes' files are named relative to the folder
// when they lie inside it, else absolutely. An existing file of that name is replaced only if it is
// a group file. False, with *error, if the group or folder is missing or the write fails.
bool saveGroupToLibrary(const Graph& graph, const std::string& name, const std::filesystem::path& folder,
                        std::filesystem::path* written, std::string* error);

// Unknown-type errors made to say where types were looked for (the library search path).
void noteLibrarySearchPath(std::vector<Diagnostic>& diagnostics, const Library& library);

}  // namespace graph
