// The application frame: [SECTION]s for the layout, the menus and shortcuts, and file handling.
#include "editor/app.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#define GLFW_INCLUDE_NONE  // GL comes from libepoxy
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "editor/arrange.h"
#include "editor/canvas_style.h"
#include "editor/crash_recovery.h"
#include "editor/probe.h"
#include "editor/problems_panel.h"
#include "editor/splitter.h"
#include "editor/starter_graph.h"
#include "editor/wake.h"
#include "graph/group_edit.h"
#include "graph/groups.h"
#include "graph/json_io.h"
#include "graph/validate.h"

namespace editor {

namespace {

constexpr float kSplitter = 5.0f;

bool isImageFile(const std::filesystem::path& path) {
    const std::string ext = graph::lowerExtension(path.string());
    for (const char* image : {".png", ".jpg", ".jpeg", ".tif", ".tiff", ".exr", ".hdr", ".tga", ".bmp"})
        if (ext == image) return true;
    return false;
}

std::string withExtension(std::string path, const std::string& ext) {
    if (std::filesystem::path(path).extension().empty()) path += ext;
    return path;
}

// Ctrl+key pressed this frame (ImGui's KeysDown is indexed by GLFW key codes).
bool ctrlKey(int glfwKey, bool shift = false) {
    const ImGuiIO& io = ImGui::GetIO();
    return io.KeyCtrl && io.KeyShift == shift && ImGui::IsKeyPressed(glfwKey, false);
}

// Escape closes the open menu (ImGui does so itself only with keyboard navigation on). Called
// inside a BeginMenu block.
void closeMenuOnEscape() {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) ImGui::CloseCurrentPopup();
}

// Tab is the editor's (enter or leave a group, add a node), as in Blender: ImGui's own tabbing
// would also put the keyboard into the last panel's first text field, where it took the shortcuts
// that followed (Ctrl+S typed into a field). The dialogs keep theirs.
constexpr ImGuiWindowFlags kNoTabbing = ImGuiWindowFlags_NoNavInputs;

const ImVec4 kLibraryEntryColour(0.55f, 0.85f, 0.75f, 1.0f);  // palette entries from a node library

constexpr const char* kShortcuts[][2] = {
    {"Shift+A, Tab", "add a node (search at the cursor; the node is grabbed once placed); Tab on a group instance enters it"},
    {"click, drag a palette entry", "place the node in view clear of the others; where it is dropped"},
    {"drag output -> input", "link; drop on empty canvas to add a node taking it"},
    {"drag from a linked input", "move or detach the link"},
    {"click, Shift/Ctrl+click, drag on empty", "select, add/toggle, box select"},
    {"X, Delete", "delete the selected nodes (or link)"},
    {"Ctrl+X", "dissolve: delete the selection and reconnect what read it to what it passed on"},
    {"Ctrl+D, Shift+D", "duplicate; duplicate and grab the copy (one undo step with its placing)"},
    {"Ctrl+Shift+click a node", "show its output in the preview (again: its next output); on the output node: the material"},
    {"G", "grab: the selection follows the mouse; click or Enter places it, Escape or right-click puts it back"},
    {"Ctrl+C, Ctrl+V", "copy, paste (as graph JSON text)"},
    {"M", "mute the selection (it passes its inputs on), or unmute it"},
    {"H", "collapse the selection to its headers (pins at the edges), or expand it"},
    {"right-click", "the context menu of the node, link or canvas under the mouse (Escape closes it)"},
    {"Ctrl+right-drag", "cut every link the stroke crosses"},
    {"Shift+right-drag, double-click a link", "put a reroute on the links crossed (one per source), on the link"},
    {"Ctrl+J", "put the selection in a new frame (drag a frame to move it with its nodes)"},
    {"Ctrl+G, Alt+G", "group the selection (crossing links become its inputs and outputs), ungroup"},
    {"Ctrl+Alt+G", "edit the selected instance's (or the shown group's) interface in the inspector"},
    {"inspector: Save to library...", "write the group to a library folder (Edit > Preferences lists them)"},
    {"Tab (in a group)", "back out of the group (edits inside change every instance)"},
    {"F, Home", "frame the selection, frame all"},
    {"middle drag, Alt+drag, wheel", "pan, zoom about the cursor"},
    {"Ctrl+Z, Ctrl+Shift+Z or Ctrl+Y", "undo, redo"},
    {"Ctrl+N, Ctrl+O, Ctrl+S, Ctrl+Shift+S", "new, open, save, save as"},
    {"drag in the preview, wheel", "orbit the camera, zoom"},
    {"drop a .json / an image / a mesh", "open it / add a texture node / show the material on it"},
    {"F1", "this help"},
};

std::string nodesText(size_t n) { return std::to_string(n) + (n == 1 ? " node" : " nodes"); }

// The built-in registry as a shared pointer that owns nothing (it lives as long as the program).
std::shared_ptr<const graph::NodeRegistry> builtinTypes() {
    return std::shared_ptr<const graph::NodeRegistry>(std::shared_ptr<const graph::NodeRegistry>(), &graph::NodeRegistry::builtin());
}

}  // namespace

std::shared_ptr<const graph::NodeRegistry> App::libraryTypes() const {
    return std::shared_ptr<const graph::NodeRegistry>(std::shared_ptr<const graph::NodeRegistry>(), &m_library->types());
}

