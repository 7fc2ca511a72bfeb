// Node canvas: layout, hit testing (pins, then nodes from the top, then links, then frames), the interaction
// state machine, shortcuts, and drawing.
#include "editor/canvas.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <map>

#define GLFW_INCLUDE_NONE  // GL comes from libepoxy
#include <GLFW/glfw3.h>

#include "editor/canvas_style.h"
#include "editor/clipboard.h"
#include "editor/draw_callbacks.h"
#include "editor/probe.h"
#include "graph/dissolve.h"
#include "graph/reroute.h"

namespace editor {

// [SECTION] Layout and hit testing

namespace {

// Whether a node of this kind has a thumbnail: it has outputs of its own (a group_input's are the
// instance's inputs, pictured where they come from).
bool hasPicture(const graph::NodeDefinition* def) {
    return def && !def->outputs.empty() && def->groupRole != graph::NodeDefinition::GroupRole::Input;
}

ImVec2 add(ImVec2 a, ImVec2 b) { return ImVec2(a.x + b.x, a.y + b.y); }
float distanceSq(ImVec2 a, ImVec2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

// The control points of a link: horizontal tangents, longer for longer links.
void linkCurve(ImVec2 from, ImVec2 to, float zoom, ImVec2* c1, ImVec2* c2) {
    const float reach = std::max(40.0f * zoom, std::fabs(to.x - from.x) * 0.5f);
    *c1 = ImVec2(from.x + reach, from.y);
    *c2 = ImVec2(to.x - reach, to.y);
}

ImVec2 bezier(ImVec2 p0, ImVec2 p1, ImVec2 p2, ImVec2 p3, float t) {
    const float u = 1.0f - t;
    const float a = u * u * u, b = 3 * u * u * t, c = 3 * u * t * t, d = t * t * t;
    return ImVec2(a * p0.x + b * p1.x + c * p2.x + d * p3.x, a * p0.y + b * p1.y + c * p2.y + d * p3.y);
}

ImU32 withAlpha(ImU32 colour, int alpha) { return (colour & ~IM_COL32_A_MASK) | (static_cast<ImU32>(alpha) << IM_COL32_A_SHIFT); }

std::string valueText(const graph::Value& v) {
    char buf[64];
    if (v.size == 1) std::snprintf(buf, sizeof buf, "%.3g", v.v[0]);
    else std::snprintf(buf, sizeof buf, "(%d values)", v.size);
    return buf;
}

// ImGui's KeysDown is indexed by GLFW key codes (the backend's KeyMap says so).
bool letterPressed(int glfwKey) { return ImGui::IsKeyPressed(glfwKey, false); }
bool keyPressed(ImGuiKey key) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), false); }

}  // namespace

void CanvasView::zoomAbout(ImVec2 screen, float newZoom) {
    const ImVec2 grid = screenToGrid(screen);
    zoom = newZoom;
    pan = ImVec2(screen.x - origin.x - grid.x * zoom, screen.y - origin.y - grid.y * zoom);
}

Canvas::Layouts Canvas::layoutAll(const CanvasContext& context) const {
    Layouts layouts;
    layoutAll(context, layouts);
    return layouts;
}

void Canvas::layoutAll(const CanvasContext& context, Layouts& layouts) const {
    const std::vector<graph::Node>& nodes = context.graph.nodes;
    bool sameIds = layouts.ids.size() == nodes.size();
    for (size_t i = 0; sameIds && i < nodes.size(); ++i) sameIds = layouts.ids[i] == nodes[i].id;
    if (!sameIds) {
        layouts.ids.clear();
        for (const graph::Node& node : nodes) layouts.ids.push_back(node.id);
        layouts.index.clear();
        layouts.index.reserve(nodes.size());
        for (size_t i = 0; i < nodes.size(); ++i) layouts.index[layouts.ids[i]] = i;
    }
    layouts.nodes.resize(nodes.size());
    layouts.defs.resize(nodes.size());
    for (size_t i = 0; i < nodes.size(); ++i) {
        const graph::NodeDefinition* def = context.registry.resolve(nodes[i]);
        const bool thumbnail = context.thumbnails && hasPicture(def) && thumbnailShown(nodes[i].id);
        layoutNode(nodes[i], def, thumbnail, layouts.nodes[i], !m_collapsed.empty() && m_collapsed.count(nodes[i].id) > 0);
        layouts.defs[i] = def;
    }
}

std::optional<Canvas::PinRef> Canvas::hitPin(const Layouts& layouts, ImVec2 grid) const {
    // Generous radius in screen pixels so small zooms stay clickable.
    const float radius = std::max(kPinRadius * 1.8f, 8.0f / m_view.zoom);
    for (size_t i = layouts.nodes.size(); i-- > 0;) {
        const NodeLayout& layout = layouts.nodes[i];
        const std::string& id = layouts.ids[i];
        for (const PinLayout& pin : layout.outputs)
            if (distanceSq(pin.pos, grid) <= radius * radius) return PinRef{id, pin.index, true};
        for (const PinLayout& pin : layout.inputs)
            if (distanceSq(pin.pos, grid) <= radius * radius) return PinRef{id, pin.index, false};
    }
    return std::nullopt;
}

std::optional<std::string> Canvas::hitNode(const Layouts& layouts, ImVec2 grid) const {
    for (size_t i = layouts.nodes.size(); i-- > 0;)
        if (contains(layouts.nodes[i].min, layouts.nodes[i].max, grid)) return layouts.ids[i];
    return std::nullopt;
}

std::vector<Canvas::LinkCurve> Canvas::linkCurves(const CanvasContext& context, const Layouts& layouts) const {
    std::vector<LinkCurve> curves;
    for (size_t i = 0; i < context.graph.nodes.size(); ++i) {
        const graph::Node& node = context.graph.nodes[i];
        for (const PinLayout& pin : layouts.nodes[i].inputs) {
            const graph::InputValue* value = node.input(pin.name);
            const graph::Link* link = value ? graph::asLink(*value) : nullptr;
            const auto source = link ? layouts.index.find(link->node) : layouts.index.end();
            if (source == layouts.index.end()) continue;
            const size_t from = source->second;
            const graph::NodeDefinition* def = layouts.defs[from];
            const int out = def ? def->outputIndex(link->output) : -1;
            if (out < 0) continue;
            LinkCurve curve{LinkRef{node.id, pin.name}, {}, {}, {}, {}};
            curve.p0 = m_view.gridToScreen(layouts.nodes[from].outputs[static_cast<size_t>(out)].pos);
            curve.p3 = m_view.gridToScreen(pin.pos);
            linkCurve(curve.p0, curve.p3, m_view.zoom, &curve.p1, &curve.p2);
            curves.push_back(std::move(curve));
        }
    }
    return curves;
}

std::optional<Canvas::LinkRef> Canvas::hitLink(const CanvasContext& context, const Layouts& layouts, ImVec2 screen) const {
    constexpr float kReach = 6.0f;  // pixels from the curve
    for (const LinkCurve& c : linkCurves(context, layouts))
        for (int s = 0; s <= 32; ++s)
            if (distanceSq(bezier(c.p0, c.p1, c.p2, c.p3, s / 32.0f), screen) < kReach * kReach) return c.to;
    return std::nullopt;
}

namespace {

// Where segments ab and cd cross, if they do.
std::optional<ImVec2> segmentsCross(ImVec2 a, ImVec2 b, ImVec2 c, ImVec2 d) {
    const ImVec2 r(b.x - a.x, b.y - a.y), q(d.x - c.x, d.y - c.y);
    const float denominator = r.x * q.y - r.y * q.x;
    if (std::fabs(denominator) < 1e-6f) return std::nullopt;  // parallel
    const ImVec2 ac(c.x - a.x, c.y - a.y);
    const float t = (ac.x * q.y - ac.y * q.x) / denominator, u = (ac.x * r.y - ac.y * r.x) / denominator;
    if (t < 0.0f || t > 1.0f || u < 0.0f || u > 1.0f) return std::nullopt;
    return ImVec2(a.x + t * r.x, a.y + t * r.y);
}

}  // namespace

