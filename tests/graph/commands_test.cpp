// Edit commands: each applies, undoes to the byte-identical file, and redoes.
#include <gtest/gtest.h>

#include "graph/commands.h"
#include "graph/json_io.h"

namespace {

using namespace graph;

Graph sample() {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "c", "type": "color", "inputs": {"value": [1, 0, 0]}},
        {"id": "shade", "type": "lambert", "inputs": {"kd": {"link": "c.color"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}, "alpha": 1}}]})");
    EXPECT_TRUE(r.ok());
    return r.graph;
}

// Applies, undoes, redoes; checks the graph after each step against `check`.
void roundTrip(CommandPtr command, const std::function<void(const Graph&)>& check) {
    Graph g = sample();
    const std::string before = serializeGraph(g);
    History history;
    history.execute(g, std::move(command));
    check(g);
    const std::string after = serializeGraph(g);
    EXPECT_NE(after, before);
    ASSERT_TRUE(history.undo(g));
    EXPECT_EQ(serializeGraph(g), before);
    ASSERT_TRUE(history.redo(g));
    EXPECT_EQ(serializeGraph(g), after);
}

TEST(Commands, AddNode) {
    Node n;
    n.id = "k";
    n.type = "constant";
    roundTrip(addNode(n), [](const Graph& g) { EXPECT_NE(g.find("k"), nullptr); });
}

TEST(Commands, RemoveNodeCutsItsLinksAndUndoRestoresThem) {
    roundTrip(removeNodes({"shade"}), [](const Graph& g) {
        EXPECT_EQ(g.find("shade"), nullptr);
        EXPECT_EQ(g.find("out")->input("color"), nullptr);
        EXPECT_NE(g.find("out")->input("alpha"), nullptr);
    });
}

TEST(Commands, RemoveSeveralNodes) {
    roundTrip(removeNodes({"c", "shade"}), [](const Graph& g) { EXPECT_EQ(g.nodes.size(), 1u); });
}

TEST(Commands, ConnectAndDisconnect) {
    roundTrip(connect("c", "color", "out", "color"),
              [](const Graph& g) { EXPECT_EQ(*asLink(*g.find("out")->input("color")), (Link{"c", "color"})); });
    roundTrip(disconnect("shade", "kd"), [](const Graph& g) { EXPECT_EQ(g.find("shade")->input("kd"), nullptr); });
}

TEST(Commands, DisconnectKeepsInputOrderOnUndo) {
    // "color" comes before "alpha" in the file; undo must put it back there (byte-identical saves).
    roundTrip(disconnect("out", "color"), [](const Graph& g) { EXPECT_EQ(g.find("out")->inputs.size(), 1u); });
}

TEST(Commands, SetInputAndSetting) {
    roundTrip(setInput("c", "value", InputValue(Value::vec({0, 1, 0}))),
              [](const Graph& g) { EXPECT_EQ(*asConstant(*g.find("c")->input("value")), Value::vec({0, 1, 0})); });
    roundTrip(setSetting("c", "anything", Json("x")), [](const Graph& g) { EXPECT_NE(g.find("c")->setting("anything"), nullptr); });
}

TEST(Commands, MoveAndPreviewAndShading) {
    roundTrip(moveNodes({"c", "out"}, {10, -5}), [](const Graph& g) {
        EXPECT_EQ(g.find("c")->pos[0], 10);
        EXPECT_EQ(g.find("out")->pos[1], -5);
    });
    Preview p;
    p.mesh = "torus";
    roundTrip(setPreview(p), [](const Graph& g) { EXPECT_EQ(g.preview.mesh, "torus"); });
    roundTrip(setShading(Shading::Vertex), [](const Graph& g) { EXPECT_EQ(g.shading, Shading::Vertex); });
}

TEST(Commands, DragIsOneUndoStep) {
    Graph g = sample();
    const std::string before = serializeGraph(g);
    History h;
    for (int i = 1; i <= 20; ++i) h.execute(g, setInput("out", "alpha", InputValue(Value::scalar(i / 20.0))), i > 1);
    for (int i = 0; i < 5; ++i) h.execute(g, moveNodes({"c"}, {1, 0}), i > 0);
    EXPECT_EQ(g.find("c")->pos[0], 5);
    ASSERT_TRUE(h.undo(g));
    EXPECT_EQ(g.find("c")->pos[0], 0);
    ASSERT_TRUE(h.undo(g));
    EXPECT_EQ(serializeGraph(g), before);
    EXPECT_FALSE(h.canUndo());
}

TEST(Commands, MergeOnlyJoinsTheSameTarget) {
    Graph g = sample();
    History h;
    h.execute(g, setInput("out", "alpha", InputValue(Value::scalar(0.5))));
    h.execute(g, setInput("c", "value", InputValue(Value::vec({0, 0, 1}))), true);
    ASSERT_TRUE(h.undo(g));
    EXPECT_EQ(*asConstant(*g.find("out")->input("alpha")), Value::scalar(0.5));
}

