// The editor application: one document, the panels around the node canvas, menus, shortcuts,
// file handling (open, save, recent, confirm, autosave/recovery, reload, drops) and the frame loop
// body. main.cpp creates a Window and an App and calls frame() until it returns false.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor/canvas.h"
#include "editor/code_panel.h"
#include "editor/config_dir.h"
#include "editor/document.h"
#include "editor/file_dialog.h"
#include "editor/file_watch.h"
#include "editor/group_interface.h"
#include "editor/inspector.h"
#include "editor/library_dialogs.h"
#include "editor/preferences.h"
#include "editor/preview_panel.h"
#include "editor/problems_panel.h"
#include "editor/recent_files.h"
#include "editor/recovery.h"
#include "editor/render_worker.h"
#include "editor/thumbnails.h"
#include "editor/window.h"
#include "editor/worker_context.h"

namespace editor {

struct AppOptions {
    std::string file;  // opened at start; "" for the starter graph
    std::filesystem::path configDir = defaultConfigDir();
    double autosaveSeconds = 30.0;
    // Node library folders (--library), searched before SHADEGRAPH_LIBRARY_PATH's.
    std::vector<std::string> libraries;
};

class App {
public:
    // Needs `window`'s GL context current; `window` outlives the App.
    App(Window& window, AppOptions options);
    ~App();

    // One frame: events (or `input`), UI, preview, render, present. False once the user quit.
    // With `capture`, the rendered frame is read back into it before it is presented.
    bool frame(SyntheticInput* input = nullptr, Screenshot* capture = nullptr);

    Document& document() { return m_document; }
    Canvas& canvas() { return m_canvas; }
    // The node output the main preview shows instead of the material (Ctrl+Shift+click), if any.
    const std::optional<graph::Link>& viewed() const { return m_viewed; }
    PreviewPanel& preview() { return *m_preview; }
    // A render the UI waits for is still on the worker (the preview's, or a thumbnail's), or
    // glslang's verdict on the preview's program has not come.
    bool rendering() const;
    // What the canvas was drawn with this frame (for tests to locate pins).
    CanvasContext canvasContext() const;
    const std::string& status() const { return m_status; }
    // What the Problems tab lists this frame.
    const std::vector<Problem>& problems() const { return m_problems; }
    // Edit > Arrange nodes: the whole graph laid out left to right, as one undo step.
    void arrange();

private:
    void refreshAnalysis();
    // The time the thumbnails of nodes that read it show: the preview's, in steps of
    // 1/kThumbnailFps while it plays (each step is an atlas draw on the worker, between the
    // preview's frames).
    double thumbnailTime() const;
    void drawMenuBar();
    void drawPalette();
    void drawCentre();
    void drawSidePanel();
    void drawHelp();
    void drawModals();
    void handleShortcuts();
    void handleDrops();
    void checkDisk(double seconds);

    // File actions; the ones that would lose unsaved changes ask first.
    void confirmThen(std::function<void()> action);
    void newDocument();
    void openFile(const std::string& path);
    // Save runs `after` once the document is on disk (not when it failed or was cancelled).
    void save(std::function<void()> after = nullptr);
    void saveAs(std::function<void()> after = nullptr);
    void saveTo(const std::filesystem::path& path, std::function<void()> after, bool replaceReadOnly = false);
    void discardRecovery();
    // How long the next frame may sleep for an event (Window::beginFrame): not at all while input
    // goes on or for a few frames after it, until a requested deadline (wake.h), else
    // kIdleWaitSeconds (the file watch and the autosave count time in about that unit). Renders
    // wake the loop when they finish, so an idle editor takes no CPU.
    double nextWait();
    // Shows the material on a mesh file (dropped on the window): the preview's mesh, one undo step.
    void useMeshFile(const std::string& path);
    void addTextureNode(const std::string& path);
    void addNodeAtCentre(const graph::NodeDefinition& def);
    void exportGlsl(const std::string& path);

    Window& m_window;
    AppOptions m_options;
    std::string m_preferencesProblem;  // a broken preferences file, said once at start-up
    Preferences m_preferences;
    // The node types of the document: the built-in ones and its groups' (refreshAnalysis() keeps it
    // with the validation that made it; GraphTyping's definitions point into it).
    std::shared_ptr<const graph::NodeRegistry> m_types;
    // The node libraries: their groups and node definitions, from librarySources(). A reload
    // (the preferences' folders changed, a group saved to one) retires the old one, kept alive
    // since registries layered over its node types may still point into it.
    std::unique_ptr<graph::Library> m_library;
    std::vector<std::unique_ptr<graph::Library>> m_retiredLibraries;
    bool m_reloadLibrary = false;  // at the start of the next frame
    LibrarySources librarySources() const;
    // The command line's folders, the preferences', then SHADEGRAPH_LIBRARY_PATH's.
    std::vector<std::filesystem::path> librarySearchPath() const;
    void reloadLibrary();
    // The library file a node type comes from, or "" for the built-in ones and the file's groups.
    std::string librarySourceOf(const std::string& type) const;
    PreferencesWindow m_preferencesWindow;
    bool m_preferencesOpen = false;
    SaveGroupDialog m_saveGroup;
    void saveGroupToLibrary(const std::filesystem::path& folder);
    const graph::NodeRegistry& types() const { return *m_types; }
    // The libraries' node types (the built-in ones and their node definitions), owning nothing.
    std::shared_ptr<const graph::NodeRegistry> libraryTypes() const;

