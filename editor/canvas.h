// The node canvas, drawn on ImGui's draw list. It draws the graph::Graph it is given and returns
// edit commands; it never changes the graph itself. It is the only code that knows how nodes look.
//
// Features: pan (middle drag, Alt+drag), zoom about the cursor (wheel), nodes coloured by
// category, pins by type, bezier links, link by dragging output -> input (incompatible pins
// dimmed), drag a link off an input to detach or move it, click/box select, multi-drag (one
// undo step), delete (X, Delete), duplicate (Ctrl+D), copy/paste (Ctrl+C/V, as graph JSON),
// frame selection (F) / all (Home), add-node search (Shift+A, Tab, or a link dropped on empty
// canvas), per-node thumbnails, compile-error badges, link cut (Ctrl+right-drag), reroutes
// (Shift+right-drag across links, double-click on a link), a right-click context menu.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include <imgui.h>

#include "editor/display_texture.h"
#include "editor/node_layout.h"
#include "editor/node_search.h"
#include "graph/commands.h"
#include "graph/node_registry.h"
#include "graph/validate.h"

namespace editor {

// The drag-and-drop payload of a palette entry: the node type's name.
constexpr const char* kNodeTypePayload = "shadegraph/node-type";

// Screen = origin + pan + grid * zoom. Grid units are node-position units (pixels at zoom 1).
struct CanvasView {
    ImVec2 origin;          // screen position of the canvas's top-left corner
    ImVec2 pan{40.0f, 60.0f};
    float zoom = 1.0f;

    ImVec2 gridToScreen(ImVec2 g) const { return ImVec2(origin.x + pan.x + g.x * zoom, origin.y + pan.y + g.y * zoom); }
    ImVec2 screenToGrid(ImVec2 s) const { return ImVec2((s.x - origin.x - pan.x) / zoom, (s.y - origin.y - pan.y) / zoom); }
    // Zooms to `zoom` keeping the grid point under `screen` where it is.
    void zoomAbout(ImVec2 screen, float zoom);
};

struct CanvasEdit {
    graph::CommandPtr command;
    bool merge = false;  // continues the previous edit (a drag): History::execute's merge
};

// What the canvas reads besides the graph.
struct CanvasContext {
    const graph::Graph& graph;
    const graph::NodeRegistry& registry;
    const graph::GraphTyping& typing;
    const std::map<std::string, std::string>& errors;  // node id -> compile error text (badges)
    bool thumbnails = true;                             // global switch
    // The thumbnail of a node, or none while it is not ready.
    std::function<AtlasImage(const std::string& node)> thumbnail;
    // The graph is a group's nodes (the editor entered the group): no frames there.
    bool inGroup = false;
    // The node output the main preview shows instead of the material (Ctrl+Shift+click), if any.
    std::optional<graph::Link> viewed = std::nullopt;
};

// Ctrl+Shift+click: what the user asked the main preview to show; the app decides (inside a group
// a node stands for every instance's).
struct ViewRequest {
    std::optional<graph::Link> output;  // none: the material again (a click on the output node)
};

// What the user asked of groups in a frame; the app carries it out, since it changes what the
// canvas shows (Tab) or needs the graph's types (Ctrl+G, Alt+G).
enum class GroupAction { None, Group, Ungroup, Enter, Leave, EditInterface };

class Canvas {
public:
    // Draws into the current window, filling `size`, and returns the edits the user made.
    std::vector<CanvasEdit> draw(const CanvasContext& context, ImVec2 size);

    const std::set<std::string>& selection() const { return m_selection; }
    // Ctrl+G groups the selection, Alt+G ungroups the selected instance, Tab enters it or leaves
    // the group shown, Ctrl+Alt+G edits the selected instance's (or the shown group's) interface;
    // None when nothing was asked since the last call.
    GroupAction takeGroupAction() { return std::exchange(m_groupAction, GroupAction::None); }
    // Ctrl+Shift+click on a node shows its output (again: its next one; on an output pin: that
    // one), on the output node the material; none when nothing was asked since the last call.
    std::optional<ViewRequest> takeViewRequest() { return std::exchange(m_viewRequest, std::nullopt); }
    // Nothing selected and no drag going on: the canvas is about to show another graph (Tab).
    void clearSelection() {
        m_selection.clear();
        m_selectedFrame.clear();
        m_interaction = Interaction::Idle;
    }
    // Another document: nothing of this one's view state (selection, collapsed nodes, hidden
    // thumbnails) may stick to the new one's nodes of the same ids.
    void forgetDocument() {
        clearSelection();
        m_selectedLink.reset();
        m_hiddenThumbnails.clear();
        m_collapsed.clear();
    }
    // The selected frame's id ("" for none): a click on a frame's empty part selects it.
    const std::string& selectedFrame() const { return m_selectedFrame; }
    void select(const std::string& id);  // selects only this node and frames it
    void selectOnly(const std::string& id) {  // selects only this node; the view stays
        m_selection = {id};
        m_selectedLink.reset();
    }
    void frameAll() { m_frameRequest = Frame::All; }
    const CanvasView& view() const { return m_view; }
    bool menuOpen() const { return m_menuShown; }  // the right-click context menu, as last drawn
    bool thumbnailShown(const std::string& id) const { return !m_hiddenThumbnails.count(id) && !m_collapsed.count(id); }
    bool collapsed(const std::string& id) const { return m_collapsed.count(id) > 0; }
    // Whether the node was on screen in the last frame drawn (thumbnails are drawn for those only).
    bool onScreen(const std::string& id) const { return m_drawn.count(id) > 0; }

