// Thumbnail keys and plans: what a thumbnail depends on, and which program draws it.
#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "editor/thumbnail_plan.h"
#include "graph/groups.h"
#include "graph/json_io.h"

namespace {

using namespace graph;

Graph parsed(const std::string& nodes) {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 2, "name": "t", "nodes": [)" + nodes + "]}");
    EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
    return r.graph;
}

// Bump's height is a function input; "alone" feeds nothing.
const char* kGraph = R"(
    {"id": "h", "type": "noise", "inputs": {"scale": 8}},
    {"id": "b", "type": "bump", "inputs": {"height": {"link": "h.value"}, "strength": 0.5}},
    {"id": "s", "type": "blinn_phong", "inputs": {"normal": {"link": "b.normal"}}},
    {"id": "alone", "type": "checker", "inputs": {"scale": 4}},
    {"id": "out", "type": "output", "inputs": {"color": {"link": "s.color"}}})";

size_t at(const Graph& g, const std::string& id) {
    for (size_t i = 0; i < g.nodes.size(); ++i)
        if (g.nodes[i].id == id) return i;
    ADD_FAILURE() << "no node " << id;
    return 0;
}

TEST(UpstreamHashes, AValueChangesItsNodeAndWhatIsDownstreamOnly) {
    Graph g = parsed(kGraph);
    const auto before = editor::upstreamHashes(g);
    g.find("h")->setInput("scale", Value::scalar(9));
    const auto after = editor::upstreamHashes(g);
    for (const char* id : {"h", "b", "s", "out"}) EXPECT_NE(before[at(g, id)], after[at(g, id)]) << id << " (through bump's height function)";
    EXPECT_EQ(before[at(g, "alone")], after[at(g, "alone")]);
}

TEST(UpstreamHashes, PositionsAndFramesChangeNothing) {
    Graph g = parsed(kGraph);
    const auto before = editor::upstreamHashes(g);
    g.find("s")->pos = {400, 300};
    g.find("h")->frame = "f";
    EXPECT_EQ(before, editor::upstreamHashes(g));
}

TEST(UpstreamHashes, MuteAndSettingsCount) {
    Graph g = parsed(kGraph);
    const auto before = editor::upstreamHashes(g);
    g.find("b")->mute = true;
    EXPECT_NE(before[at(g, "s")], editor::upstreamHashes(g)[at(g, "s")]);
    g.find("b")->mute = false;
    g.find("alone")->setSetting("anything", Json(1));
    const auto after = editor::upstreamHashes(g);
    EXPECT_EQ(before[at(g, "s")], after[at(g, "s")]);
    EXPECT_NE(before[at(g, "alone")], after[at(g, "alone")]);
}

TEST(UpstreamHashes, ACycleEnds) {
    Graph g = parsed(R"({"id": "a", "type": "add", "inputs": {"a": {"link": "b.value"}}},
                        {"id": "b", "type": "add", "inputs": {"a": {"link": "a.value"}}})");
    EXPECT_EQ(editor::upstreamHashes(g).size(), 2u);
}

// While the preview plays, the thumbnails of what reads `time` follow it, and only those: a
// `time` node, custom code naming u_time, an instance of a group that holds a `time` node, and
// everything downstream of them.
TEST(ThumbnailKeys, OnlyWhatReadsTimeChangesWithIt) {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 2, "name": "t",
        "groups": {"pulse": {"inputs": [], "outputs": [{"name": "v", "type": "float"}], "nodes": [
            {"id": "t", "type": "time"},
            {"id": "out", "type": "group_output", "inputs": {"v": {"link": "t.value"}}}]}},
        "nodes": [
        {"id": "t", "type": "time"},
        {"id": "wave", "type": "sin", "inputs": {"x": {"link": "t.value"}}},
        {"id": "ticks", "type": "custom", "settings": {"code": "void ticks(out float v) { v = fract(u_time); }"}},
        {"id": "still", "type": "custom", "settings": {"code": "void still(out float v) { v = 0.5; }"}},
        {"id": "p", "type": "pulse"},
        {"id": "alone", "type": "checker", "inputs": {"scale": 4}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "alone.color"}}}]})");
    ASSERT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
    const std::vector<std::string> ids = {"t", "wave", "ticks", "still", "p", "alone"};
    const std::shared_ptr<const NodeRegistry> types = registryWithGroups(r.graph, NodeRegistry::builtin());  // as the editor's
    const auto at0 = editor::thumbnailKeys(r.graph, *types, ids, 0.0);
    const auto at1 = editor::thumbnailKeys(r.graph, *types, ids, 1.5);
    ASSERT_EQ(at0.size(), ids.size());
    ASSERT_EQ(at1.size(), ids.size());
    for (size_t i = 0; i < ids.size(); ++i) {
        const bool readsTime = ids[i] == "t" || ids[i] == "wave" || ids[i] == "ticks" || ids[i] == "p";
        EXPECT_EQ(at0[i].key != at1[i].key, readsTime) << ids[i];
    }
    EXPECT_EQ(editor::thumbnailKeys(r.graph, *types, ids, 1.5)[1].key, at1[1].key) << "the same time, the same key";
}