App::App(Window& window, AppOptions options)
    : m_window(window),
      m_options(std::move(options)),
      m_preferences(m_options.configDir, &m_preferencesProblem),
      m_types(builtinTypes()),
      m_library(std::make_unique<graph::Library>(graph::loadLibrary(librarySearchPath()))),
      m_document(starterGraph()),
      m_recent(m_options.configDir),
      m_recovery(m_options.configDir, m_options.autosaveSeconds),
      m_workerContext(m_window),
      m_worker([this](bool enter, std::string* error) { return m_workerContext.enter(enter, error); }),
      m_preview(std::make_unique<PreviewPanel>(m_worker)),
      m_thumbnails(m_worker) {
    // Every document gets the libraries' groups; the starter graph made above did not yet.
    Document::useLibrary(m_library.get());
    m_document = Document(starterGraph());
    m_types = libraryTypes();
    if (!m_preferencesProblem.empty()) std::fprintf(stderr, "shadegraph-editor: %s\n", m_preferencesProblem.c_str());
    for (const graph::Diagnostic& d : m_library->problems) {
        std::fprintf(stderr, "shadegraph-editor: %s\n", d.format().c_str());
        if (d.severity == graph::Severity::Error) m_error += d.format() + "\n";
    }
    // The first edits of any new node draw without a compile (pass_warming.h).
    m_worker.warm(graph::NodeRegistry::builtin().typeNames());
    m_recoverable = m_recovery.pending();
    installCrashRecovery(m_recovery.file());
    if (!m_options.file.empty()) openFile(m_options.file);
}

App::~App() {
    Document::useLibrary(nullptr);
    // A clean exit: nothing to recover next time (unsaved changes were confirmed away).
    discardRecovery();
}

bool App::rendering() const { return m_preview->rendering() || m_preview->checking() || (m_thumbnailsOn && m_thumbnails.rendering()); }

double App::thumbnailTime() const {
    const double time = m_preview->time();
    return m_preview->animating() ? std::floor(time * kThumbnailFps) / kThumbnailFps : time;
}

CanvasContext App::canvasContext() const {
    if (inGroup()) {  // thumbnails, badges and the viewed node of the dissolved copies (refreshScope)
        std::optional<graph::Link> viewed;
        if (m_viewed)
            if (auto found = m_flatToScope.find(m_viewed->node); found != m_flatToScope.end()) viewed = graph::Link{found->second, m_viewed->output};
        return CanvasContext{m_scopeGraph, *m_scopeTypes, m_scopeTyping, m_scopeErrors, m_thumbnailsOn && m_scopeFlat.has_value(),
                             [this](const std::string& id) {
                                 auto found = m_scopeToFlat.find(id);
                                 return found == m_scopeToFlat.end() ? AtlasImage() : m_thumbnails.get(found->second);
                             },
                             true, viewed};
    }
    return CanvasContext{m_document.graph(), types(), m_typing, m_preview->nodeErrors(), m_thumbnailsOn,
                         [this](const std::string& id) { return m_thumbnails.get(id); }, false, m_viewed};
}

void App::refreshAnalysis() {
    if (m_analysedRevision == m_document.revision()) return;
    m_analysedRevision = m_document.revision();
    m_typing = {};
    m_diagnostics = graph::validateGraph(m_document.graph(), m_library->types(), &m_typing, true);
    graph::noteLibrarySearchPath(m_diagnostics, *m_library);
    m_types = m_typing.types ? m_typing.types : libraryTypes();
    refreshScope();
}

bool App::frame(SyntheticInput* input, Screenshot* capture) {
    m_window.beginFrame(input, m_nextWait);
    probe::beginFrame();
    const double dt = ImGui::GetIO().DeltaTime;
    handleDrops();
    checkDisk(dt);
    refreshAnalysis();
    if (m_viewed && !canView(*m_viewed)) m_viewed.reset();  // deleted, or its output gone
    m_preview->setViewed(m_viewed);
    m_preview->setScope(inGroup() && m_scopeFlat ? &*m_scopeFlat : nullptr, m_scopeChanges);
    m_preview->setThumbnailRoots(m_thumbnailsOn);
    m_preview->setShown(!m_window.hidden());
    m_preview->update(m_document, types());
    for (const auto& [path, error] : m_preview->takeExported()) {
        if (error.empty()) m_status = "exported " + path;
        else m_error = "cannot export " + path + ":\n" + error;
    }
    // Inside a group, the canvas names the group's nodes and the preview their dissolved copies.
    const auto onCanvas = [this](const std::string& id) -> const std::string* {
        if (!inGroup()) return &id;
        auto found = m_flatToScope.find(id);
        return found == m_flatToScope.end() ? nullptr : &found->second;
    };
    // Not planned from a program glslang may still refuse (the preview then switches to one
    // without the roots, and a batch planned with the refused one would fail whole).
    if (m_thumbnailsOn && !m_preview->checking())
        m_thumbnails.update(
            previewGraph(), m_document.revision() + m_scopeChanges, m_document.generation(), types(),
            // Only what is on screen: a large graph's thumbnails come as the view reaches them.
            [&](const std::string& id) {
                const std::string* shown = onCanvas(id);
                return shown && m_canvas.thumbnailShown(*shown) && m_canvas.onScreen(*shown);
            },
            m_preview->thumbnailProgram(), m_preview->evaluation(), thumbnailTime());
    m_scopeErrors.clear();
    if (inGroup())
        for (const auto& [id, text] : m_preview->nodeErrors())
            if (const std::string* shown = onCanvas(id)) m_scopeErrors[*shown] = text;

    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(viewport->Pos);
    ImGui::SetNextWindowSize(viewport->Size);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
    // No background: Window::render's clear is it. ImGui's is a blended quad over the whole
    // window, which llvmpipe shades every frame; its one-pixel border stays.
    ImGui::Begin("shadegraph", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_MenuBar | ImGuiWindowFlags_NoMove |
                                            ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings |
                                            ImGuiWindowFlags_NoBackground | kNoTabbing);
    ImGui::PopStyleVar();
    ImDrawList* backdrop = ImGui::GetWindowDrawList();
    backdrop->PushClipRectFullScreen();
    backdrop->AddRect(viewport->Pos, ImVec2(viewport->Pos.x + viewport->Size.x, viewport->Pos.y + viewport->Size.y),
                      ImGui::GetColorU32(ImGuiCol_Border), 0.0f, 0, ImGui::GetStyle().WindowBorderSize);
    backdrop->PopClipRect();
    drawMenuBar();
    const float width = ImGui::GetContentRegionAvail().x;
    m_sideWidth = std::clamp(m_sideWidth, 240.0f, std::max(240.0f, width - m_paletteWidth - 300.0f));
    drawPalette();
    ImGui::SameLine(0, 0);
    splitter("split_left", true, kSplitter, ImGui::GetContentRegionAvail().y, &m_paletteWidth, 1.0f, 120.0f, width * 0.4f);
    ImGui::SameLine(0, 0);
    drawCentre();
    ImGui::SameLine(0, 0);
    splitter("split_right", true, kSplitter, ImGui::GetContentRegionAvail().y, &m_sideWidth, -1.0f, 240.0f, width * 0.6f);
    ImGui::SameLine(0, 0);
    drawSidePanel();
    handleShortcuts();
    drawModals();
    ImGui::End();
    drawHelp();
    std::string error;
    if (m_preferencesOpen && m_preferencesWindow.draw(&m_preferencesOpen, m_preferences, librarySources(), *m_library, &error)) {
        reloadLibrary();
        m_status = "node library folders: " + m_library->describeSearchPath();
    }
    if (!error.empty()) m_error = error;

    m_recovery.tick(m_document, dt);
    prepareCrashRecovery(m_document, ImGui::GetTime());
    m_window.setTitle(m_document.title());
    if (m_window.closeRequested()) {
        m_window.cancelClose();
        confirmThen([this] { m_quit = true; });
    }
    m_window.render(capture != nullptr);
    if (capture) *capture = m_window.capture();
    m_window.present();
    m_nextWait = nextWait();
    return !m_quit;
}