    // Where a node of `size` (grid units) can go near grid point `near` (its top-left) without
    // touching another node, in view if there is room.
    std::array<double, 2> freeSpot(const CanvasContext& context, ImVec2 near, ImVec2 size) const;

    // Screen positions of a pin and of a node's header, for scripted tests that aim the mouse.
    std::optional<ImVec2> pinScreenPos(const CanvasContext& context, const std::string& node, const std::string& pin,
                                       bool output) const;
    std::optional<ImVec2> headerScreenPos(const CanvasContext& context, const std::string& node) const;
    // A node's box on screen (top-left, bottom-right), thumbnail included.
    std::optional<std::pair<ImVec2, ImVec2>> nodeScreenRect(const CanvasContext& context, const std::string& node) const;

private:
    // Grabbing: Blender's G, the selection follows the mouse until a click or Enter places it, or
    // Escape or a right click puts it back.
    // Cutting (Ctrl+right-drag) and Rerouting (Shift+right-drag) draw a stroke across links;
    // RightPress is a right button held down that, released in place, opens the context menu.
    enum class Interaction { Idle, DraggingNodes, DraggingFrame, DraggingLink, BoxSelect, Panning, Grabbing, Cutting, Rerouting, RightPress };
    // What a key or the context menu asks; perform() does it, so both do the same.
    enum class Action {
        Delete, Dissolve, Copy, Paste, Duplicate, DuplicateAndGrab, Grab, Mute, FrameNodes, Group, Ungroup,
        EnterGroup, LeaveGroup, AddNode, ViewSelected, ViewAll, Collapse, ToggleThumbnail, InsertReroute, ViewOutput,
        EditInterface
    };
    enum class Frame { None, All, Selection };

    struct PinRef {
        std::string node;
        int index = 0;
        bool output = false;
    };
    struct LinkRef {  // an input with a link in it
        std::string node;
        std::string input;
    };

    struct Layouts {
        std::vector<NodeLayout> nodes;                   // parallel to graph.nodes
        std::vector<const graph::NodeDefinition*> defs;  // null for unknown types
        std::vector<std::string> ids;
        std::unordered_map<std::string_view, size_t> index;  // views of `ids`
        // Moved, never copied: a copy's index would view the original's ids.
        Layouts() = default;
        Layouts(Layouts&&) = default;
        Layouts& operator=(Layouts&&) = default;
        Layouts(const Layouts&) = delete;
        Layouts& operator=(const Layouts&) = delete;
    };
    Layouts layoutAll(const CanvasContext& context) const;
    // The same into `layouts`, reusing its memory; its index is rebuilt only when the ids changed.
    void layoutAll(const CanvasContext& context, Layouts& layouts) const;
    std::optional<PinRef> hitPin(const Layouts& layouts, ImVec2 grid) const;
    std::optional<std::string> hitNode(const Layouts& layouts, ImVec2 grid) const;
    std::optional<LinkRef> hitLink(const CanvasContext& context, const Layouts& layouts, ImVec2 screen) const;
    // Every link's curve on screen: the input it ends in and its control points.
    struct LinkCurve {
        LinkRef to;
        ImVec2 p0, p1, p2, p3;
    };
    std::vector<LinkCurve> linkCurves(const CanvasContext& context, const Layouts& layouts) const;
    // The links a screen polyline crosses, each with the first point where it does.
    std::vector<std::pair<LinkRef, ImVec2>> linksCrossing(const CanvasContext& context, const Layouts& layouts,
                                                          const std::vector<ImVec2>& stroke) const;
    // Reroutes on the given links (screen points), selected afterwards.
    void insertReroutes(const CanvasContext& context, const std::vector<std::pair<LinkRef, ImVec2>>& links,
                        std::vector<CanvasEdit>& edits);
    void perform(Action action, const CanvasContext& context, const Layouts& layouts, ImVec2 at, std::vector<CanvasEdit>& edits);
    void drawContextMenu(const CanvasContext& context, const Layouts& layouts, std::vector<CanvasEdit>& edits);
    // Asks to view node `id`'s output `output` in the preview; -1: its first, or the next one if
    // it is viewed already.
    void requestView(const CanvasContext& context, const Layouts& layouts, const std::string& id, int output);
    // The topmost frame (the last drawn) under a grid point; "" if none.
    std::string frameAt(const CanvasContext& context, ImVec2 grid) const;
    // Ctrl+J: a frame around the selected nodes, which join it.
    graph::CommandPtr frameSelection(const CanvasContext& context, const Layouts& layouts);
    // After a drag: each moved node joins the frame under its centre, or leaves its frame.
    void updateFrameMembership(const CanvasContext& context, const Layouts& layouts, std::vector<CanvasEdit>& edits) const;
    std::optional<graph::ValueType> outputType(const CanvasContext& context, const std::string& node, int index) const;
    bool accepts(const CanvasContext& context, const PinRef& input) const;