std::vector<std::pair<Canvas::LinkRef, ImVec2>> Canvas::linksCrossing(const CanvasContext& context, const Layouts& layouts,
                                                                      const std::vector<ImVec2>& stroke) const {
    std::vector<std::pair<LinkRef, ImVec2>> crossed;
    if (stroke.size() < 2) return crossed;
    for (const LinkCurve& c : linkCurves(context, layouts)) {
        // The curve as 32 segments, as it is hit-tested; the first crossing along the stroke counts.
        std::optional<ImVec2> first;
        for (size_t k = 0; k + 1 < stroke.size() && !first; ++k) {
            ImVec2 previous = c.p0;
            for (int s = 1; s <= 32 && !first; ++s) {
                const ImVec2 next = bezier(c.p0, c.p1, c.p2, c.p3, s / 32.0f);
                first = segmentsCross(stroke[k], stroke[k + 1], previous, next);
                previous = next;
            }
        }
        if (first) crossed.emplace_back(c.to, *first);
    }
    return crossed;
}

void Canvas::insertReroutes(const CanvasContext& context, const std::vector<std::pair<LinkRef, ImVec2>>& links,
                            std::vector<CanvasEdit>& edits) {
    std::vector<graph::RerouteCrossing> crossings;
    for (const auto& [link, screen] : links) {
        // The reroute centred on the point: the link runs on through its pins.
        const ImVec2 grid = m_view.screenToGrid(screen);
        crossings.push_back({link.node, link.input, {grid.x - kRerouteWidth * 0.5, grid.y - kRerouteHeight * 0.5}});
    }
    std::vector<std::string> ids;
    if (graph::CommandPtr command = graph::insertReroutes(context.graph, crossings, &ids)) {
        edits.push_back({std::move(command), false});
        m_selection = std::set<std::string>(ids.begin(), ids.end());
        m_selectedLink.reset();
    }
}

std::optional<graph::ValueType> Canvas::outputType(const CanvasContext& context, const std::string& node, int index) const {
    if (const std::optional<graph::NodeTyping> typing = context.typing.find(node); typing && index < static_cast<int>(typing->outputs.size()))
        return typing->outputs[static_cast<size_t>(index)];
    return std::nullopt;
}

bool Canvas::accepts(const CanvasContext& context, const PinRef& input) const {
    if (input.node == m_linkFrom.node) return false;
    const graph::Node* node = context.graph.find(input.node);
    const graph::NodeDefinition* def = node ? context.registry.resolve(*node) : nullptr;
    const std::optional<graph::ValueType> from = outputType(context, m_linkFrom.node, m_linkFrom.index);
    if (!def || !from) return false;
    const graph::PortType& port = def->inputs[static_cast<size_t>(input.index)].type;
    if (port.kind == graph::PortType::Kind::Generic) return true;  // follows whatever comes in
    return graph::canCoerce(*from, graph::resolveSettingType(*node, *def, port));
}

std::optional<ImVec2> Canvas::pinScreenPos(const CanvasContext& context, const std::string& node, const std::string& pin,
                                           bool output) const {
    const Layouts layouts = layoutAll(context);
    auto found = layouts.index.find(node);
    if (found == layouts.index.end()) return std::nullopt;
    for (const PinLayout& p : output ? layouts.nodes[found->second].outputs : layouts.nodes[found->second].inputs)
        if (p.name == pin) return m_view.gridToScreen(p.pos);
    return std::nullopt;
}

std::array<double, 2> Canvas::freeSpot(const CanvasContext& context, ImVec2 near, ImVec2 size) const {
    const Layouts layouts = layoutAll(context);
    const ImVec2 viewMin = m_view.screenToGrid(m_clipMin), viewMax = m_view.screenToGrid(m_clipMax);
    constexpr float kGap = 20.0f;  // kept clear around the new node
    const auto clear = [&](ImVec2 p) {
        const ImVec2 lo(p.x - kGap, p.y - kGap), hi(p.x + size.x + kGap, p.y + size.y + kGap);
        for (const NodeLayout& l : layouts.nodes)
            if (l.max.x > lo.x && l.min.x < hi.x && l.max.y > lo.y && l.min.y < hi.y) return false;
        return true;
    };
    const auto inView = [&](ImVec2 p) {
        return viewMax.x <= viewMin.x || (p.x >= viewMin.x && p.y >= viewMin.y && p.x + size.x <= viewMax.x && p.y + size.y <= viewMax.y);
    };
    // Rings of candidates around `near`, nearest first; the first clear one in view.
    const float step = 40.0f;
    for (int ring = 0; ring <= 24; ++ring)
        for (int dy = -ring; dy <= ring; ++dy)
            for (int dx = -ring; dx <= ring; ++dx) {
                if (std::max(std::abs(dx), std::abs(dy)) != ring) continue;
                const ImVec2 p(near.x + static_cast<float>(dx) * step, near.y + static_cast<float>(dy) * step);
                if (inView(p) && clear(p)) return {p.x, p.y};
            }
    return {near.x, near.y};  // the view is full: where it was asked
}

std::optional<ImVec2> Canvas::headerScreenPos(const CanvasContext& context, const std::string& node) const {
    const Layouts layouts = layoutAll(context);
    auto found = layouts.index.find(node);
    if (found == layouts.index.end()) return std::nullopt;
    const NodeLayout& layout = layouts.nodes[found->second];
    // A reroute has no header: its middle.
    if (layout.max.y - layout.min.y <= kRerouteHeight) return m_view.gridToScreen(ImVec2((layout.min.x + layout.max.x) * 0.5f, (layout.min.y + layout.max.y) * 0.5f));
    return m_view.gridToScreen(ImVec2(layout.min.x + 40.0f, layout.min.y + kHeaderHeight * 0.5f));
}

std::optional<std::pair<ImVec2, ImVec2>> Canvas::nodeScreenRect(const CanvasContext& context, const std::string& node) const {
    const Layouts layouts = layoutAll(context);
    auto found = layouts.index.find(node);
    if (found == layouts.index.end()) return std::nullopt;
    const NodeLayout& layout = layouts.nodes[found->second];
    return std::make_pair(m_view.gridToScreen(layout.min), m_view.gridToScreen(layout.max));
}

void Canvas::select(const std::string& id) {
    m_selection = {id};
    m_selectedLink.reset();
    m_frameRequest = Frame::Selection;
}

// [SECTION] Interaction

std::vector<CanvasEdit> Canvas::draw(const CanvasContext& context, ImVec2 size) {
    std::vector<CanvasEdit> edits;
    m_view.origin = ImGui::GetCursorScreenPos();
    // Selection may name nodes an undo removed.
    for (auto it = m_selection.begin(); it != m_selection.end();)
        it = context.graph.find(*it) ? std::next(it) : m_selection.erase(it);

    ImGui::InvisibleButton("canvas", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle |
                                               ImGuiButtonFlags_MouseButtonRight);
    probe::recordItem("canvas");
    // A palette entry dragged here: the node goes where it is dropped, its header under the mouse.
    if (ImGui::BeginDragDropTarget()) {
        if (const ImGuiPayload* payload = ImGui::AcceptDragDropPayload(kNodeTypePayload)) {
            const std::string type(static_cast<const char*>(payload->Data), static_cast<size_t>(payload->DataSize));
            const ImVec2 at = m_view.screenToGrid(ImGui::GetIO().MousePos);
            std::string id;
            if (const graph::NodeDefinition* def = context.registry.find(type)) {
                edits.push_back({placeNode(context.graph, *def, {at.x - kNodeWidth * 0.5, at.y - kHeaderHeight * 0.5}, std::nullopt, &id), false});
                m_selection = {id};
            }
        }
        ImGui::EndDragDropTarget();
    }
    layoutAll(context, m_layouts);
    const Layouts& layouts = m_layouts;
    applyFrame(layouts, size);

    handleMouse(context, layouts, edits);
    // Keys act on the canvas it is focused or under the mouse (Blender's rule: the hovered editor).
    const bool active = ImGui::IsWindowFocused() || ImGui::IsWindowHovered();
    if (active && !ImGui::GetIO().WantTextInput && !m_search.isOpen()) handleKeys(context, layouts, edits);
    drawContextMenu(context, layouts, edits);

    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->PushClipRect(m_view.origin, add(m_view.origin, size), true);
    m_clipMin = m_view.origin;
    m_clipMax = add(m_view.origin, size);
    drawGrid(draw, size);
    drawFrames(context, draw);
    drawLinks(context, layouts, draw);
    m_drawn.clear();
    AtlasImage solid;
    // An overview's nodes are opaque rectangles and thumbnails drawn smaller than they are.
    const bool overview = m_view.zoom < kOverviewZoom;
    if (overview) beginOpaqueNearest(draw);
    for (size_t i = 0; i < context.graph.nodes.size(); ++i)
        if (drawNode(context, layouts, i, draw, solid)) m_drawn.insert(context.graph.nodes[i].id);
    if (overview) endOpaqueNearest(draw);
    drawDragFeedback(context, layouts, draw);
    draw->PopClipRect();

    std::string placed;
    if (graph::CommandPtr command = m_search.draw(context.graph, context.registry, &placed)) {
        const bool grab = m_grabPlaced && m_interaction == Interaction::Idle;
        edits.push_back({grab ? grabbable(std::move(command), {placed}) : std::move(command), false});
        m_selection = {placed};
        if (grab) startGrab({placed}, true);
    }
    return edits;
}