// [SECTION] Idle

double App::nextWait() {
    const ImGuiIO& io = ImGui::GetIO();
    bool input = io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f || io.MouseWheel != 0.0f || io.MouseWheelH != 0.0f ||
                 !io.InputQueueCharacters.empty();
    for (bool down : io.MouseDown) input = input || down;
    for (bool down : io.KeysDown) input = input || down;
    // ImGui settles hover, popups and layout over a frame or two after an event.
    if (input) m_settleFrames = kSettleFrames;
    const double requested = takeFrameRequest();
    if (m_settleFrames > 0) {
        --m_settleFrames;
        return 0.0;
    }
    return requested >= 0.0 ? std::min(requested, kIdleWaitSeconds) : kIdleWaitSeconds;
}

// [SECTION] Layout

void App::drawPalette() {
    ImGui::BeginChild("palette", ImVec2(m_paletteWidth, 0), true, kNoTabbing);
    ImGui::TextDisabled("Nodes");
    ImGui::SetNextItemWidth(-1);
    ImGui::InputTextWithHint("##palette_filter", "filter", &m_paletteFilter);
    probe::recordItem("palette/filter");
    std::string category;
    bool open = false;
    for (const graph::NodeDefinition* def : searchNodes(scopeTypes(), m_paletteFilter, std::nullopt)) {
        if (def->category != category) {
            category = def->category;
            ImGui::PushStyleColor(ImGuiCol_Header, categoryColor(category));
            open = ImGui::CollapsingHeader(category.c_str(), ImGuiTreeNodeFlags_DefaultOpen);
            ImGui::PopStyleColor();
        }
        if (!open) continue;
        // A library's entries in its colour: where a studio's own nodes are (the tooltip names the file).
        const bool fromLibrary = !librarySourceOf(def->type).empty();
        if (fromLibrary) ImGui::PushStyleColor(ImGuiCol_Text, kLibraryEntryColour);
        if (ImGui::Selectable(def->type.c_str())) addNodeAtCentre(*def);
        if (fromLibrary) ImGui::PopStyleColor();
        probe::recordItem("palette/" + def->type);
        // Dragged onto the canvas, the node goes where it is dropped (Canvas::draw takes it).
        if (ImGui::BeginDragDropSource()) {
            ImGui::SetDragDropPayload(kNodeTypePayload, def->type.data(), def->type.size());
            ImGui::TextUnformatted(def->type.c_str());
            ImGui::EndDragDropSource();
        } else if (ImGui::IsItemHovered()) {
            const std::string from = librarySourceOf(def->type);
            if (!def->doc.empty() || !from.empty())
                ImGui::SetTooltip("%s%s%s", def->doc.c_str(), !def->doc.empty() && !from.empty() ? "\n" : "", from.empty() ? "" : ("from " + from).c_str());
        }
    }
    if (!m_library->searchPath.empty() || !m_library->groups.empty()) {
        ImGui::Separator();
        ImGui::TextColored(kLibraryEntryColour, "%zu library types", m_library->groups.size() + m_library->nodeFiles.size());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("from %s\n(Edit > Preferences)", m_library->describeSearchPath().c_str());
    }
    ImGui::EndChild();
}