    void handleMouse(const CanvasContext& context, const Layouts& layouts, std::vector<CanvasEdit>& edits);
    void handleKeys(const CanvasContext& context, const Layouts& layouts, std::vector<CanvasEdit>& edits);
    // With `joinsLastEdit`, its moves merge into the edit before them (made by grabbable()).
    void startGrab(const std::vector<std::string>& ids, bool joinsLastEdit = false);
    static graph::CommandPtr grabbable(graph::CommandPtr command, const std::vector<std::string>& ids);
    void finishLinkDrag(const CanvasContext& context, const Layouts& layouts, std::vector<CanvasEdit>& edits);
    void applyFrame(const Layouts& layouts, ImVec2 size);

    void drawGrid(ImDrawList* draw, ImVec2 size) const;
    void drawFrames(const CanvasContext& context, ImDrawList* draw) const;
    void drawLinks(const CanvasContext& context, const Layouts& layouts, ImDrawList* draw) const;
    // `solid`: the texture plain rectangles are drawn with, the last thumbnail's (kept from node to node).
    void drawNodeOverview(const CanvasContext& context, const Layouts& layouts, size_t index, ImDrawList* draw, AtlasImage& solid) const;
    // Below this zoom, nodes and links are drawn plainly (drawNodeOverview).
    static constexpr float kOverviewZoom = 0.35f;
    // Whether a screen rectangle meets the canvas's.
    bool onScreen(ImVec2 min, ImVec2 max) const {
        return max.x >= m_clipMin.x && min.x <= m_clipMax.x && max.y >= m_clipMin.y && min.y <= m_clipMax.y;
    }
    // False when the node is off screen, and nothing was drawn.
    bool drawNode(const CanvasContext& context, const Layouts& layouts, size_t index, ImDrawList* draw, AtlasImage& solid) const;
    void drawDragFeedback(const CanvasContext& context, const Layouts& layouts, ImDrawList* draw) const;

    CanvasView m_view;
    // Laid out again every frame, into the same memory: at 10,000 nodes allocating every node's
    // pin rows and index entry anew was most of the canvas's CPU.
    Layouts m_layouts;
    // The canvas's screen rectangle this frame: what lies outside it is not drawn.
    ImVec2 m_clipMin, m_clipMax;
    std::unordered_set<std::string> m_drawn;  // the nodes on screen in the last frame
    Interaction m_interaction = Interaction::Idle;
    Frame m_frameRequest = Frame::All;
    GroupAction m_groupAction = GroupAction::None;
    std::optional<ViewRequest> m_viewRequest;
    std::array<double, 2> m_grabbed{0.0, 0.0};  // how far the grab has moved its nodes
    bool m_grabJoinsLastEdit = false;           // the grab places what the last edit added
    std::set<std::string> m_selection;
    std::optional<LinkRef> m_selectedLink;
    std::string m_selectedFrame;
    std::set<std::string> m_hiddenThumbnails;
    std::set<std::string> m_collapsed;  // H: drawn as their header only (the editor's, not the file's)

    // DraggingNodes: the nodes moved (sorted, so merged moves match) and whether it moved yet.
    std::vector<std::string> m_dragIds;
    bool m_dragMoved = false;
    std::string m_pressedNode;  // a click without a drag selects only this node
    // DraggingLink: from this output; m_detached is the input it was pulled off, if any.
    PinRef m_linkFrom;
    std::optional<LinkRef> m_detached;
    // BoxSelect: start corner in grid units.
    ImVec2 m_boxStart;
    // Cutting, Rerouting: the stroke so far, on screen.
    std::vector<ImVec2> m_stroke;
    // The context menu: what was under the mouse when it opened (a node, a link or neither), and where.
    struct MenuTarget {
        std::string node;
        std::optional<LinkRef> link;
        ImVec2 grid, screen;
    } m_menu;
    bool m_openMenu = false;   // open it in this frame's draw
    bool m_grabPlaced = false; // the search's node is grabbed once placed (Shift+A, not a dropped link)
    bool m_menuShown = false;  // it was drawn in the last frame

    NodeSearch m_search;
};

}  // namespace editor