    // Inside a group (Tab): the groups entered, outer first, each with the instance entered
    // through. The canvas, inspector and palette then show and edit the innermost group's nodes
    // (m_scope*, refreshed with the analysis); the preview keeps showing the whole material.
    struct EnteredGroup {
        std::string group;
        std::string instance;
    };
    std::vector<EnteredGroup> m_entered;
    graph::Graph m_scopeGraph;
    std::unique_ptr<graph::NodeRegistry> m_scopeTypes;
    graph::GraphTyping m_scopeTyping;
    GroupInterfaceEditor m_groupInterface;
    bool inGroup() const { return !m_entered.empty(); }
    // What the canvas, inspector and palette show and edit: the document's graph or the group's nodes.
    const graph::Graph& scopeGraph() const { return inGroup() ? m_scopeGraph : m_document.graph(); }
    const graph::NodeRegistry& scopeTypes() const { return inGroup() ? *m_scopeTypes : types(); }
    // Runs an edit of the scope: inside a group, on the group's nodes (every instance changes).
    void executeInScope(graph::CommandPtr command, bool merge = false);
    void refreshScope();
    // Inside a group: the document with the entered instances dissolved (the same material), which
    // the preview and thumbnails draw; the group's node ids to their ids in it, and back. Changed
    // together, counted by m_scopeChanges.
    std::optional<graph::Graph> m_scopeFlat;
    std::map<std::string, std::string> m_scopeToFlat, m_flatToScope;
    std::map<std::string, std::string> m_scopeErrors;  // the preview's badges, by the group's ids
    unsigned long long m_scopeChanges = 0;
    // What the preview draws: the document, or inside a group m_scopeFlat (when it could be made).
    const graph::Graph& previewGraph() const;
    void handleGroupAction(GroupAction action);
    // Ctrl+Shift+click: the node output the main preview shows instead of the material, kept
    // while that output exists (the editor's view, not saved, forgotten with the document).
    std::optional<graph::Link> m_viewed;
    bool canView(const graph::Link& output) const;
    void handleViewRequest(const ViewRequest& request);
    // A new or opened document: the canvas's view state and the viewed output go.
    void forgetDocumentView();
    void drawBreadcrumb();
    Document m_document;
    RecentFiles m_recent;
    Recovery m_recovery;
    FileWatch m_watch;

    // Renders happen on the worker's thread and context; the panels below post to it.
    WorkerContext m_workerContext;
    RenderWorker m_worker;

    Canvas m_canvas;
    Inspector m_inspector;
    CodePanel m_code;
    std::unique_ptr<PreviewPanel> m_preview;
    Thumbnails m_thumbnails;
    bool m_thumbnailsOn = true;
    bool m_helpOpen = false;
    bool m_quit = false;
    static constexpr int kSettleFrames = 3;
    static constexpr double kThumbnailFps = 2.0;
    static constexpr double kIdleWaitSeconds = 1.0;
    int m_settleFrames = kSettleFrames;
    double m_nextWait = 0.0;

    // Per-revision analysis: validation diagnostics and the pin types the canvas colours by.
    unsigned long long m_analysedRevision = ~0ull;
    std::vector<graph::Diagnostic> m_diagnostics;
    graph::GraphTyping m_typing;
    std::vector<Problem> m_problems;

    // Layout sizes, changed by the splitters.
    float m_paletteWidth = 190.0f, m_sideWidth = 420.0f, m_bottomHeight = 230.0f;
    ImVec2 m_canvasCentre;  // grid position at the canvas centre, where palette nodes go
    std::string m_paletteFilter;
    std::string m_status;

    // Modal state.
    std::function<void()> m_confirmed;       // runs once unsaved changes may be dropped
    bool m_confirmRequested = false;
    std::optional<RecoveredGraph> m_recoverable;
    struct ReadOnlyQuestion {
        std::filesystem::path path;
        std::function<void()> after;
        bool asked = false;
    };
    std::optional<ReadOnlyQuestion> m_readOnly;  // a save that waits for "replace it anyway?"
    bool m_diskChanged = false;
    FileDialog m_dialog;
    std::function<void(const std::string&)> m_dialogDone;
    std::string m_error;  // shown in a modal
};

}  // namespace editor