void App::drawCentre() {
    const float width = std::max(100.0f, ImGui::GetContentRegionAvail().x - m_sideWidth - kSplitter);
    ImGui::BeginGroup();
    const float height = ImGui::GetContentRegionAvail().y;
    m_bottomHeight = std::clamp(m_bottomHeight, 60.0f, std::max(60.0f, height - 150.0f));
    ImGui::BeginChild("canvas_window", ImVec2(width, height - m_bottomHeight - kSplitter), false,
                      ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoMove | kNoTabbing);
    const ImVec2 size = ImGui::GetContentRegionAvail();
    const CanvasContext context = canvasContext();
    for (CanvasEdit& edit : m_canvas.draw(context, size)) executeInScope(std::move(edit.command), edit.merge);
    handleGroupAction(m_canvas.takeGroupAction());
    if (const std::optional<ViewRequest> view = m_canvas.takeViewRequest()) handleViewRequest(*view);
    drawBreadcrumb();
    m_canvasCentre = m_canvas.view().screenToGrid(ImVec2(m_canvas.view().origin.x + size.x * 0.5f, m_canvas.view().origin.y + size.y * 0.5f));
    ImGui::EndChild();
    ImGui::PushID("bottom");
    splitter("split_bottom", false, kSplitter, width, &m_bottomHeight, -1.0f, 60.0f, height - 150.0f);
    ImGui::PopID();
    ImGui::BeginChild("bottom_panels", ImVec2(width, m_bottomHeight), true, kNoTabbing);
    if (ImGui::BeginTabBar("bottom_tabs")) {
        // Validation's findings; when there are none, the generator's and glslang's.
        std::vector<graph::Diagnostic> diagnostics = m_diagnostics.empty() ? m_preview->live().diagnostics() : m_diagnostics;
        if (m_diagnostics.empty())
            diagnostics.insert(diagnostics.end(), m_preview->shaderDiagnostics().begin(), m_preview->shaderDiagnostics().end());
        diagnostics.insert(diagnostics.end(), m_preview->renderNotes().begin(), m_preview->renderNotes().end());
        m_problems = collectProblems(diagnostics, m_preview->driverMessages(), m_preview->renderError());
        const std::string problemsLabel = "Problems (" + std::to_string(m_problems.size()) + ")###problems";
        if (ImGui::BeginTabItem(problemsLabel.c_str())) {
            const std::string clicked = drawProblems(m_problems);
            if (!clicked.empty() && m_document.graph().find(clicked)) m_canvas.select(clicked);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("GLSL")) {
            if (m_code.draw(m_preview->live().ok() ? &m_preview->live().generated() : nullptr)) {
                const std::filesystem::path folder = m_document.hasPath() ? m_document.path().parent_path() : std::filesystem::current_path();
                const std::string stem = m_document.hasPath() ? m_document.path().stem().string() : "shader";
                m_dialog.open("Export GLSL", folder, {".frag"}, true, stem + ".frag");
                m_dialogDone = [this](const std::string& path) { exportGlsl(withExtension(path, ".frag")); };
            }
            ImGui::EndTabItem();
        }
        ImGui::EndTabBar();
    }
    ImGui::EndChild();
    ImGui::EndGroup();
}

void App::drawSidePanel() {
    ImGui::BeginChild("side", ImVec2(0, 0), true, kNoTabbing);
    ImGui::TextDisabled("Preview");
    m_preview->draw(m_document);
    ImGui::Separator();
    ImGui::TextDisabled("Inspector");
    const std::set<std::string>& selection = m_canvas.selection();
    if (selection.size() > 1) ImGui::TextDisabled("%d nodes selected", int(selection.size()));
    else if (selection.empty() && !m_canvas.selectedFrame().empty()) m_inspector.drawFrame(m_document, m_canvas.selectedFrame());
    else if (const graph::Group* group = inGroup() && selection.empty() ? m_document.graph().findGroup(m_entered.back().group) : nullptr) {
        // Inside a group with nothing selected: its interface. (The group may have gone this very
        // frame, by an undo from the menu: refreshScope() backs out next frame.)
        if (ImGui::Button("Save group to library...")) m_saveGroup.open(group->name);
        probe::recordItem("inspector/save_group");
        if (graph::CommandPtr edit = m_groupInterface.draw(m_document.graph(), *group)) m_document.execute(std::move(edit));
    }
    else {
        const graph::Node* node = selection.size() == 1 ? scopeGraph().find(*selection.begin()) : nullptr;
        if (node && m_document.graph().findGroup(node->type)) {  // an instance: its group's interface is a click away
            if (ImGui::Button("Edit interface (Ctrl+Alt+G)")) handleGroupAction(GroupAction::EditInterface);
            probe::recordItem("inspector/edit_interface");
            ImGui::SameLine();
            if (ImGui::Button("Save to library...")) m_saveGroup.open(node->type);
            probe::recordItem("inspector/save_group");
        }
        m_inspector.draw(EditScope{scopeGraph(), [this](graph::CommandPtr c, bool merge) { executeInScope(std::move(c), merge); }},
                         scopeTypes(), selection.empty() ? std::string() : *selection.begin());
    }
    ImGui::EndChild();
}