void Canvas::handleMouse(const CanvasContext& context, const Layouts& layouts, std::vector<CanvasEdit>& edits) {
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 mouse = io.MousePos;
    const ImVec2 grid = m_view.screenToGrid(mouse);
    const bool hovered = ImGui::IsItemHovered();

    if (hovered && io.MouseWheel != 0.0f)
        m_view.zoomAbout(mouse, std::clamp(m_view.zoom * std::pow(1.15f, io.MouseWheel), 0.2f, 3.0f));

    switch (m_interaction) {
    case Interaction::Idle: {
        if (!hovered) break;
        if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle) || (io.KeyAlt && ImGui::IsMouseClicked(ImGuiMouseButton_Left))) {
            m_interaction = Interaction::Panning;
            break;
        }
        if (ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
            m_stroke = {mouse};
            m_interaction = io.KeyCtrl ? Interaction::Cutting : io.KeyShift ? Interaction::Rerouting : Interaction::RightPress;
            break;
        }
        if (!ImGui::IsMouseClicked(ImGuiMouseButton_Left)) break;
        if (io.KeyCtrl && io.KeyShift) {  // show a node's output in the preview, as Node Wrangler does
            const std::optional<PinRef> pin = hitPin(layouts, grid);
            if (const std::optional<std::string> id = pin ? pin->node : hitNode(layouts, grid))
                requestView(context, layouts, *id, pin && pin->output ? pin->index : -1);
            break;
        }
        if (std::optional<PinRef> pin = hitPin(layouts, grid)) {
            if (pin->output) {
                m_linkFrom = *pin;
                m_detached.reset();
                m_interaction = Interaction::DraggingLink;
                break;
            }
            const graph::Node* node = context.graph.find(pin->node);
            const std::string& name = layouts.defs[layouts.index.at(pin->node)]->inputs[static_cast<size_t>(pin->index)].name;
            const graph::InputValue* value = node->input(name);
            const graph::Link* link = value ? graph::asLink(*value) : nullptr;
            const graph::Node* source = link ? context.graph.find(link->node) : nullptr;
            const graph::NodeDefinition* sourceDef = source ? context.registry.resolve(*source) : nullptr;
            if (sourceDef && sourceDef->outputIndex(link->output) >= 0) {
                // Pull the link off this input; where it is dropped decides what happens to it.
                m_linkFrom = PinRef{link->node, sourceDef->outputIndex(link->output), true};
                m_detached = LinkRef{pin->node, name};
                m_interaction = Interaction::DraggingLink;
            }
            break;
        }
        if (std::optional<std::string> id = hitNode(layouts, grid)) {
            const NodeLayout& layout = layouts.nodes[layouts.index.at(*id)];
            if (contains(layout.toggleMin, layout.toggleMax, grid)) {
                if (!m_hiddenThumbnails.erase(*id)) m_hiddenThumbnails.insert(*id);
                break;
            }
            m_selectedLink.reset();
            m_selectedFrame.clear();
            if (io.KeyCtrl) {
                if (!m_selection.erase(*id)) m_selection.insert(*id);
            } else if (io.KeyShift) {
                m_selection.insert(*id);
            } else if (!m_selection.count(*id)) {
                m_selection = {*id};
            }
            m_pressedNode = io.KeyCtrl || io.KeyShift ? std::string() : *id;
            m_dragIds.assign(m_selection.begin(), m_selection.end());
            m_dragMoved = false;
            m_interaction = m_selection.count(*id) ? Interaction::DraggingNodes : Interaction::Idle;
            break;
        }
        m_selectedFrame.clear();
        if (std::optional<LinkRef> link = hitLink(context, layouts, mouse)) {
            m_selection.clear();
            if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {  // a reroute where it was clicked
                insertReroutes(context, {{*link, mouse}}, edits);
                break;
            }
            m_selectedLink = link;
            break;
        }
        if (std::string frame = frameAt(context, grid); !frame.empty()) {
            m_selectedFrame = frame;
            m_selection.clear();
            m_selectedLink.reset();
            m_dragMoved = false;
            m_interaction = Interaction::DraggingFrame;
            break;
        }
        m_boxStart = grid;
        m_interaction = Interaction::BoxSelect;
        break;
    }
    case Interaction::Panning:
        m_view.pan = add(m_view.pan, io.MouseDelta);
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Middle) && !ImGui::IsMouseDown(ImGuiMouseButton_Left))
            m_interaction = Interaction::Idle;
        break;
    case Interaction::DraggingNodes:
        if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
            const std::array<double, 2> delta{io.MouseDelta.x / m_view.zoom, io.MouseDelta.y / m_view.zoom};
            edits.push_back({graph::moveNodes(m_dragIds, delta), m_dragMoved});
            m_dragMoved = true;
        }
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            if (!m_dragMoved && !m_pressedNode.empty()) m_selection = {m_pressedNode};
            if (m_dragMoved) updateFrameMembership(context, layouts, edits);
            m_interaction = Interaction::Idle;
        }
        break;
    case Interaction::Grabbing:
        if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
            const std::array<double, 2> delta{io.MouseDelta.x / m_view.zoom, io.MouseDelta.y / m_view.zoom};
            edits.push_back({graph::moveNodes(m_dragIds, delta), m_dragMoved || m_grabJoinsLastEdit});
            m_dragMoved = true;
            m_grabbed = {m_grabbed[0] + delta[0], m_grabbed[1] + delta[1]};
        }
        if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) || keyPressed(ImGuiKey_Enter)) {
            if (m_dragMoved) updateFrameMembership(context, layouts, edits);
            m_interaction = Interaction::Idle;
        } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Right) || keyPressed(ImGuiKey_Escape)) {
            // Back where they were, in the same undo step as the moves.
            if (m_dragMoved) edits.push_back({graph::moveNodes(m_dragIds, {-m_grabbed[0], -m_grabbed[1]}), true});
            m_interaction = Interaction::Idle;
        }
        break;
    case Interaction::DraggingFrame:  // moves the frame and the nodes in it
        if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
            const std::array<double, 2> delta{io.MouseDelta.x / m_view.zoom, io.MouseDelta.y / m_view.zoom};
            edits.push_back({graph::moveFrame(m_selectedFrame, delta), m_dragMoved});
            m_dragMoved = true;
        }
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) m_interaction = Interaction::Idle;
        break;
    case Interaction::DraggingLink:
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            finishLinkDrag(context, layouts, edits);
            m_interaction = Interaction::Idle;
        }
        break;
    case Interaction::Cutting:
    case Interaction::Rerouting:
        if (distanceSq(mouse, m_stroke.back()) > 9.0f) m_stroke.push_back(mouse);
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
            m_stroke.push_back(mouse);
            const std::vector<std::pair<LinkRef, ImVec2>> crossed = linksCrossing(context, layouts, m_stroke);
            if (m_interaction == Interaction::Rerouting) {
                insertReroutes(context, crossed, edits);
            } else if (!crossed.empty()) {  // every link the knife crossed, one undo step
                std::vector<graph::CommandPtr> steps;
                for (const auto& [link, at] : crossed) steps.push_back(graph::disconnect(link.node, link.input));
                edits.push_back({graph::group(crossed.size() == 1 ? "cut link" : "cut links", std::move(steps)), false});
                m_selectedLink.reset();
            }
            m_stroke.clear();
            m_interaction = Interaction::Idle;
        }
        break;
    case Interaction::RightPress:
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
            m_interaction = Interaction::Idle;
            if (distanceSq(mouse, m_stroke.front()) > 25.0f) break;  // dragged away: no menu
            // What the menu acts on: the node under the mouse (selected, if it was not), else a link.
            m_menu = MenuTarget{};
            m_menu.grid = grid;
            m_menu.screen = mouse;
            if (std::optional<std::string> id = hitNode(layouts, grid)) {
                m_menu.node = *id;
                if (!m_selection.count(*id)) m_selection = {*id};
                m_selectedLink.reset();
            } else if (std::optional<LinkRef> link = hitLink(context, layouts, mouse)) {
                m_menu.link = link;
                m_selectedLink = link;
                m_selection.clear();
            }
            m_openMenu = true;
        }
        break;
    case Interaction::BoxSelect:
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            const ImVec2 lo(std::min(m_boxStart.x, grid.x), std::min(m_boxStart.y, grid.y));
            const ImVec2 hi(std::max(m_boxStart.x, grid.x), std::max(m_boxStart.y, grid.y));
            if (!io.KeyShift) m_selection.clear();
            m_selectedLink.reset();
            for (const auto& [id, index] : layouts.index) {
                const NodeLayout& layout = layouts.nodes[index];
                if (layout.max.x >= lo.x && layout.min.x <= hi.x && layout.max.y >= lo.y && layout.min.y <= hi.y)
                    m_selection.insert(std::string(id));
            }
            m_interaction = Interaction::Idle;
        }
        break;
    }
}

