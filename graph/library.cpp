// Node libraries (see library.h).
#include "graph/library.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "graph/groups.h"
#include "graph/json_io.h"
#include "graph/validate.h"

namespace graph {

namespace fs = std::filesystem;

namespace {

Diagnostic problem(Severity severity, const std::string& message, const std::string& file, const std::string& path = "") {
    Diagnostic d;
    d.severity = severity;
    d.message = message;
    d.file = file;
    d.path = path;
    return d;
}

std::optional<std::string> readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The groups of a library group file: {"groups": {...}} (a "format"/"version" header allowed).
std::vector<Group> readGroupFile(const std::string& text, const fs::path& file, std::vector<Diagnostic>& problems) {
    Json j = Json::parse(text, nullptr, false);
    const std::string name = file.string();
    if (!j.is_object() || !j.contains("groups")) {
        problems.push_back(problem(Severity::Error, "not a library file: a JSON object with \"groups\" (or a node definition beside its .glsl)", name));
        return {};
    }
    for (const auto& [key, value] : j.items())
        if (key != "groups" && key != "format" && key != "version")
            problems.push_back(problem(Severity::Error, "a library file holds only \"groups\"; \"" + key + "\" is ignored", name, "/" + key));
    // Read as a graph that holds only these groups, so that they are checked as a file's are.
    const Json graph = {{"format", "shadegraph"}, {"version", 2}, {"groups", j["groups"]}, {"nodes", Json::array()}};
    LoadResult loaded = parseGraph(graph.dump(), name, file.parent_path());
    bool broken = false;
    for (Diagnostic& d : loaded.diagnostics) {
        broken = broken || d.severity == Severity::Error;
        d.line = d.column = 0;  // of the rewritten text, not the file
        problems.push_back(std::move(d));
    }
    if (broken) return {};
    for (Group& g : loaded.graph.groups) g.library = name;
    return std::move(loaded.graph.groups);
}

// Each group checked as a file's own would be (its nodes, its interface, groups it uses); a
// broken one is dropped, named with its file, and then so are the groups that used it.
void dropBrokenGroups(Library& library) {
    for (bool dropped = true; dropped;) {
        dropped = false;
        Graph all;
        all.groups = library.groups;
        for (Group& g : all.groups) g.library.clear();  // checked as if the file's, every one
        std::set<std::string> broken;
        for (const Diagnostic& d : validateGraph(all, library.types(), nullptr, /*checkFiles=*/false)) {
            if (d.severity != Severity::Error || d.path.rfind("/groups/", 0) != 0) continue;
            const size_t end = d.path.find('/', 8);
            const std::string name = d.path.substr(8, end == std::string::npos ? std::string::npos : end - 8);
            auto g = std::find_if(library.groups.begin(), library.groups.end(), [&](const Group& x) { return x.name == name; });
            if (g == library.groups.end()) continue;
            Diagnostic p = d;
            p.file = g->library;
            p.message += " (the group is not loaded)";
            library.problems.push_back(std::move(p));
            broken.insert(name);
        }
        const size_t before = library.groups.size();
        library.groups.erase(std::remove_if(library.groups.begin(), library.groups.end(),
                                            [&](const Group& g) { return broken.count(g.name) > 0; }),
                             library.groups.end());
        dropped = library.groups.size() != before;
    }
}

// `group` with its nodes' file settings absolute and no library: how two copies of a group are
// compared and how one is saved elsewhere.
Group withAbsoluteFiles(Group group, const Graph& graph) {
    makeFilesAbsolute(group, graph);
    group.library.clear();
    return group;
}

// Whether the file's group and a library's are the same group (a group saved to a library from
// this file, say): then the file's copy shadows nothing worth a warning.
bool sameGroup(const Group& a, const Group& b, const Graph& graph) {
    return serializeGroupFile({withAbsoluteFiles(a, graph)}) == serializeGroupFile({withAbsoluteFiles(b, graph)});
}

// `name` and the file's own groups it uses, inner ones after it.
std::vector<const Group*> groupWithItsGroups(const Graph& graph, const Group& top) {
    std::vector<const Group*> out{&top};
    for (size_t k = 0; k < out.size(); ++k)
        for (const Node& n : out[k]->nodes) {
            const Group* inner = graph.findGroup(n.type);
            if (inner && inner->library.empty() && std::find(out.begin(), out.end(), inner) == out.end()) out.push_back(inner);
        }
    return out;
}

}  // namespace

bool saveGroupToLibrary(const Graph& graph, const std::string& name, const fs::path& folder, fs::path* written, std::string* error) {
    const Group* group = graph.findGroup(name);
    if (!group) {
        *error = "no group \"" + name + "\" in the graph";
        return false;
    }
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
        *error = "the library folder " + folder.string() + " does not exist";
        return false;
    }
    const fs::path base = fs::absolute(folder, ec).lexically_normal();
    std::vector<Group> groups;
    for (const Group* g : groupWithItsGroups(graph, *group)) {
        Group saved = withAbsoluteFiles(*g, graph);
        // Files inside the library folder are named relative to it, so the folder can move.
        for (Node& n : saved.nodes)
            for (auto& [setting, value] : n.settings) {
                if (!value.is_string() || !fs::path(value.get<std::string>()).is_absolute()) continue;
                const NodeDefinition* def = NodeRegistry::builtin().find(n.type);
                const SettingDef* s = def ? def->findSetting(setting) : nullptr;
                if (!s || s->kind != SettingDef::Kind::File) continue;
                const fs::path relative = fs::path(value.get<std::string>()).lexically_relative(base);
                if (!relative.empty() && *relative.begin() != "..") value = relative.generic_string();
            }
        groups.push_back(std::move(saved));
    }
    const fs::path file = base / (name + ".json");
    if (fs::exists(file, ec)) {  // replaced only if it is a group file (an earlier save of this group)
        const std::optional<std::string> text = readText(file);
        const Json j = text ? Json::parse(*text, nullptr, false) : Json();
        bool groupFile = j.is_object() && j.contains("groups");
        if (groupFile)
            for (const auto& item : j.items()) groupFile = groupFile && (item.key() == "groups" || item.key() == "format" || item.key() == "version");
        if (!groupFile) {
            *error = file.string() + " exists and is not a library group file; it was left as it is";
            return false;
        }
    }
    if (!writeFileAtomically(file, serializeGroupFile(groups), error)) return false;
    if (written) *written = file;
    return true;
}