void App::drawHelp() {
    if (!m_helpOpen) return;
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    // Sized to its longest line: a fixed width cut the text off.
    if (ImGui::Begin("Shortcuts (F1)", &m_helpOpen, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize)) {
        if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg)) {
            for (const auto& row : kShortcuts) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(row[0]);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(row[1]);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

// [SECTION] Groups

void App::executeInScope(graph::CommandPtr command, bool merge) {
    if (inGroup() && !m_document.graph().findGroup(m_entered.back().group)) return;  // gone this frame (an undo)
    if (inGroup()) command = graph::inGroup(m_entered.back().group, std::move(command));
    m_document.execute(std::move(command), merge);
}

void App::refreshScope() {
    // An undo or a reload may take the group away: back out to what still exists.
    while (inGroup() && !m_document.graph().findGroup(m_entered.back().group)) m_entered.pop_back();
    ++m_scopeChanges;
    m_scopeFlat.reset();
    m_scopeToFlat.clear();
    m_flatToScope.clear();
    if (!inGroup()) return;
    const graph::Group& group = *m_document.graph().findGroup(m_entered.back().group);
    m_scopeGraph = graph::groupBody(m_document.graph(), group);
    m_scopeTypes = std::make_unique<graph::NodeRegistry>(graph::bodyRegistry(group, types()));
    m_scopeTyping = {};
    graph::validateGraph(m_scopeGraph, *m_scopeTypes, &m_scopeTyping, false);  // its problems are listed with the graph's
    // The material with the entered instances dissolved: what the preview draws meanwhile, so that
    // the group's nodes (as the instance entered through sees them) get thumbnails and badges.
    std::vector<std::string> path;
    for (const EnteredGroup& entered : m_entered) path.push_back(entered.instance);
    std::string why;
    m_scopeFlat = graph::dissolvedAlong(m_document.graph(), path, &m_scopeToFlat, &why);
    for (const auto& [inner, flat] : m_scopeToFlat) m_flatToScope[flat] = inner;
}

const graph::Graph& App::previewGraph() const { return inGroup() && m_scopeFlat ? *m_scopeFlat : m_document.graph(); }

void App::handleGroupAction(GroupAction action) {
    const std::set<std::string>& selection = m_canvas.selection();
    const std::vector<std::string> selected(selection.begin(), selection.end());
    switch (action) {
        case GroupAction::None: return;
        case GroupAction::Group: {
            std::string name, instance, error;
            std::vector<std::string> grouped;
            const auto group = [&](const graph::Graph& scope) {
                return graph::groupNodes(scope, scopeTypes(), selected, &name, &instance, &error, &grouped);
            };
            // Inside a group, the new group's instance goes among the group's nodes (every instance
            // of the outer group gets it).
            graph::CommandPtr command =
                inGroup() ? graph::withinGroup(m_document.graph(), m_entered.back().group, group, &error) : group(m_document.graph());
            if (!command) {
                m_status = "cannot group: " + error;
                return;
            }
            m_document.execute(std::move(command));
            m_canvas.select(instance);
            m_status = "grouped " + nodesText(grouped.size()) + " into \"" + name + "\" (Tab enters it, Alt+G ungroups)";
            if (grouped.size() > selected.size()) m_status += "; the nodes a function input reads joined it";
            return;
        }
        case GroupAction::Ungroup: {
            if (selected.size() != 1) {
                m_status = "select one group instance to ungroup it";
                return;
            }
            std::vector<std::string> added;
            std::string error;
            const auto ungroup = [&](const graph::Graph& scope) { return graph::ungroupNode(scope, selected.front(), &added, &error); };
            graph::CommandPtr command =
                inGroup() ? graph::withinGroup(m_document.graph(), m_entered.back().group, ungroup, &error) : ungroup(m_document.graph());
            if (!command) {
                m_status = "cannot ungroup: " + error;
                return;
            }
            m_document.execute(std::move(command));
            m_canvas.clearSelection();
            m_status = "ungrouped \"" + selected.front() + "\" into " + nodesText(added.size());
            return;
        }
        case GroupAction::Enter: {
            const graph::Node* node = selected.size() == 1 ? scopeGraph().find(selected.front()) : nullptr;
            if (!node || !m_document.graph().findGroup(node->type)) return;
            const EnteredGroup entered{node->type, node->id};  // copies: refreshScope() replaces the scope's nodes
            m_entered.push_back(entered);
            m_canvas.clearSelection();
            refreshScope();
            m_canvas.frameAll();
            m_status = "editing group \"" + entered.group + "\": every instance changes (Tab leaves)";
            return;
        }
        case GroupAction::EditInterface: {
            // The inspector edits a group's interface when the group is shown and nothing in it is
            // selected: into the selected instance's group, or the shown group's selection cleared.
            const graph::Node* node = selected.size() == 1 ? scopeGraph().find(selected.front()) : nullptr;
            if (node && m_document.graph().findGroup(node->type)) {
                handleGroupAction(GroupAction::Enter);
            } else if (inGroup()) {
                m_canvas.clearSelection();
            } else {
                m_status = "select a group instance to edit its group's interface";
                return;
            }
            m_status = "the inspector edits the interface of group \"" + m_entered.back().group + "\" (Tab leaves)";
            return;
        }
        case GroupAction::Leave: {
            if (!inGroup()) return;
            const std::string instance = m_entered.back().instance;
            m_entered.pop_back();
            m_canvas.clearSelection();
            refreshScope();
            if (scopeGraph().find(instance)) m_canvas.select(instance);
            m_canvas.frameAll();
            m_status.clear();
            return;
        }
    }
}

// [SECTION] Libraries

LibrarySources App::librarySources() const {
    LibrarySources sources;
    sources.commandLine = m_options.libraries;
    for (const std::filesystem::path& folder : graph::librarySearchPath({}, std::getenv("SHADEGRAPH_LIBRARY_PATH")))
        sources.environment.push_back(folder.string());
    return sources;
}

std::vector<std::filesystem::path> App::librarySearchPath() const {
    const LibrarySources sources = librarySources();
    std::vector<std::string> folders = sources.commandLine;
    folders.insert(folders.end(), m_preferences.libraryFolders().begin(), m_preferences.libraryFolders().end());
    folders.insert(folders.end(), sources.environment.begin(), sources.environment.end());
    return graph::librarySearchPath(folders, nullptr);
}

std::string App::librarySourceOf(const std::string& type) const {
    for (const graph::Group& g : m_library->groups)
        if (g.name == type) return g.library;
    for (const auto& [node, file] : m_library->nodeFiles)
        if (node == type) return file;
    return "";
}

void App::reloadLibrary() {
    m_retiredLibraries.push_back(std::move(m_library));
    m_library = std::make_unique<graph::Library>(graph::loadLibrary(librarySearchPath()));
    Document::useLibrary(m_library.get());
    m_document.libraryChanged();
    m_types = libraryTypes();
    m_analysedRevision = ~0ull;  // validated again against the new types
    refreshAnalysis();
}

void App::saveGroupToLibrary(const std::filesystem::path& folder) {
    const std::string name = m_saveGroup.group();
    std::filesystem::path written;
    std::string error;
    if (!graph::saveGroupToLibrary(m_document.graph(), name, folder, &written, &error)) {
        m_error = "cannot save group \"" + name + "\" to the library:\n" + error;
        return;
    }
    reloadLibrary();
    const auto loaded = std::find_if(m_library->groups.begin(), m_library->groups.end(), [&](const graph::Group& g) { return g.name == name; });
    m_status = "saved group \"" + name + "\" to " + written.string();
    if (loaded == m_library->groups.end() || std::filesystem::path(loaded->library) != written)
        m_status += "; a library folder earlier on the search path has a group of that name, which wins";
    else
        m_status += "; the palette lists it under " + (loaded->category.empty() ? std::string("Groups") : loaded->category);
}

bool App::canView(const graph::Link& output) const {
    const graph::Node* node = previewGraph().find(output.node);
    const graph::NodeDefinition* def = node ? types().resolve(*node) : nullptr;
    return def && def->outputIndex(output.output) >= 0;
}

void App::handleViewRequest(const ViewRequest& request) {
    if (!request.output) {
        if (m_viewed) m_status = "the preview shows the material";
        m_viewed.reset();
        return;
    }
    graph::Link output = *request.output;
    if (inGroup()) {  // the node as the instance entered through computes it
        auto found = m_scopeToFlat.find(output.node);
        if (found == m_scopeToFlat.end()) {
            m_status = m_scopeFlat ? "the group's boundary nodes have no value of their own to show"
                                   : "a muted instance on the way in: the group's nodes are not what the preview draws";
            return;
        }
        output.node = found->second;
    }
    if (!canView(output)) return;
    m_viewed = output;
    m_status = "the preview shows " + m_viewed->node + "." + m_viewed->output + " (Ctrl+Shift+click the output node for the material)";
}

void App::forgetDocumentView() {
    m_canvas.forgetDocument();
    m_canvas.frameAll();
    m_viewed.reset();
}

void App::drawBreadcrumb() {
    if (!inGroup()) return;
    // Over the canvas's top left corner: where the canvas shows, as a path of groups.
    std::string path = m_document.hasPath() ? m_document.path().filename().string() : std::string("graph");
    for (const EnteredGroup& g : m_entered) path += "  >  " + g.group + " (" + g.instance + ")";
    path += "      Tab: back out";
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 at(m_canvas.view().origin.x + 8.0f, m_canvas.view().origin.y + 6.0f);
    const ImVec2 textSize = ImGui::CalcTextSize(path.c_str());
    draw->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + textSize.x + 4, at.y + textSize.y + 2), IM_COL32(60, 40, 90, 230), 3.0f);
    draw->AddText(at, IM_COL32(235, 225, 255, 255), path.c_str());
}

