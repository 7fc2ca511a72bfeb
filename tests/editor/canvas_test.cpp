// The node canvas under scripted ImGui input, headless: linking, type checks, selection, moving,
// deleting, duplicating, adding from the search popup, zoom about the cursor.
#include <gtest/gtest.h>

#include "editor/canvas.h"
#include "editor/imgui_values.h"
#include "editor/starter_graph.h"
#include "graph/validate.h"
#include "headless_imgui.h"

namespace {

class CanvasTest : public ::testing::Test {
protected:
    void SetUp() override {
        graph = editor::starterGraph();
        frame();
        frame();  // the first frame frames the graph; layout is stable from the second
    }

    void frame() {
        typing = {};
        graph::validateGraph(graph, registry, &typing, false);
        imgui.frame([&] {
            const editor::CanvasContext context{graph, registry, typing, errors, false, nullptr};
            for (editor::CanvasEdit& edit : canvas.draw(context, ImVec2(1200, 760)))
                history.execute(graph, std::move(edit.command), edit.merge);
        });
    }
    void frames(int n) {
        for (int i = 0; i < n; ++i) frame();
    }
    void moveTo(ImVec2 p) {
        imgui.input.mouse = p;
        frame();
    }
    void drag(ImVec2 from, ImVec2 to, int steps = 8) {
        moveTo(from);
        imgui.input.buttons[0] = true;
        frame();
        for (int i = 1; i <= steps; ++i)
            moveTo(ImVec2(from.x + (to.x - from.x) * i / steps, from.y + (to.y - from.y) * i / steps));
        imgui.input.buttons[0] = false;
        frames(2);
    }
    void key(int k, std::initializer_list<int> modifiers = {}) {
        for (int m : modifiers) imgui.input.keys.insert(m);
        imgui.input.keys.insert(k);
        frame();
        imgui.input.keys.clear();
        frame();
    }
    ImVec2 pin(const std::string& node, const std::string& name, bool output) {
        const editor::CanvasContext context{graph, registry, typing, errors, false, nullptr};
        std::optional<ImVec2> p = canvas.pinScreenPos(context, node, name, output);
        EXPECT_TRUE(p) << node << "." << name;
        return p.value_or(ImVec2(0, 0));
    }
    ImVec2 header(const std::string& node) {
        const editor::CanvasContext context{graph, registry, typing, errors, false, nullptr};
        return canvas.headerScreenPos(context, node).value_or(ImVec2(0, 0));
    }
    const graph::Link* link(const std::string& node, const std::string& input) {
        const graph::InputValue* v = graph.find(node)->input(input);
        return v ? graph::asLink(*v) : nullptr;
    }