void Canvas::finishLinkDrag(const CanvasContext& context, const Layouts& layouts, std::vector<CanvasEdit>& edits) {
    const ImVec2 grid = m_view.screenToGrid(ImGui::GetIO().MousePos);
    const auto from = layouts.index.find(m_linkFrom.node);
    if (from == layouts.index.end()) return;  // the node went meanwhile (an undo, leaving a group)
    const graph::NodeDefinition* fromDef = layouts.defs[from->second];
    const std::string output = fromDef->outputs[static_cast<size_t>(m_linkFrom.index)].name;
    std::optional<PinRef> target = hitPin(layouts, grid);
    if (target && !target->output && accepts(context, *target)) {
        const std::string input = layouts.defs[layouts.index.at(target->node)]->inputs[static_cast<size_t>(target->index)].name;
        if (m_detached && m_detached->node == target->node && m_detached->input == input) return;  // put back
        std::vector<graph::CommandPtr> steps;
        if (m_detached) steps.push_back(graph::disconnect(m_detached->node, m_detached->input));
        steps.push_back(graph::connect(m_linkFrom.node, output, target->node, input));
        edits.push_back({graph::group("link", std::move(steps)), false});
        return;
    }
    if (m_detached) {
        edits.push_back({graph::disconnect(m_detached->node, m_detached->input), false});
        return;
    }
    if (!target && !hitNode(layouts, grid)) {
        // Dropped on empty canvas: offer the nodes that can take this link.
        if (std::optional<graph::ValueType> type = outputType(context, m_linkFrom.node, m_linkFrom.index)) {
            m_search.open(grid, PendingLink{m_linkFrom.node, output, *type});
            m_grabPlaced = false;  // it goes where the link was dropped
        }
    }
}

// `command` (it adds nodes `ids`) ending in a move of them that takes the grab's moves, so that
// adding and placing them is one undo step.
graph::CommandPtr Canvas::grabbable(graph::CommandPtr command, const std::vector<std::string>& ids) {
    std::vector<graph::CommandPtr> steps;
    const std::string label = command->label();
    steps.push_back(std::move(command));
    steps.push_back(graph::moveNodes(ids, {0.0, 0.0}));
    return graph::group(label, std::move(steps));
}

void Canvas::startGrab(const std::vector<std::string>& ids, bool joinsLastEdit) {
    m_dragIds = ids;
    m_dragMoved = false;
    m_grabJoinsLastEdit = joinsLastEdit;
    m_grabbed = {0.0, 0.0};
    m_interaction = Interaction::Grabbing;
}

void Canvas::handleKeys(const CanvasContext& context, const Layouts& layouts, std::vector<CanvasEdit>& edits) {
    const ImGuiIO& io = ImGui::GetIO();
    const ImVec2 at = m_view.screenToGrid(io.MousePos);
    const auto act = [&](Action action) { perform(action, context, layouts, at, edits); };
    if (keyPressed(ImGuiKey_Delete) || (letterPressed(GLFW_KEY_X) && !io.KeyCtrl)) act(Action::Delete);
    if (io.KeyCtrl && letterPressed(GLFW_KEY_X)) act(Action::Dissolve);
    if (io.KeyCtrl && !io.KeyAlt && letterPressed(GLFW_KEY_G)) act(Action::Group);
    if (io.KeyAlt && !io.KeyCtrl && letterPressed(GLFW_KEY_G)) act(Action::Ungroup);
    if (io.KeyAlt && io.KeyCtrl && letterPressed(GLFW_KEY_G)) act(Action::EditInterface);
    if (io.KeyCtrl && letterPressed(GLFW_KEY_J)) act(Action::FrameNodes);
    if (io.KeyCtrl && letterPressed(GLFW_KEY_C)) act(Action::Copy);
    if (letterPressed(GLFW_KEY_G) && !io.KeyCtrl && !io.KeyAlt) act(Action::Grab);
    if (io.KeyShift && !io.KeyCtrl && letterPressed(GLFW_KEY_D)) act(Action::DuplicateAndGrab);
    else if (io.KeyCtrl && letterPressed(GLFW_KEY_D)) act(Action::Duplicate);
    if (io.KeyCtrl && letterPressed(GLFW_KEY_V)) act(Action::Paste);
    if (letterPressed(GLFW_KEY_M) && !io.KeyCtrl) act(Action::Mute);
    if (letterPressed(GLFW_KEY_H) && !io.KeyCtrl && !io.KeyAlt) act(Action::Collapse);
    if (letterPressed(GLFW_KEY_F) && !io.KeyCtrl) act(Action::ViewSelected);
    if (keyPressed(ImGuiKey_Home)) act(Action::ViewAll);
    // Tab, as in Blender: into the selected group instance, or out of the group shown; else the
    // node search (Shift+A too).
    const bool tab = keyPressed(ImGuiKey_Tab);
    const graph::Node* single = m_selection.size() == 1 ? context.graph.find(*m_selection.begin()) : nullptr;
    const graph::NodeDefinition* singleDef = single ? context.registry.resolve(*single) : nullptr;
    if (tab && singleDef && singleDef->groupRole == graph::NodeDefinition::GroupRole::Instance) act(Action::EnterGroup);
    else if (tab && context.inGroup) act(Action::LeaveGroup);
    else if (ImGui::IsItemHovered() && ((io.KeyShift && letterPressed(GLFW_KEY_A)) || tab)) act(Action::AddNode);
}