// [SECTION] Arrange

void App::arrange() {
    const auto shown = [this](const graph::Node& node, const graph::NodeDefinition*) {
        return m_thumbnailsOn && m_canvas.thumbnailShown(node.id);
    };
    std::vector<graph::CommandPtr> moves;
    for (const auto& [id, pos] : arrangeNodes(scopeGraph(), scopeTypes(), shown)) {
        const graph::Node* node = scopeGraph().find(id);
        const std::array<double, 2> delta{pos[0] - node->pos[0], pos[1] - node->pos[1]};
        if (delta[0] != 0.0 || delta[1] != 0.0) moves.push_back(graph::moveNodes({id}, delta));
    }
    if (!moves.empty()) executeInScope(graph::group("arrange nodes", std::move(moves)));
    m_canvas.frameAll();
}

// [SECTION] Menus and shortcuts

void App::drawMenuBar() {
    if (!ImGui::BeginMenuBar()) return;
    const bool fileMenu = ImGui::BeginMenu("File");
    probe::recordItem("menu/File");
    if (fileMenu) {
        if (ImGui::MenuItem("New", "Ctrl+N")) confirmThen([this] { newDocument(); });
        if (ImGui::MenuItem("Open...", "Ctrl+O")) openFile("");
        if (ImGui::BeginMenu("Open Recent", !m_recent.files().empty())) {
            for (const std::string& file : m_recent.files())
                if (ImGui::MenuItem(file.c_str())) openFile(file);
            closeMenuOnEscape();
            ImGui::EndMenu();
        }
        if (ImGui::MenuItem("Save", "Ctrl+S")) save();
        if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) saveAs();
        ImGui::Separator();
        if (ImGui::MenuItem("Export Preview Image...")) {
            m_dialog.open("Export preview image", std::filesystem::current_path(), {".png", ".exr", ".jpg"}, true, "preview.png");
            m_dialogDone = [this](const std::string& path) {
                std::string error;
                if (m_preview->exportImage(m_document, withExtension(path, ".png"), 1024, &error)) m_status = "exporting " + path;
                else m_error = error;
            };
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Quit")) confirmThen([this] { m_quit = true; });
        closeMenuOnEscape();
        ImGui::EndMenu();
    }
    const bool editMenu = ImGui::BeginMenu("Edit");
    probe::recordItem("menu/Edit");
    if (editMenu) {
        const std::string undo = "Undo " + m_document.history().undoLabel(), redo = "Redo " + m_document.history().redoLabel();
        if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, m_document.history().canUndo())) m_document.undo();
        if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, m_document.history().canRedo())) m_document.redo();
        ImGui::Separator();
        if (ImGui::MenuItem("Arrange nodes", nullptr, false, !m_document.graph().nodes.empty())) arrange();
        ImGui::Separator();
        if (ImGui::MenuItem("Preferences...")) m_preferencesOpen = true;
        probe::recordItem("menu/Edit/Preferences");
        closeMenuOnEscape();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        ImGui::MenuItem("Node thumbnails", nullptr, &m_thumbnailsOn);
        if (ImGui::MenuItem("Frame all", "Home")) m_canvas.frameAll();
        ImGui::MenuItem("Shortcuts", "F1", &m_helpOpen);
        closeMenuOnEscape();
        ImGui::EndMenu();
    }
    ImGui::TextDisabled("%s", m_document.title().c_str());
    if (!m_recovery.error().empty()) {
        // Until an autosave works again, unsaved work would not survive a crash: say so, always.
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "  autosave failed: unsaved changes are not protected");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\nFree some disk space, or save the graph elsewhere.", m_recovery.error().c_str());
    }
    if (!m_status.empty()) {
        ImGui::SameLine();
        ImGui::TextDisabled("  %s", m_status.c_str());
    }
    ImGui::EndMenuBar();
}