TEST(ThumbnailPlan, FromThePreviewsProgramEveryRootIsATileOfIt) {
    const Graph g = parsed(kGraph);
    codegen::Options options;
    options.roots = editor::thumbnailRoots(g, NodeRegistry::builtin());
    ASSERT_EQ(options.roots.size(), 4u) << "every node with an output; the output node has none";
    const codegen::Result preview = codegen::generate(g, NodeRegistry::builtin(), options);
    ASSERT_TRUE(preview.ok());
    std::vector<editor::ThumbnailItem> items = editor::thumbnailKeys(g, NodeRegistry::builtin(), {"s", "alone", "out"});
    ASSERT_EQ(items.size(), 2u) << "the output node has no thumbnail";
    EXPECT_NE(items[0].key, items[1].key);
    const std::string keyOfS = items[0].key;
    const editor::ThumbnailPlan plan = editor::planThumbnails(g, NodeRegistry::builtin(), std::move(items), &preview.program);
    EXPECT_TRUE(plan.shared);
    ASSERT_EQ(plan.programs.size(), 1u);
    ASSERT_EQ(plan.items.size(), 2u);
    EXPECT_EQ(plan.items[0].node, "s");
    EXPECT_EQ(plan.items[0].key, keyOfS);
    EXPECT_EQ(plan.items[0].root, 2);
    EXPECT_EQ(plan.items[1].root, 3);
}

TEST(ThumbnailPlan, KeysAreTheSameWhicheverProgramDrawsThem) {
    Graph g = parsed(kGraph);
    const auto before = editor::thumbnailKeys(g, NodeRegistry::builtin(), {"s"});
    g.find("s")->pos = {900, 900};
    EXPECT_EQ(before[0].key, editor::thumbnailKeys(g, NodeRegistry::builtin(), {"s"})[0].key) << "a move is no change";
    g.preview.background = {1, 0, 0};
    EXPECT_NE(before[0].key, editor::thumbnailKeys(g, NodeRegistry::builtin(), {"s"})[0].key) << "the scene is";
}

TEST(ThumbnailPlan, WithoutItEachNodeHasItsCutGraphAndABrokenOneFails) {
    const Graph g = parsed(std::string(kGraph) + R"(, {"id": "broken", "type": "multiply", "inputs": {"a": {"link": "nowhere.value"}}})");
    const editor::ThumbnailPlan plan =
        editor::planThumbnails(g, NodeRegistry::builtin(), editor::thumbnailKeys(g, NodeRegistry::builtin(), {"h", "alone", "broken"}), nullptr);
    EXPECT_FALSE(plan.shared);
    ASSERT_EQ(plan.items.size(), 2u);
    EXPECT_EQ(plan.programs.size(), 2u);
    EXPECT_EQ(plan.items[1].program, 1u);
    EXPECT_EQ(plan.failed, std::vector<std::string>{"broken"});
}

}  // namespace

namespace {

using namespace graph;

TEST(ThumbnailPlan, ALargeGraphHasNoSharedRoots) {
    Graph g;
    for (size_t i = 0; i <= editor::kMaxThumbnailRoots; ++i) {
        Node n;
        n.id = "c" + std::to_string(i);
        n.type = "color";
        g.nodes.push_back(n);
    }
    EXPECT_TRUE(editor::thumbnailRoots(g, NodeRegistry::builtin()).empty()) << "one past the limit";
    g.nodes.pop_back();
    EXPECT_EQ(editor::thumbnailRoots(g, NodeRegistry::builtin()).size(), editor::kMaxThumbnailRoots);
}

}  // namespace