TEST(Commands, GroupUndoesAsOne) {
    Graph g = sample();
    const std::string before = serializeGraph(g);
    History h;
    Node n;
    n.id = "k";
    n.type = "constant";
    std::vector<CommandPtr> parts;
    parts.push_back(addNode(n));
    parts.push_back(connect("k", "value", "out", "alpha"));
    h.execute(g, group("Paste", std::move(parts)));
    EXPECT_EQ(*asLink(*g.find("out")->input("alpha")), (Link{"k", "value"}));
    EXPECT_EQ(h.undoLabel(), "Paste");
    h.undo(g);
    EXPECT_EQ(serializeGraph(g), before);
}

TEST(Commands, NewCommandClearsRedo) {
    Graph g = sample();
    History h;
    h.execute(g, moveNodes({"c"}, {1, 1}));
    h.undo(g);
    EXPECT_TRUE(h.canRedo());
    h.execute(g, moveNodes({"out"}, {1, 1}));
    EXPECT_FALSE(h.canRedo());
}

TEST(Commands, UniqueId) {
    Graph g = sample();
    EXPECT_EQ(g.uniqueId("k"), "k");
    EXPECT_EQ(g.uniqueId("c"), "c_2");
}

}  // namespace

namespace {

TEST(Commands, UndoingBackToTheSaveIsClean) {
    Graph g = sample();
    History h;
    EXPECT_TRUE(h.isClean());
    h.execute(g, moveNodes({"c"}, {1, 0}));
    EXPECT_FALSE(h.isClean());
    h.markClean();  // saved here
    h.execute(g, moveNodes({"out"}, {1, 0}));
    EXPECT_FALSE(h.isClean());
    h.undo(g);
    EXPECT_TRUE(h.isClean()) << "back at the saved state";
    h.undo(g);
    EXPECT_FALSE(h.isClean());
    h.redo(g);
    EXPECT_TRUE(h.isClean());
    // A drag merging into the saved command still changes the document.
    h.execute(g, moveNodes({"c"}, {5, 0}), true);
    EXPECT_FALSE(h.isClean());
    h.markDirty();
    EXPECT_FALSE(h.isClean());
}

}  // namespace

// Frames (format version 2): each edit undoes to the byte-identical file, a version 1 one again.
TEST(Commands, FrameCommandsUndoToTheSameBytes) {
    Frame frame;
    frame.id = "look";
    frame.label = "Look";
    frame.pos = {-20, -40};
    frame.size = {400, 200};
    roundTrip(addFrame(frame, {"c", "shade"}), [](const Graph& g) {
        ASSERT_EQ(g.frames.size(), 1u);
        EXPECT_EQ(g.find("c")->frame, "look");
        EXPECT_EQ(g.find("out")->frame, "");
        EXPECT_EQ(formatVersionNeeded(g), 2);
    });

    Graph g = sample();
    History history;
    history.execute(g, addFrame(frame, {"c", "shade"}));
    const std::string framed = serializeGraph(g);
    // A drag of the frame, in many small moves, is one step that moves its nodes and not the others.
    const auto outBefore = g.find("out")->pos;
    for (int i = 0; i < 10; ++i) history.execute(g, moveFrame("look", {0.1, 0.7}), i > 0);
    EXPECT_NEAR(g.frames[0].pos[0], -19.0, 1e-9);
    EXPECT_NEAR(g.find("c")->pos[1], 7.0, 1e-9);
    EXPECT_EQ(g.find("out")->pos, outBefore);
    ASSERT_TRUE(history.undo(g));
    EXPECT_EQ(serializeGraph(g), framed) << "one undo for the whole drag, to the same bits";
    // Label and colour edits merge; membership; deleting the frame keeps its nodes.
    Frame renamed = g.frames[0];
    renamed.label = "L";
    history.execute(g, setFrame(renamed));
    renamed.label = "Lo";
    history.execute(g, setFrame(renamed), true);
    EXPECT_EQ(g.frames[0].label, "Lo");
    ASSERT_TRUE(history.undo(g));
    EXPECT_EQ(serializeGraph(g), framed);
    history.execute(g, setNodeFrame({"shade"}, ""));
    EXPECT_EQ(g.find("shade")->frame, "");
    history.execute(g, removeFrame("look"));
    EXPECT_TRUE(g.frames.empty());
    EXPECT_EQ(g.find("c")->frame, "");
    EXPECT_EQ(formatVersionNeeded(g), 1);
    ASSERT_TRUE(history.undo(g));
    ASSERT_TRUE(history.undo(g));
    EXPECT_EQ(serializeGraph(g), framed);
}