void App::handleShortcuts() {
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsKeyPressed(GLFW_KEY_F1, false)) m_helpOpen = !m_helpOpen;
    if (io.WantTextInput) return;  // Ctrl+Z in a text field belongs to the field
    if (ctrlKey(GLFW_KEY_Z)) m_document.undo();
    if (ctrlKey(GLFW_KEY_Z, true) || ctrlKey(GLFW_KEY_Y)) m_document.redo();
    if (ctrlKey(GLFW_KEY_S)) save();
    if (ctrlKey(GLFW_KEY_S, true)) saveAs();
    if (ctrlKey(GLFW_KEY_O)) openFile("");
    if (ctrlKey(GLFW_KEY_N)) confirmThen([this] { newDocument(); });
}

// [SECTION] Files

void App::discardRecovery() {
    // The previous session's recovery file is the user's until they answer the prompt: opening
    // the file given on the command line, or quitting, must not delete it.
    if (m_recoverable) return;
    m_recovery.discard();
    clearCrashRecovery();
}

void App::confirmThen(std::function<void()> action) {
    if (!m_document.dirty()) {
        action();
        return;
    }
    m_confirmed = std::move(action);
    m_confirmRequested = true;
}

void App::newDocument() {
    m_document = Document(starterGraph());
    forgetDocumentView();
    discardRecovery();
    m_status = "new graph";
}

void App::openFile(const std::string& path) {
    if (path.empty()) {
        const std::filesystem::path folder = m_document.hasPath() ? m_document.path().parent_path() : std::filesystem::current_path();
        m_dialog.open("Open graph", folder, {".json"}, false);
        m_dialogDone = [this](const std::string& chosen) { openFile(chosen); };
        return;
    }
    confirmThen([this, path] {
        std::string error;
        if (!m_document.open(path, &error)) {
            m_error = "cannot open " + path + ":\n" + error;
            return;
        }
        m_recent.add(m_document.path());
        discardRecovery();
        forgetDocumentView();
        m_status = "opened " + m_document.path().filename().string();
    });
}

void App::save(std::function<void()> after) {
    if (!m_document.hasPath()) {
        saveAs(std::move(after));
        return;
    }
    saveTo(m_document.path(), std::move(after));
}

void App::saveAs(std::function<void()> after) {
    const std::filesystem::path folder = m_document.hasPath() ? m_document.path().parent_path() : std::filesystem::current_path();
    const std::string name = m_document.hasPath() ? m_document.path().filename().string() : "untitled.json";
    m_dialog.open("Save graph as", folder, {".json"}, true, name);
    m_dialogDone = [this, after](const std::string& path) { saveTo(withExtension(path, ".json"), after); };
}

void App::saveTo(const std::filesystem::path& path, std::function<void()> after, bool replaceReadOnly) {
    if (!replaceReadOnly && graph::isReadOnlyFile(path)) {
        m_readOnly = ReadOnlyQuestion{path, std::move(after)};
        return;  // asked in drawModals
    }
    std::string error;
    if (!m_document.saveAs(path, &error, graph::AtomicWriteOptions{replaceReadOnly})) {
        m_error = error;
        return;
    }
    discardRecovery();
    m_recent.add(m_document.path());
    m_status = "saved " + m_document.path().filename().string();
    if (after) after();
}

void App::exportGlsl(const std::string& path) {
    const codegen::Program& program = m_preview->live().generated();
    std::string error;
    const std::string vert = std::filesystem::path(path).replace_extension(".vert").string();
    if (graph::writeFileAtomically(path, program.fragmentSource, &error) &&
        graph::writeFileAtomically(vert, program.vertexSource, &error))
        m_status = "exported " + path + " and " + std::filesystem::path(vert).filename().string();
    else
        m_error = error;
}

void App::addNodeAtCentre(const graph::NodeDefinition& def) {
    // In view, near the centre, clear of every other node (a second click never stacks them).
    graph::Node probeNode;
    probeNode.type = def.type;
    const NodeLayout size = layoutNode(probeNode, &def, m_thumbnailsOn && !def.outputs.empty() && def.type != graph::kRerouteType);
    const ImVec2 extent(size.max.x - size.min.x, size.max.y - size.min.y);
    const std::array<double, 2> at =
        m_canvas.freeSpot(canvasContext(), ImVec2(m_canvasCentre.x - extent.x * 0.5f, m_canvasCentre.y - extent.y * 0.5f), extent);
    std::string id;
    executeInScope(placeNode(scopeGraph(), def, at, std::nullopt, &id));
    m_canvas.selectOnly(id);
}

void App::addTextureNode(const std::string& path) {
    const graph::NodeDefinition* def = types().find("texture");
    if (!def) return;
    std::string id;
    std::vector<graph::CommandPtr> steps;
    steps.push_back(placeNode(scopeGraph(), *def, {m_canvasCentre.x, m_canvasCentre.y}, std::nullopt, &id));
    steps.push_back(graph::setSetting(id, "file", graph::Json(graph::storedPath(scopeGraph(), path))));
    executeInScope(graph::group("add texture", std::move(steps)));
    m_canvas.select(id);
}

void App::useMeshFile(const std::string& path) {
    graph::Preview preview = m_document.graph().preview;
    preview.mesh = graph::storedPath(m_document.graph(), path);
    m_document.execute(graph::setPreview(preview));
    m_status = "preview mesh: " + std::filesystem::path(path).filename().string();
}

