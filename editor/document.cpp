// The open document: open, save (atomic), undoable edits and the dirty state.
#include "editor/document.h"

#include <atomic>

#include "graph/json_io.h"
#include "graph/node_registry.h"

namespace editor {

namespace {

// Rewrites relative file settings so that they name the same files from `folder`.
void rebaseFiles(graph::Graph& g, const std::filesystem::path& folder) {
    if (g.baseDir.empty() || g.baseDir == folder) {
        g.baseDir = folder;
        return;
    }
    const graph::NodeRegistry& registry = graph::NodeRegistry::builtin();
    std::vector<graph::Node*> nodes;  // the graph's and its groups' (a group instance names no file itself)
    for (graph::Node& node : g.nodes) nodes.push_back(&node);
    for (graph::Group& group : g.groups)
        if (group.library.empty())  // a library group's files lie beside its library file
            for (graph::Node& node : group.nodes) nodes.push_back(&node);
    for (graph::Node* each : nodes) {
        graph::Node& node = *each;
        const graph::NodeDefinition* def = registry.find(node.type);
        if (!def) continue;
        for (const graph::SettingDef& setting : def->settings) {
            const graph::Json* value = node.setting(setting.name);
            if (setting.kind != graph::SettingDef::Kind::File || !value || !value->is_string()) continue;
            const std::filesystem::path file = value->get<std::string>();
            if (file.empty() || file.is_absolute()) continue;
            node.setSetting(setting.name, (g.baseDir / file).lexically_normal().lexically_relative(folder).generic_string());
        }
    }
    // The preview's files too: a mesh file and an environment image.
    auto rebased = [&](std::string& file) {
        const std::filesystem::path path = file;
        if (!file.empty() && !path.is_absolute())
            file = (g.baseDir / path).lexically_normal().lexically_relative(folder).generic_string();
    };
    if (graph::isMeshFile(g.preview.mesh)) rebased(g.preview.mesh);
    rebased(g.preview.environment.file);
    g.baseDir = folder;
}

}  // namespace

namespace {
const graph::Library* g_library = nullptr;
}

void Document::useLibrary(const graph::Library* library) { g_library = library; }

Document::Document(graph::Graph graph) { replace(std::move(graph), {}); }

void Document::libraryChanged() {
    if (!g_library) return;
    for (const graph::Group& group : g_library->groups)
        if (!m_graph.findGroup(group.name) && !(g_library->nodes && g_library->nodes->find(group.name))) m_graph.groups.push_back(group);
    ++m_libraryChanges;
}

void Document::replace(graph::Graph graph, const std::filesystem::path& path) {
    m_graph = std::move(graph);
    if (g_library) graph::addLibraryGroups(m_graph, *g_library);
    m_history.clear();
    m_path = path;
    // Unique across documents too (File > New makes a new one): what a generation showed never
    // passes for another's.
    static std::atomic<unsigned long long> generations{0};
    m_generation = ++generations;
    rememberDiskTime();
}

void Document::rememberDiskTime() {
    std::error_code ec;
    m_diskTime = m_path.empty() ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(m_path, ec);
}

bool Document::open(const std::filesystem::path& path, std::string* error) {
    graph::LoadResult loaded = graph::loadGraphFile(std::filesystem::absolute(path));
    if (!loaded.ok()) {
        std::string message;
        for (const graph::Diagnostic& d : loaded.diagnostics)
            if (d.severity == graph::Severity::Error) message += d.format() + "\n";
        if (error) *error = message;
        return false;
    }
    replace(std::move(loaded.graph), std::filesystem::absolute(path));
    return true;
}

void Document::adoptUnsaved(graph::Graph graph, const std::filesystem::path& path) {
    replace(std::move(graph), path);
    // Never saved: the title shows "*" and closing asks first.
    m_history.markDirty();
}

bool Document::save(std::string* error, const graph::AtomicWriteOptions& options) {
    if (m_path.empty()) {
        if (error) *error = "the document has no file name yet (use Save As)";
        return false;
    }
    return saveAs(m_path, error, options);
}

bool Document::saveAs(const std::filesystem::path& path, std::string* error, const graph::AtomicWriteOptions& options) {
    const std::filesystem::path absolute = std::filesystem::absolute(path);
    // File settings (textures) are relative to the graph's folder; saving elsewhere rebases them.
    graph::Graph copy = m_graph;
    rebaseFiles(copy, absolute.parent_path());
    if (!graph::saveGraphFile(copy, absolute, error, options)) return false;
    m_graph = std::move(copy);
    m_path = absolute;
    m_history.markClean();
    rememberDiskTime();
    return true;
}

void Document::execute(graph::CommandPtr command, bool merge) { m_history.execute(m_graph, std::move(command), merge); }
bool Document::undo() { return m_history.undo(m_graph); }
bool Document::redo() { return m_history.redo(m_graph); }

std::string Document::title() const {
    std::string name = m_path.empty() ? "untitled" : m_path.filename().string();
    return (dirty() ? "*" : "") + name + " - shadegraph";
}

}  // namespace editor