void Canvas::perform(Action action, const CanvasContext& context, const Layouts& layouts, ImVec2 at, std::vector<CanvasEdit>& edits) {
    std::vector<std::string> selected(m_selection.begin(), m_selection.end());
    switch (action) {
    case Action::Delete:
        if (!selected.empty()) {
            edits.push_back({graph::removeNodes(selected), false});
            m_selection.clear();
        } else if (m_selectedLink) {
            edits.push_back({graph::disconnect(m_selectedLink->node, m_selectedLink->input), false});
            m_selectedLink.reset();
        } else if (!m_selectedFrame.empty() && context.graph.findFrame(m_selectedFrame)) {
            edits.push_back({graph::removeFrame(m_selectedFrame), false});  // its nodes stay
            m_selectedFrame.clear();
        }
        break;
    case Action::Dissolve: {  // delete and reconnect through (the output node stays)
        std::vector<std::string> dissolved;
        for (const std::string& id : selected) {
            const int i = context.typing.indexOf(id);
            const graph::NodeDefinition* def = i >= 0 ? context.typing.definitions[static_cast<size_t>(i)] : nullptr;
            if (!def || !def->isOutput) dissolved.push_back(id);
        }
        if (graph::CommandPtr command = graph::dissolveNodes(context.graph, context.typing, dissolved, nullptr)) {
            edits.push_back({std::move(command), false});
            m_selection.clear();
        }
        break;
    }
    case Action::Group: m_groupAction = GroupAction::Group; break;
    case Action::Ungroup: m_groupAction = GroupAction::Ungroup; break;
    case Action::EnterGroup: m_groupAction = GroupAction::Enter; break;
    case Action::LeaveGroup: m_groupAction = GroupAction::Leave; break;
    case Action::EditInterface: m_groupAction = GroupAction::EditInterface; break;
    case Action::FrameNodes:
        if (!selected.empty() && !context.inGroup)
            if (graph::CommandPtr command = frameSelection(context, layouts)) edits.push_back({std::move(command), false});
        break;
    case Action::Copy:
        if (!selected.empty()) ImGui::SetClipboardText(copyNodes(context.graph, selected).c_str());
        break;
    case Action::Grab:
        if (!selected.empty() && m_interaction == Interaction::Idle) startGrab(selected);
        break;
    case Action::Duplicate:
    case Action::DuplicateAndGrab:
    case Action::Paste: {
        const bool grab = action == Action::DuplicateAndGrab;
        std::array<double, 2> where{at.x, at.y};
        std::string text;
        if (action != Action::Paste) {
            if (selected.empty()) break;
            text = copyNodes(context.graph, selected);
            where = context.graph.find(selected.front())->pos;
            for (const std::string& id : selected)
                where = {std::min(where[0], context.graph.find(id)->pos[0]), std::min(where[1], context.graph.find(id)->pos[1])};
            // Beside the originals; on top of them for a grab, which places them.
            if (!grab) where = {where[0] + 40.0, where[1] + 40.0};
        } else if (const char* clip = ImGui::GetClipboardText()) {
            text = clip;
        }
        std::vector<std::string> ids;
        if (graph::CommandPtr command = pasteNodes(context.graph, text, where, &ids)) {
            const bool grabbed = grab && m_interaction == Interaction::Idle;
            edits.push_back({grabbed ? grabbable(std::move(command), ids) : std::move(command), false});
            m_selection = std::set<std::string>(ids.begin(), ids.end());
            if (grabbed) startGrab(ids, true);
        }
        break;
    }
    case Action::Mute:
        if (!selected.empty()) {
            // Blender's M: mutes the selection, or unmutes it when all of it is muted already.
            const bool allMuted = std::all_of(selected.begin(), selected.end(), [&](const std::string& id) {
                const graph::Node* n = context.graph.find(id);
                return n && n->mute;
            });
            edits.push_back({graph::setMute(selected, !allMuted), false});
        }
        break;
    case Action::ViewSelected: m_frameRequest = m_selection.empty() ? Frame::All : Frame::Selection; break;
    case Action::ViewAll: m_frameRequest = Frame::All; break;
    case Action::AddNode:  // as in Blender, the placed node is grabbed
        m_search.open(at);
        m_grabPlaced = true;
        break;
    case Action::Collapse:
        if (!selected.empty()) {
            // Blender's H: collapses the selection, or expands it when all of it is collapsed.
            const bool all = std::all_of(selected.begin(), selected.end(), [&](const std::string& id) { return m_collapsed.count(id) > 0; });
            for (const std::string& id : selected)
                if (all) m_collapsed.erase(id);
                else m_collapsed.insert(id);
        }
        break;
    case Action::ToggleThumbnail:
        for (const std::string& id : selected)
            if (!m_hiddenThumbnails.erase(id)) m_hiddenThumbnails.insert(id);
        break;
    case Action::InsertReroute:
        if (m_menu.link) insertReroutes(context, {{*m_menu.link, m_menu.screen}}, edits);
        break;
    case Action::ViewOutput:
        if (layouts.index.count(m_menu.node)) requestView(context, layouts, m_menu.node, -1);
        break;
    }
}

void Canvas::requestView(const CanvasContext& context, const Layouts& layouts, const std::string& id, int output) {
    const graph::NodeDefinition* def = layouts.defs[layouts.index.at(id)];
    if (!def) return;
    if (def->outputs.empty()) {  // the output node: the material again
        m_viewRequest = ViewRequest{};
        return;
    }
    if (output < 0) {
        output = 0;
        if (context.viewed && context.viewed->node == id)  // cycles through its outputs
            output = (def->outputIndex(context.viewed->output) + 1) % static_cast<int>(def->outputs.size());
    }
    m_viewRequest = ViewRequest{graph::Link{id, def->outputs[static_cast<size_t>(output)].name}};
}

void Canvas::drawContextMenu(const CanvasContext& context, const Layouts& layouts, std::vector<CanvasEdit>& edits) {
    if (m_openMenu) {
        ImGui::OpenPopup("canvas menu");
        m_openMenu = false;
    }
    m_menuShown = ImGui::BeginPopup("canvas menu");
    if (!m_menuShown) return;
    probe::record("canvas/menu", ImGui::GetWindowPos(), add(ImGui::GetWindowPos(), ImGui::GetWindowSize()));
    std::optional<Action> chosen;
    const auto item = [&](const char* label, const char* shortcut, Action action, bool enabled = true) {
        if (ImGui::MenuItem(label, shortcut, false, enabled)) chosen = action;
        probe::recordItem(std::string("canvas/menu/") + label);
    };
    const auto hint = [&](const char* label, const char* how) { ImGui::MenuItem(label, how, false, false); };
    const graph::Node* node = context.graph.find(m_menu.node);
    if (node) {
        const graph::NodeDefinition* def = context.registry.resolve(*node);
        const bool instance = def && def->groupRole == graph::NodeDefinition::GroupRole::Instance;
        const bool muted = std::all_of(m_selection.begin(), m_selection.end(), [&](const std::string& id) {
            const graph::Node* n = context.graph.find(id);
            return n && n->mute;
        });
        ImGui::TextDisabled("%s", m_selection.size() > 1 ? (std::to_string(m_selection.size()) + " nodes").c_str() : node->id.c_str());
        ImGui::Separator();
        item("Grab", "G", Action::Grab);
        item("Duplicate", "Shift+D", Action::DuplicateAndGrab);
        item("Copy", "Ctrl+C", Action::Copy);
        item(muted ? "Unmute" : "Mute", "M", Action::Mute);
        item("Dissolve", "Ctrl+X", Action::Dissolve);
        item("Delete", "X", Action::Delete);
        ImGui::Separator();
        item("Group", "Ctrl+G", Action::Group);
        item("Ungroup", "Alt+G", Action::Ungroup, instance && m_selection.size() == 1);
        item("Enter group", "Tab", Action::EnterGroup, instance && m_selection.size() == 1);
        item("Edit group interface", "Ctrl+Alt+G", Action::EditInterface, instance && m_selection.size() == 1);
        item("Frame", "Ctrl+J", Action::FrameNodes, !context.inGroup);
        ImGui::Separator();
        item(m_collapsed.count(node->id) ? "Expand" : "Collapse", "H", Action::Collapse);
        item(thumbnailShown(node->id) ? "Hide thumbnail" : "Show thumbnail", "", Action::ToggleThumbnail);
        item("View selected", "F", Action::ViewSelected);
        const bool viewed = context.viewed && context.viewed->node == node->id;
        item(def && def->outputs.empty() ? "Show the material" : viewed && def->outputs.size() > 1 ? "Show its next output" : "Show in preview",
             "Ctrl+Shift+click", Action::ViewOutput, def != nullptr);
    } else if (m_menu.link) {
        ImGui::TextDisabled("link into %s.%s", m_menu.link->node.c_str(), m_menu.link->input.c_str());
        ImGui::Separator();
        item("Insert reroute", "double-click", Action::InsertReroute);
        item("Delete link", "X", Action::Delete);
        hint("Cut links", "Ctrl+right-drag");
    } else {
        item("Add node...", "Shift+A", Action::AddNode);
        item("Paste", "Ctrl+V", Action::Paste);
        item("View all", "Home", Action::ViewAll);
        if (context.inGroup) item("Leave group", "Tab", Action::LeaveGroup);
        if (context.inGroup) item("Edit group interface", "Ctrl+Alt+G", Action::EditInterface);
        ImGui::Separator();
        hint("Cut links", "Ctrl+right-drag");
        hint("Reroute links", "Shift+right-drag");
    }
    // Escape closes the menu, as it does every menu in the editor.
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    if (chosen) perform(*chosen, context, layouts, m_menu.grid, edits);
}