void App::handleDrops() {
    for (const std::string& path : m_window.takeDrops()) {
        if (std::filesystem::path(path).extension() == ".json") openFile(path);
        else if (isImageFile(path)) addTextureNode(path);
        else if (graph::hasMeshFileExtension(path)) useMeshFile(path);
        else m_status = "cannot use dropped file " + path;
    }
}

void App::checkDisk(double seconds) {
    if (!m_watch.changed(m_document.path(), m_document.diskTime(), seconds)) return;
    if (m_document.dirty()) {
        m_diskChanged = true;  // ask in drawModals
        return;
    }
    std::string error;
    const std::filesystem::path path = m_document.path();
    if (m_document.open(path, &error)) m_status = "reloaded " + path.filename().string() + " (changed on disk)";
    else m_status = "the file changed on disk and no longer loads";
}

void App::drawModals() {
    bool foldersChanged = false;
    std::string error;
    const std::optional<std::filesystem::path> folder = m_saveGroup.draw(*m_library, m_preferences, &foldersChanged, &error);
    if (!error.empty()) m_error = error;
    if (foldersChanged) reloadLibrary();
    if (folder) saveGroupToLibrary(*folder);
    if (m_confirmRequested) {
        ImGui::OpenPopup("Unsaved changes");
        m_confirmRequested = false;
    }
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("%s has unsaved changes.", m_document.hasPath() ? m_document.path().filename().string().c_str() : "The graph");
        auto run = [this] {
            std::function<void()> action = std::move(m_confirmed);
            m_confirmed = nullptr;
            ImGui::CloseCurrentPopup();
            if (action) action();
        };
        if (ImGui::Button("Save")) {
            std::function<void()> action = std::move(m_confirmed);
            m_confirmed = nullptr;
            ImGui::CloseCurrentPopup();
            save(std::move(action));
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard changes")) run();
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) {
            m_confirmed = nullptr;
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }

    if (m_recoverable) ImGui::OpenPopup("Recover unsaved work?");
    if (ImGui::BeginPopupModal("Recover unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        const std::string from = m_recoverable && !m_recoverable->originalPath.empty() ? m_recoverable->originalPath.string() : "an untitled graph";
        ImGui::Text("The last session ended with unsaved changes to %s.", from.c_str());
        const bool recover = ImGui::Button("Recover");
        probe::recordItem("recovery/recover");
        if (recover) {
            m_document.adoptUnsaved(std::move(m_recoverable->graph), m_recoverable->originalPath);
            m_recoverable.reset();
            m_canvas.frameAll();
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        const bool discard = ImGui::Button("Discard");
        probe::recordItem("recovery/discard");
        if (discard) {
            m_recoverable.reset();
            m_recovery.discard();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }

    if (m_readOnly && !m_readOnly->asked) {
        ImGui::OpenPopup("Replace a read-only file?");
        m_readOnly->asked = true;
    }
    if (ImGui::BeginPopupModal("Replace a read-only file?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("%s is read-only.", m_readOnly ? m_readOnly->path.string().c_str() : "The file");
        ImGui::TextUnformatted("Replacing it keeps it read-only. Save As writes a copy elsewhere.");
        const bool replace = ImGui::Button("Replace");
        probe::recordItem("readonly/replace");
        if (replace) {
            ReadOnlyQuestion question = std::move(*m_readOnly);
            m_readOnly.reset();
            ImGui::CloseCurrentPopup();
            saveTo(question.path, std::move(question.after), true);
        }
        ImGui::SameLine();
        if (ImGui::Button("Save As...")) {
            std::function<void()> after = std::move(m_readOnly->after);
            m_readOnly.reset();
            ImGui::CloseCurrentPopup();
            saveAs(std::move(after));
        }
        ImGui::SameLine();
        const bool cancel = ImGui::Button("Cancel");
        probe::recordItem("readonly/cancel");
        if (cancel) {
            m_readOnly.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }

    if (m_diskChanged) {
        ImGui::OpenPopup("File changed on disk");
        m_diskChanged = false;
    }
    if (ImGui::BeginPopupModal("File changed on disk", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("%s was changed by another program.", m_document.path().filename().string().c_str());
        if (ImGui::Button("Reload (lose my changes)")) {
            std::string error;
            if (!m_document.open(m_document.path(), &error)) m_error = error;
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Keep mine")) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }

    if (std::optional<std::string> chosen = m_dialog.draw(); chosen && m_dialogDone) {
        auto done = std::move(m_dialogDone);
        m_dialogDone = nullptr;
        done(*chosen);
    }

    if (!m_error.empty()) ImGui::OpenPopup("Error");
    if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        // A file with many problems names them all: past most of the window they scroll, so
        // that OK stays on screen (it ran off the bottom with a few hundred).
        const ImVec2 text = ImGui::CalcTextSize(m_error.c_str());
        const ImVec2 screen = ImGui::GetMainViewport()->Size;
        const ImVec2 limit(screen.x * 0.75f, screen.y * 0.6f);
        if (text.x > limit.x || text.y > limit.y) {
            const ImGuiStyle& style = ImGui::GetStyle();
            const float margin = 2.0f * style.WindowPadding.x + style.ScrollbarSize;
            ImGui::BeginChild("error_text", ImVec2(std::min(text.x + margin, limit.x), std::min(text.y + margin, limit.y)), true,
                              ImGuiWindowFlags_HorizontalScrollbar);
            ImGui::TextUnformatted(m_error.c_str());
            ImGui::EndChild();
        } else {
            ImGui::TextUnformatted(m_error.c_str());
        }
        if (ImGui::Button("OK")) {
            m_error.clear();
            ImGui::CloseCurrentPopup();
        }
        probe::recordItem("error/ok");
        ImGui::SameLine();
        if (ImGui::Button("Copy")) ImGui::SetClipboardText(m_error.c_str());
        probe::recordItem("error/copy");
        ImGui::EndPopup();
    }
}

}  // namespace editor