std::string Library::describeSearchPath() const {
    if (searchPath.empty()) return "empty: give --library DIR or set SHADEGRAPH_LIBRARY_PATH";
    std::string out;
    for (const fs::path& p : searchPath) out += (out.empty() ? "" : ":") + p.string();
    return out;
}

std::vector<fs::path> librarySearchPath(const std::vector<std::string>& folders, const char* environment) {
    std::vector<fs::path> path(folders.begin(), folders.end());
    if (environment) {
        std::string rest = environment;
        for (size_t start = 0; start <= rest.size();) {
            const size_t colon = rest.find(':', start);
            const std::string part = rest.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
            if (!part.empty()) path.emplace_back(part);
            if (colon == std::string::npos) break;
            start = colon + 1;
        }
    }
    return path;
}

Library loadLibrary(const std::vector<fs::path>& searchPath) {
    Library library;
    library.searchPath = searchPath;
    std::vector<NodeDefinition> definitions;
    for (const fs::path& folder : searchPath) {
        std::error_code ec;
        if (!fs::is_directory(folder, ec)) {
            library.problems.push_back(problem(Severity::Warning, "library folder not found", folder.string()));
            continue;
        }
        std::vector<fs::path> files;
        for (const auto& entry : fs::directory_iterator(folder, ec))
            if (entry.is_regular_file(ec) && (entry.path().extension() == ".json" || entry.path().extension() == ".glsl"))
                files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        std::vector<std::pair<std::string, std::string>> nodeFiles;  // (path, text) of node definitions
        for (const fs::path& file : files) {
            const std::optional<std::string> text = readText(file);
            if (!text) {
                library.problems.push_back(problem(Severity::Error, "cannot read the library file", file.string()));
                continue;
            }
            if (file.extension() == ".glsl") {
                nodeFiles.emplace_back(file.string(), *text);
                continue;
            }
            const Json j = Json::parse(*text, nullptr, false);
            if (j.is_discarded()) {
                library.problems.push_back(problem(Severity::Error, "malformed JSON in a library file", file.string()));
                continue;
            }
            if (j.is_object() && j.contains("groups")) {
                for (Group& g : readGroupFile(*text, file, library.problems)) {
                    auto same = std::find_if(library.groups.begin(), library.groups.end(), [&](const Group& o) { return o.name == g.name; });
                    if (same != library.groups.end()) {
                        library.problems.push_back(problem(Severity::Warning, "group \"" + g.name + "\" is also in " + same->library +
                                                                                  ", earlier on the search path, which wins", file.string()));
                        continue;
                    }
                    if (NodeRegistry::builtin().find(g.name)) {
                        library.problems.push_back(problem(Severity::Error, "group \"" + g.name + "\" has the name of a built-in node type; it is ignored",
                                                           file.string(), "/groups/" + g.name));
                        continue;
                    }
                    library.groups.push_back(std::move(g));
                }
            } else {
                nodeFiles.emplace_back(file.string(), *text);
            }
        }
        if (nodeFiles.empty()) continue;
        const NodeRegistry folderTypes = NodeRegistry::fromFiles(nodeFiles, library.problems, &NodeRegistry::builtin());
        for (const NodeDefinition& def : folderTypes.all()) {
            auto same = std::find_if(library.nodeFiles.begin(), library.nodeFiles.end(), [&](const auto& p) { return p.first == def.type; });
            if (same != library.nodeFiles.end()) {
                library.problems.push_back(problem(Severity::Warning, "node type \"" + def.type + "\" is also in " + same->second +
                                                                          ", earlier on the search path, which wins",
                                                   (folder / (def.type + ".json")).string()));
                continue;
            }
            definitions.push_back(def);
            library.nodeFiles.emplace_back(def.type, (folder / (def.type + ".json")).string());
        }
    }
    if (!definitions.empty())
        library.nodes = std::make_unique<NodeRegistry>(NodeRegistry::layered(NodeRegistry::builtin(), definitions));
    dropBrokenGroups(library);
    for (const Group& g : library.groups)
        if (std::any_of(definitions.begin(), definitions.end(), [&](const NodeDefinition& d) { return d.type == g.name; }))
            library.problems.push_back(problem(Severity::Warning, "group \"" + g.name + "\" has the name of a library node type, which wins", g.library));
    return library;
}

std::vector<Diagnostic> addLibraryGroups(Graph& graph, const Library& library) {
    std::vector<Diagnostic> notes;
    graph.groups.erase(std::remove_if(graph.groups.begin(), graph.groups.end(), [](const Group& g) { return !g.library.empty(); }),
                       graph.groups.end());
    for (const Group& g : library.groups) {
        if (library.nodes && library.nodes->find(g.name)) continue;
        if (const Group* own = graph.findGroup(g.name)) {
            if (sameGroup(*own, g, graph)) continue;  // this very group: the file's copy is the one used
            Diagnostic d = problem(Severity::Warning, "group \"" + g.name + "\" is defined in the file and in the library (" + g.library +
                                                          "); the file's wins", "", "/groups/" + g.name);
            d.field = "groups";
            notes.push_back(std::move(d));
            continue;
        }
        graph.groups.push_back(g);
    }
    return notes;
}

void noteLibrarySearchPath(std::vector<Diagnostic>& diagnostics, const Library& library) {
    for (Diagnostic& d : diagnostics)
        if (d.field == "type" && d.message.find("unknown node type") != std::string::npos)
            d.message += " (library search path: " + library.describeSearchPath() + ")";
}

}  // namespace graph