std::string Canvas::frameAt(const CanvasContext& context, ImVec2 grid) const {
    for (auto it = context.graph.frames.rbegin(); it != context.graph.frames.rend(); ++it) {
        const ImVec2 min(static_cast<float>(it->pos[0]), static_cast<float>(it->pos[1]));
        const ImVec2 max(min.x + static_cast<float>(it->size[0]), min.y + static_cast<float>(it->size[1]));
        if (contains(min, max, grid)) return it->id;
    }
    return "";
}

graph::CommandPtr Canvas::frameSelection(const CanvasContext& context, const Layouts& layouts) {
    ImVec2 lo(FLT_MAX, FLT_MAX), hi(-FLT_MAX, -FLT_MAX);
    std::vector<std::string> members;
    for (const std::string& id : m_selection) {
        auto at = layouts.index.find(id);
        if (at == layouts.index.end()) continue;
        const NodeLayout& layout = layouts.nodes[at->second];
        lo = ImVec2(std::min(lo.x, layout.min.x), std::min(lo.y, layout.min.y));
        hi = ImVec2(std::max(hi.x, layout.max.x), std::max(hi.y, layout.max.y));
        members.push_back(id);
    }
    if (members.empty()) return nullptr;
    graph::Frame frame;
    frame.id = "frame";
    for (int k = 2; context.graph.findFrame(frame.id); ++k) frame.id = "frame_" + std::to_string(k);
    frame.label = "Frame";
    // Room around the nodes, and above them for the label.
    frame.pos = {std::round(lo.x) - 20.0, std::round(lo.y) - 40.0};
    frame.size = {std::round(hi.x - lo.x) + 40.0, std::round(hi.y - lo.y) + 60.0};
    m_selectedFrame = frame.id;
    m_selection.clear();
    return graph::addFrame(std::move(frame), std::move(members));
}

void Canvas::updateFrameMembership(const CanvasContext& context, const Layouts& layouts, std::vector<CanvasEdit>& edits) const {
    std::map<std::string, std::vector<std::string>> joining;  // frame ("" for none) -> nodes
    for (const std::string& id : m_dragIds) {
        const graph::Node* node = context.graph.find(id);
        auto at = layouts.index.find(id);
        if (!node || at == layouts.index.end()) continue;
        const NodeLayout& layout = layouts.nodes[at->second];
        const std::string frame = frameAt(context, ImVec2((layout.min.x + layout.max.x) * 0.5f, (layout.min.y + layout.max.y) * 0.5f));
        if (frame != node->frame) joining[frame].push_back(id);
    }
    for (auto& [frame, ids] : joining) edits.push_back({graph::setNodeFrame(std::move(ids), frame), false});
}

void Canvas::applyFrame(const Layouts& layouts, ImVec2 size) {
    if (m_frameRequest == Frame::None || size.x <= 0.0f || size.y <= 0.0f) return;
    ImVec2 lo(1e30f, 1e30f), hi(-1e30f, -1e30f);
    for (const auto& [id, index] : layouts.index) {
        if (m_frameRequest == Frame::Selection && !m_selection.count(std::string(id))) continue;
        lo = ImVec2(std::min(lo.x, layouts.nodes[index].min.x), std::min(lo.y, layouts.nodes[index].min.y));
        hi = ImVec2(std::max(hi.x, layouts.nodes[index].max.x), std::max(hi.y, layouts.nodes[index].max.y));
    }
    m_frameRequest = Frame::None;
    if (lo.x > hi.x) return;
    constexpr float kMargin = 60.0f;
    m_view.zoom = std::clamp(std::min(size.x / (hi.x - lo.x + 2 * kMargin), size.y / (hi.y - lo.y + 2 * kMargin)), 0.2f, 1.0f);
    const ImVec2 centre((lo.x + hi.x) * 0.5f, (lo.y + hi.y) * 0.5f);
    m_view.pan = ImVec2(size.x * 0.5f - centre.x * m_view.zoom, size.y * 0.5f - centre.y * m_view.zoom);
}

// [SECTION] Drawing

void Canvas::drawGrid(ImDrawList* draw, ImVec2 size) const {
    const ImVec2 o = m_view.origin;
    addClearedRect(draw, o, add(o, size), IM_COL32(32, 32, 36, 255));
    // Zoomed out, every second line (and so on) goes, as in Blender: a line every few pixels is
    // noise, and at 1,000 nodes it was a third of the window's pixels drawn again.
    float step = 32.0f * m_view.zoom;
    if (step <= 0.0f) return;
    while (step < 16.0f) step *= 2.0f;
    const ImU32 line = IM_COL32(50, 50, 56, 255);
    for (float x = std::fmod(m_view.pan.x, step); x < size.x; x += step) draw->AddLine(ImVec2(o.x + x, o.y), ImVec2(o.x + x, o.y + size.y), line);
    for (float y = std::fmod(m_view.pan.y, step); y < size.y; y += step) draw->AddLine(ImVec2(o.x, o.y + y), ImVec2(o.x + size.x, o.y + y), line);
}

// Frames lie under the links and nodes: a tinted box with its label along the top.
void Canvas::drawFrames(const CanvasContext& context, ImDrawList* draw) const {
    const float z = m_view.zoom;
    const float fontSize = ImGui::GetFontSize() * std::clamp(z, 0.5f, 1.6f);
    for (const graph::Frame& frame : context.graph.frames) {
        const ImVec2 gridMin(static_cast<float>(frame.pos[0]), static_cast<float>(frame.pos[1]));
        const ImVec2 min = m_view.gridToScreen(gridMin);
        const ImVec2 max = m_view.gridToScreen(add(gridMin, ImVec2(static_cast<float>(frame.size[0]), static_cast<float>(frame.size[1]))));
        const ImVec4 colour(static_cast<float>(frame.color[0]), static_cast<float>(frame.color[1]), static_cast<float>(frame.color[2]), 1.0f);
        draw->AddRectFilled(min, max, withAlpha(ImGui::ColorConvertFloat4ToU32(colour), 90), 6.0f * z);
        const bool selected = frame.id == m_selectedFrame;
        draw->AddRect(min, max, selected ? IM_COL32(255, 170, 60, 255) : withAlpha(ImGui::ColorConvertFloat4ToU32(colour), 200),
                      6.0f * z, 0, selected ? 2.5f : 1.5f);
        draw->AddText(ImGui::GetFont(), fontSize, ImVec2(min.x + 8 * z, min.y + 6 * z), IM_COL32(235, 235, 235, 255),
                      frame.label.empty() ? frame.id.c_str() : frame.label.c_str());
        probe::record("canvas/frame/" + frame.id, min, max);
    }
}

