// The open document: the graph, its undo history, where it lives on disk and whether it is saved.
#pragma once

#include <filesystem>
#include <string>

#include "graph/atomic_file.h"
#include "graph/commands.h"
#include "graph/library.h"
#include "graph/graph.h"

namespace editor {

class Document {
public:
    // A new untitled document holding `graph` (e.g. the starter graph), not dirty.
    explicit Document(graph::Graph graph);

    // The node libraries every document's graph gets its groups from (graph/library.h; they are
    // not saved with it); null for none. Set once at start-up, before the first document.
    static void useLibrary(const graph::Library* library);

    // The library was loaded again (its folders changed, a group was saved to it): the graph gets
    // the library groups it lacks. Those it has stay as they are until the file is opened again:
    // an edit in the history may hold them.
    void libraryChanged();

    // Replaces the document with the file's graph; on failure keeps the current one and says why.
    bool open(const std::filesystem::path& path, std::string* error);
    // Replaces the document with an untitled `graph` that is dirty (recovered work is unsaved).
    void adoptUnsaved(graph::Graph graph, const std::filesystem::path& path);
    // Writes the graph atomically to its path (save) or to `path` (save as, which also renames it).
    // A read-only file is refused unless `options` say to replace it (graph::writeFileAtomically).
    bool save(std::string* error, const graph::AtomicWriteOptions& options = {});
    bool saveAs(const std::filesystem::path& path, std::string* error, const graph::AtomicWriteOptions& options = {});

    // Every edit goes through here so that it can be undone.
    void execute(graph::CommandPtr command, bool merge = false);
    bool undo();
    bool redo();

    const graph::Graph& graph() const { return m_graph; }
    const graph::History& history() const { return m_history; }
    const std::filesystem::path& path() const { return m_path; }
    bool hasPath() const { return !m_path.empty(); }
    bool dirty() const { return !m_history.isClean(); }
    // Changes whenever the graph does (edits, undo, redo, open): what caches key on.
    unsigned long long revision() const { return m_generation * 1000003ull + m_history.revision() + m_libraryChanges; }
    // Changes only when the whole graph is replaced (open, new, reload, recover).
    unsigned long long generation() const { return m_generation; }

    // "name.json" or "untitled", with "*" when dirty: the window title.
    std::string title() const;
    // The last-write time of the file as of our last open or save, to notice outside changes.
    std::filesystem::file_time_type diskTime() const { return m_diskTime; }

private:
    void replace(graph::Graph graph, const std::filesystem::path& path);
    void rememberDiskTime();

    graph::Graph m_graph;
    graph::History m_history;
    std::filesystem::path m_path;
    unsigned long long m_generation = 0;  // bumped when the whole graph is replaced
    unsigned long long m_libraryChanges = 0;
    std::filesystem::file_time_type m_diskTime{};
};

}  // namespace editor