    editor_test::HeadlessImGui imgui;
    const graph::NodeRegistry& registry = graph::NodeRegistry::builtin();
    graph::Graph graph;
    graph::History history;
    graph::GraphTyping typing;
    std::map<std::string, std::string> errors;
    editor::Canvas canvas;
};

TEST(CanvasView, ZoomKeepsTheGridPointUnderTheCursor) {
    editor::CanvasView view;
    view.origin = ImVec2(100, 50);
    const ImVec2 cursor(400, 300);
    const ImVec2 before = view.screenToGrid(cursor);
    view.zoomAbout(cursor, 2.0f);
    const ImVec2 after = view.screenToGrid(cursor);
    EXPECT_FLOAT_EQ(before.x, after.x);
    EXPECT_FLOAT_EQ(before.y, after.y);
    const ImVec2 back = view.gridToScreen(after);
    EXPECT_FLOAT_EQ(back.x, cursor.x);
}

TEST_F(CanvasTest, DraggingOutputToInputLinks) {
    drag(pin("base", "color", true), pin("shade", "ks", false));
    ASSERT_TRUE(link("shade", "ks"));
    EXPECT_EQ(link("shade", "ks")->node, "base");
    EXPECT_TRUE(history.canUndo());
}

TEST_F(CanvasTest, IncompatiblePinsRefuseTheLink) {
    // vec3 into a float input: which component is meant is ambiguous, so it is refused.
    drag(pin("base", "color", true), pin("shade", "shininess", false));
    EXPECT_FALSE(link("shade", "shininess"));
}

TEST_F(CanvasTest, DraggingALinkOffAnInputMovesIt) {
    drag(pin("shade", "kd", false), pin("shade", "ks", false));
    EXPECT_FALSE(link("shade", "kd"));
    ASSERT_TRUE(link("shade", "ks"));
    EXPECT_EQ(link("shade", "ks")->node, "base");
    history.undo(graph);
    EXPECT_TRUE(link("shade", "kd")) << "moving a link is one undo step";
}

TEST_F(CanvasTest, MultiDragIsOneUndoStep) {
    moveTo(header("base"));
    imgui.input.buttons[0] = true;
    frame();
    imgui.input.buttons[0] = false;
    frames(2);
    imgui.input.keys.insert(GLFW_KEY_LEFT_SHIFT);
    moveTo(header("shade"));
    imgui.input.buttons[0] = true;
    frame();
    imgui.input.buttons[0] = false;
    frame();
    imgui.input.keys.clear();
    frames(2);
    ASSERT_EQ(canvas.selection().size(), 2u);
    const auto basePos = graph.find("base")->pos, shadePos = graph.find("shade")->pos;
    drag(header("shade"), ImVec2(header("shade").x + 80, header("shade").y + 40));
    const float zoom = canvas.view().zoom;
    EXPECT_NEAR(graph.find("base")->pos[0] - basePos[0], 80.0 / zoom, 1e-3);
    EXPECT_NEAR(graph.find("shade")->pos[1] - shadePos[1], 40.0 / zoom, 1e-3);
    EXPECT_EQ(graph.find("out")->pos, (std::array<double, 2>{480, 0}));
    history.undo(graph);
    EXPECT_EQ(graph.find("base")->pos, basePos);
    EXPECT_EQ(graph.find("shade")->pos, shadePos);
}

TEST_F(CanvasTest, BoxSelectThenDeleteThenUndo) {
    const ImVec2 a = header("base"), b = header("shade");
    drag(ImVec2(a.x - 60, a.y - 40), ImVec2(b.x + 20, b.y + 20));
    EXPECT_EQ(canvas.selection(), (std::set<std::string>{"base", "shade"}));
    key(GLFW_KEY_X);
    EXPECT_EQ(graph.nodes.size(), 1u);
    EXPECT_FALSE(graph.find("out")->input("color")) << "links from deleted nodes go with them";
    history.undo(graph);
    EXPECT_EQ(graph.nodes.size(), 3u);
}

TEST_F(CanvasTest, DuplicateKeepsInnerLinksWithFreshIds) {
    const ImVec2 a = header("base"), b = header("shade");
    drag(ImVec2(a.x - 60, a.y - 40), ImVec2(b.x + 20, b.y + 20));
    key(GLFW_KEY_D, {GLFW_KEY_LEFT_CONTROL});
    ASSERT_EQ(graph.nodes.size(), 5u);
    ASSERT_TRUE(graph.find("shade_2"));
    ASSERT_TRUE(link("shade_2", "kd"));
    EXPECT_EQ(link("shade_2", "kd")->node, "base_2");
    EXPECT_EQ(canvas.selection(), (std::set<std::string>{"base_2", "shade_2"}));
}

TEST_F(CanvasTest, ShiftATypeEnterPlacesANodeAtTheCursor) {
    const ImVec2 spot(300, 600);
    moveTo(spot);
    key(GLFW_KEY_A, {GLFW_KEY_LEFT_SHIFT});
    frames(2);
    imgui.input.text = "noise";
    frames(2);
    key(GLFW_KEY_ENTER);
    const graph::Node* noise = graph.find("noise");
    ASSERT_TRUE(noise);
    const ImVec2 grid = canvas.view().screenToGrid(spot);
    EXPECT_NEAR(noise->pos[0], grid.x, 1e-3);
    EXPECT_NEAR(noise->pos[1], grid.y, 1e-3);
    EXPECT_EQ(canvas.selection(), (std::set<std::string>{"noise"}));
}

// ImGui kept the filter field's undo stack when the search reopened with its text cleared, and
// Ctrl+Z replayed the old edits past the end of the new text (a heap overflow under ASan, glibc's
// "double free or corruption" later in a normal build). Each opening must start a fresh field.
TEST_F(CanvasTest, UndoInAReopenedSearchFieldDoesNotReplayTheOldText) {
    const ImVec2 spot(300, 600);
    moveTo(spot);
    key(GLFW_KEY_A, {GLFW_KEY_LEFT_SHIFT});
    frames(2);
    imgui.input.text = "abcdef";
    frames(2);
    // A click elsewhere on the canvas closes the popup with the text still in the field.
    moveTo(ImVec2(900, 200));
    imgui.input.buttons[0] = true;
    frame();
    imgui.input.buttons[0] = false;
    frames(2);
    moveTo(spot);
    key(GLFW_KEY_A, {GLFW_KEY_LEFT_SHIFT});
    frames(2);
    key(GLFW_KEY_Z, {GLFW_KEY_LEFT_CONTROL});
    imgui.input.text = "af";
    frames(2);
    for (int i = 0; i < 2; ++i) key(GLFW_KEY_BACKSPACE);
    imgui.input.text = "noise";
    frames(2);
    key(GLFW_KEY_ENTER);
    EXPECT_TRUE(graph.find("noise")) << "the field held exactly what was typed after it reopened";
}

// What is off screen is not drawn (its thumbnail is not asked for either); what comes into view is.
TEST_F(CanvasTest, OnlyNodesOnScreenAreDrawn) {
    graph::Node far;
    far.id = "far";
    far.type = "noise";
    far.pos = {40000, 0};
    graph.nodes.push_back(far);
    canvas.select("shade");
    frames(2);
    EXPECT_TRUE(canvas.onScreen("shade"));
    EXPECT_TRUE(canvas.onScreen("base"));
    EXPECT_FALSE(canvas.onScreen("far"));
    canvas.select("far");
    frames(2);
    EXPECT_TRUE(canvas.onScreen("far"));
    EXPECT_FALSE(canvas.onScreen("shade"));
}

TEST(NodeSearch, PendingLinkFiltersToNodesThatAcceptIt) {
    const graph::NodeRegistry& registry = graph::NodeRegistry::builtin();
    const editor::PendingLink vec3Link{"n", "color", graph::ValueType::Vec3};
    for (const graph::NodeDefinition* def : editor::searchNodes(registry, "", vec3Link))
        EXPECT_GE(editor::acceptingInput(*def, graph::ValueType::Vec3), 0) << def->type;
    const auto inputs = editor::searchNodes(registry, "texcoord", vec3Link);
    EXPECT_TRUE(inputs.empty()) << "texcoord has no inputs, so it cannot take a link";
    EXPECT_FALSE(editor::searchNodes(registry, "blinn", vec3Link).empty());
}

}  // namespace

// A value typed or dragged in a widget (a float) is saved as the decimal the user saw.
TEST(WidgetValues, AFloatFromAWidgetBecomesItsShortestDecimal) {
    EXPECT_EQ(editor::fromWidget(0.45f), 0.45);
    EXPECT_EQ(editor::fromWidget(0.02f), 0.02);
    EXPECT_EQ(editor::fromWidget(40.0f), 40.0);
    EXPECT_EQ(editor::fromWidget(-1.5e-7f), -1.5e-7);
    EXPECT_EQ(graph::Json(editor::fromWidget(0.45f)).dump(), "0.45");
    EXPECT_EQ(static_cast<float>(editor::fromWidget(0.1f + 0.2f)), 0.1f + 0.2f) << "still the same float";
}