void Canvas::drawLinks(const CanvasContext& context, const Layouts& layouts, ImDrawList* draw) const {
    for (size_t i = 0; i < context.graph.nodes.size(); ++i) {
        const graph::Node& node = context.graph.nodes[i];
        for (const PinLayout& pin : layouts.nodes[i].inputs) {
            const graph::InputValue* value = node.input(pin.name);
            const graph::Link* link = value ? graph::asLink(*value) : nullptr;
            const auto source = link ? layouts.index.find(link->node) : layouts.index.end();
            if (source == layouts.index.end()) continue;
            if (m_interaction == Interaction::DraggingLink && m_detached && m_detached->node == node.id && m_detached->input == pin.name) continue;
            const size_t from = source->second;
            const int out = layouts.defs[from] ? layouts.defs[from]->outputIndex(link->output) : -1;
            if (out < 0) continue;
            const ImVec2 p0 = m_view.gridToScreen(layouts.nodes[from].outputs[static_cast<size_t>(out)].pos);
            const ImVec2 p3 = m_view.gridToScreen(pin.pos);
            ImVec2 p1, p2;
            linkCurve(p0, p3, m_view.zoom, &p1, &p2);
            // The curve lies inside its control points' box: off screen, it is not drawn.
            const ImVec2 lo(std::min({p0.x, p1.x, p2.x, p3.x}) - 4, std::min({p0.y, p1.y, p2.y, p3.y}) - 4);
            const ImVec2 hi(std::max({p0.x, p1.x, p2.x, p3.x}) + 4, std::max({p0.y, p1.y, p2.y, p3.y}) + 4);
            if (!onScreen(lo, hi)) continue;
            const std::optional<graph::ValueType> type = outputType(context, link->node, out);
            const bool selected = m_selectedLink && m_selectedLink->node == node.id && m_selectedLink->input == pin.name;
            const ImU32 colour = selected ? IM_COL32(255, 160, 60, 255) : type ? typeColor(*type) : IM_COL32(200, 60, 60, 255);
            // An overview draws a link as a straight line: a curve's segments are most of its cost.
            if (m_view.zoom < kOverviewZoom) draw->AddLine(p0, p3, colour, selected ? 2.5f : 1.5f);
            else draw->AddBezierCubic(p0, p1, p2, p3, colour, (selected ? 4.0f : 2.5f) * std::max(0.6f, m_view.zoom));
        }
    }
}

bool Canvas::drawNode(const CanvasContext& context, const Layouts& layouts, size_t index, ImDrawList* draw, AtlasImage& solid) const {
    const graph::Node& node = context.graph.nodes[index];
    const NodeLayout& layout = layouts.nodes[index];
    const graph::NodeDefinition* def = layouts.defs[index];
    const std::optional<graph::NodeTyping> typing = context.typing.find(node.id);
    const float z = m_view.zoom;
    const ImVec2 min = m_view.gridToScreen(layout.min), max = m_view.gridToScreen(layout.max);
    const float rounding = 5.0f * z;
    const float fontSize = ImGui::GetFontSize() * std::clamp(z, 0.5f, 1.6f);
    ImFont* font = ImGui::GetFont();
    const bool selected = m_selection.count(node.id) > 0;
    // Off screen (with room for the shadow and the error badge): nothing to draw.
    if (!onScreen(add(min, ImVec2(-12, -12)), add(max, ImVec2(12, 12)))) return false;
    if (z < kOverviewZoom) {
        drawNodeOverview(context, layouts, index, draw, solid);
        return true;
    }
    if (def && def->type == graph::kRerouteType) {
        // A reroute: a small box in the colour of what it carries, its two pins, no text.
        const bool typed = typing && typing->outputs.size() > 0;
        const ImU32 colour = typed ? typeColor(typing->outputs[0]) : IM_COL32(200, 60, 60, 255);
        draw->AddRectFilled(min, max, IM_COL32(48, 48, 52, 255), rounding);
        draw->AddRect(min, max, selected ? IM_COL32(255, 170, 60, 255) : withAlpha(colour, 200), rounding, 0, selected ? 2.5f : 1.5f);
        for (const PinLayout& pin : layout.outputs) draw->AddCircleFilled(m_view.gridToScreen(pin.pos), kPinRadius * z, colour);
        for (const PinLayout& pin : layout.inputs) draw->AddCircleFilled(m_view.gridToScreen(pin.pos), kPinRadius * z, colour);
        return true;
    }
    // Zoomed out, the pins' labels are too small to read and most of a node's vertices; a
    // collapsed node has no rows for them.
    const bool pinLabels = z >= 0.45f && !layout.collapsed;

    draw->AddRectFilled(add(min, ImVec2(3, 4)), add(max, ImVec2(3, 4)), IM_COL32(0, 0, 0, 70), rounding);
    // A muted node, as in Blender: a red header on a dimmed body.
    draw->AddRectFilled(min, max, node.mute ? IM_COL32(40, 34, 36, 255) : IM_COL32(48, 48, 52, 255), rounding);  // opaque: links behind stay hidden
    const ImVec2 headerMax = m_view.gridToScreen(ImVec2(layout.max.x, layout.min.y + kHeaderHeight));
    const ImU32 header = node.mute ? IM_COL32(150, 40, 40, 255) : def ? categoryColor(def->category) : IM_COL32(160, 30, 30, 255);
    draw->AddRectFilled(min, headerMax, header, rounding, layout.collapsed ? ImDrawFlags_RoundCornersAll : ImDrawFlags_RoundCornersTop);
    if (node.mute) probe::record("canvas/muted/" + node.id, min, max);
    draw->PushClipRect(min, ImVec2(headerMax.x - 22.0f * z, headerMax.y), true);
    std::string title = node.id == node.type || node.type.empty() ? node.id : node.id + "  " + node.type;
    if (node.mute) title += "  (muted)";
    draw->AddText(font, fontSize, ImVec2(min.x + 8 * z, min.y + (kHeaderHeight * z - fontSize) * 0.5f), IM_COL32_WHITE, title.c_str());
    draw->PopClipRect();
    draw->AddRect(min, max, selected ? IM_COL32(255, 170, 60, 255) : IM_COL32(20, 20, 20, 255), rounding, 0, selected ? 2.5f : 1.0f);

    if (hasPicture(def)) {
        // The thumbnail toggle: a small square, filled when the thumbnail shows.
        const ImVec2 tmin = m_view.gridToScreen(layout.toggleMin), tmax = m_view.gridToScreen(layout.toggleMax);
        if (layout.hasThumbnail()) draw->AddRectFilled(tmin, tmax, IM_COL32(255, 255, 255, 140), 2.0f);
        else draw->AddRect(tmin, tmax, IM_COL32(255, 255, 255, 140), 2.0f);
    }
    if (layout.hasThumbnail()) {
        const ImVec2 tmin = m_view.gridToScreen(layout.thumbnailMin), tmax = m_view.gridToScreen(layout.thumbnailMax);
        if (const AtlasImage image = context.thumbnail ? context.thumbnail(node.id) : AtlasImage())
            draw->AddImage(image.texture, tmin, tmax, image.uvMin, image.uvMax);
        else draw->AddRectFilled(tmin, tmax, IM_COL32(30, 30, 30, 255));
    }

    const float labelOffset = (kRowHeight * z - fontSize) * 0.5f;
    const bool viewed = context.viewed && context.viewed->node == node.id;
    if (viewed) {  // what the preview shows: the node ringed in the preview's colour, and its pin
        draw->AddRect(add(min, ImVec2(-3, -3)), add(max, ImVec2(3, 3)), kViewedColour, rounding + 3.0f, 0, 2.0f);
        probe::record("canvas/viewed/" + node.id, min, max);
    }
    for (const PinLayout& pin : layout.outputs) {
        const ImVec2 p = m_view.gridToScreen(pin.pos);
        if (viewed && pin.name == context.viewed->output) draw->AddCircle(p, (kPinRadius + 4.0f) * z, kViewedColour, 0, 2.0f);
        const bool typed = typing && pin.index < static_cast<int>(typing->outputs.size());
        draw->AddCircleFilled(p, kPinRadius * z, typed ? typeColor(typing->outputs[static_cast<size_t>(pin.index)]) : IM_COL32(200, 60, 60, 255));
        if (!pinLabels) continue;
        const ImVec2 text = font->CalcTextSizeA(fontSize, FLT_MAX, 0.0f, pin.name.c_str());
        draw->AddText(font, fontSize, ImVec2(p.x - text.x - 10 * z, p.y - kRowHeight * z * 0.5f + labelOffset), IM_COL32(220, 220, 220, 255), pin.name.c_str());
    }
    for (const PinLayout& pin : layout.inputs) {
        const ImVec2 p = m_view.gridToScreen(pin.pos);
        const bool typed = typing && pin.index < static_cast<int>(typing->inputs.size());
        ImU32 colour = typed ? typeColor(typing->inputs[static_cast<size_t>(pin.index)]) : IM_COL32(200, 60, 60, 255);
        if (m_interaction == Interaction::DraggingLink && !accepts(context, PinRef{node.id, pin.index, false})) colour = withAlpha(colour, 50);
        draw->AddCircleFilled(p, kPinRadius * z, colour);
        if (!pinLabels) continue;
        const graph::InputValue* value = node.input(pin.name);
        std::string label = pin.name;
        const graph::InputDef& input = def->inputs[static_cast<size_t>(pin.index)];
        const graph::Value* constant = value ? graph::asConstant(*value) : nullptr;
        if (!value && input.contextDefault.empty()) constant = &input.defaultValue;
        if (constant && input.isColor && constant->size >= 3) {
            const ImVec2 swatch(min.x + (kNodeWidth - 30) * z, p.y - 6 * z);
            draw->AddRectFilled(swatch, add(swatch, ImVec2(20 * z, 12 * z)),
                                ImGui::ColorConvertFloat4ToU32(ImVec4(float(constant->v[0]), float(constant->v[1]), float(constant->v[2]), 1.0f)));
        } else if (constant) {
            label += "  " + valueText(*constant);
        }
        draw->AddText(font, fontSize, ImVec2(p.x + 10 * z, p.y - kRowHeight * z * 0.5f + labelOffset), IM_COL32(200, 200, 200, 255), label.c_str());
    }

    if (auto error = context.errors.find(node.id); error != context.errors.end()) {
        const ImVec2 badge(max.x - 2.0f, min.y + 2.0f);
        const float r = 9.0f * std::max(0.7f, z);
        draw->AddCircleFilled(badge, r, IM_COL32(220, 40, 40, 255));
        draw->AddText(font, fontSize, ImVec2(badge.x - fontSize * 0.15f, badge.y - fontSize * 0.5f), IM_COL32_WHITE, "!");
        probe::record("canvas/badge/" + node.id, ImVec2(badge.x - r, badge.y - r), ImVec2(badge.x + r, badge.y + r));
        if (distanceSq(ImGui::GetIO().MousePos, badge) < r * r * 2.0f) {
            ImGui::BeginTooltip();
            ImGui::TextUnformatted(error->second.c_str());
            probe::recordItem("canvas/badge_tooltip/" + node.id);
            ImGui::EndTooltip();
        }
    }
    return true;
}

// Zoomed far out (an overview of a large graph), a node is its box, header and thumbnail: plain
// rectangles of four vertices each, where the full drawing's rounded corners, outlines, pins and
// anti-aliased edges take some 150, too small to see at this size and most of a frame on llvmpipe.
// The rectangles are drawn with the thumbnails' texture (its white texel), so that the nodes on
// screen are one draw command per atlas page, in their order, rather than two per node.
void Canvas::drawNodeOverview(const CanvasContext& context, const Layouts& layouts, size_t index, ImDrawList* draw,
                              AtlasImage& solid) const {
    const graph::Node& node = context.graph.nodes[index];
    const NodeLayout& layout = layouts.nodes[index];
    const graph::NodeDefinition* def = layouts.defs[index];
    const AtlasImage image = layout.hasThumbnail() && context.thumbnail ? context.thumbnail(node.id) : AtlasImage();
    if (image) solid = image;
    const auto rect = [&](ImVec2 lo, ImVec2 hi, ImU32 colour) {
        if (!solid) {
            draw->AddRectFilled(lo, hi, colour);
            return;
        }
        draw->PushTextureID(solid.texture);
        draw->PrimReserve(6, 4);
        draw->PrimRectUV(lo, hi, solid.white, solid.white, colour);
        draw->PopTextureID();
    };
    const ImVec2 min = m_view.gridToScreen(layout.min), max = m_view.gridToScreen(layout.max);
    const ImVec2 headerMax = m_view.gridToScreen(ImVec2(layout.max.x, std::min(layout.max.y, layout.min.y + kHeaderHeight)));
    rect(min, headerMax, node.mute ? IM_COL32(150, 40, 40, 255) : def ? categoryColor(def->category) : IM_COL32(160, 30, 30, 255));
    // The body around the header and the thumbnail, not under them: llvmpipe shades every
    // covered pixel, and these are most of an overview's pixels.
    const ImU32 body = node.mute ? IM_COL32(40, 34, 36, 255) : IM_COL32(48, 48, 52, 255);
    const ImVec2 bodyMin(min.x, headerMax.y);
    if (image) {
        const ImVec2 tmin = m_view.gridToScreen(layout.thumbnailMin), tmax = m_view.gridToScreen(layout.thumbnailMax);
        rect(bodyMin, ImVec2(max.x, tmin.y), body);
        rect(ImVec2(min.x, tmin.y), ImVec2(tmin.x, tmax.y), body);
        rect(ImVec2(tmax.x, tmin.y), ImVec2(max.x, tmax.y), body);
        rect(ImVec2(min.x, tmax.y), max, body);
    } else {
        rect(bodyMin, max, body);
    }
    if (node.mute) probe::record("canvas/muted/" + node.id, min, max);
    if (m_selection.count(node.id)) {  // not anti-aliased: drawn without blending
        const ImDrawListFlags flags = draw->Flags;
        draw->Flags &= ~ImDrawListFlags_AntiAliasedLines;
        draw->AddRect(min, max, IM_COL32(255, 170, 60, 255), 0.0f, 0, 2.0f);
        draw->Flags = flags;
    }
    if (image) draw->AddImage(image.texture, m_view.gridToScreen(layout.thumbnailMin), m_view.gridToScreen(layout.thumbnailMax), image.uvMin, image.uvMax);
    if (context.errors.count(node.id)) rect(ImVec2(max.x - 8, min.y), ImVec2(max.x, min.y + 8), IM_COL32(220, 40, 40, 255));
}

void Canvas::drawDragFeedback(const CanvasContext& context, const Layouts& layouts, ImDrawList* draw) const {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const auto dragged = m_interaction == Interaction::DraggingLink ? layouts.index.find(m_linkFrom.node) : layouts.index.end();
    if (dragged != layouts.index.end()) {  // the node may have gone meanwhile (an undo)
        const NodeLayout& from = layouts.nodes[dragged->second];
        const ImVec2 p0 = m_view.gridToScreen(from.outputs[static_cast<size_t>(m_linkFrom.index)].pos);
        ImVec2 p1, p2;
        linkCurve(p0, mouse, m_view.zoom, &p1, &p2);
        const std::optional<graph::ValueType> type = outputType(context, m_linkFrom.node, m_linkFrom.index);
        draw->AddBezierCubic(p0, p1, p2, mouse, type ? typeColor(*type) : IM_COL32_WHITE, 2.5f);
    }
    if ((m_interaction == Interaction::Cutting || m_interaction == Interaction::Rerouting) && !m_stroke.empty()) {
        // The knife red, the reroute stroke the selection's orange; to the mouse as it is now.
        const ImU32 colour = m_interaction == Interaction::Cutting ? IM_COL32(255, 80, 70, 230) : IM_COL32(255, 170, 60, 230);
        for (size_t k = 0; k < m_stroke.size(); ++k)
            draw->AddLine(m_stroke[k], k + 1 < m_stroke.size() ? m_stroke[k + 1] : mouse, colour, 2.0f);
    }
    if (m_interaction == Interaction::BoxSelect) {
        const ImVec2 start = m_view.gridToScreen(m_boxStart);
        draw->AddRectFilled(start, mouse, IM_COL32(255, 170, 60, 40));
        draw->AddRect(start, mouse, IM_COL32(255, 170, 60, 200));
    }
}

}  // namespace editor
