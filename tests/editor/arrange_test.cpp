// Arrange nodes: links run left to right, nothing overlaps (thumbnails counted), the layout is
// stable; and the examples we ship are laid out so that their nodes do not overlap either.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "editor/arrange.h"
#include "editor/node_layout.h"
#include "graph/json_io.h"

namespace {

namespace fs = std::filesystem;

const graph::NodeRegistry& registry() { return graph::NodeRegistry::builtin(); }

bool always(const graph::Node&, const graph::NodeDefinition*) { return true; }

editor::NodeLayout layoutOf(const graph::Node& node) {
    const graph::NodeDefinition* def = registry().resolve(node);
    return editor::layoutNode(node, def, def && !def->outputs.empty());
}

bool overlap(const editor::NodeLayout& a, const editor::NodeLayout& b) {
    return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

// The first pair of nodes whose boxes (with thumbnails) overlap, as "a / b"; "" if none do.
std::string overlapping(const graph::Graph& g) {
    for (size_t i = 0; i < g.nodes.size(); ++i)
        for (size_t j = i + 1; j < g.nodes.size(); ++j)
            if (overlap(layoutOf(g.nodes[i]), layoutOf(g.nodes[j]))) return g.nodes[i].id + " / " + g.nodes[j].id;
    return "";
}

void place(graph::Graph& g, const std::vector<std::pair<std::string, std::array<double, 2>>>& positions) {
    ASSERT_EQ(positions.size(), g.nodes.size());
    for (const auto& [id, pos] : positions) g.find(id)->pos = pos;
}

graph::Graph example(const std::string& name) {
    graph::LoadResult loaded = graph::loadGraphFile(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / name);
    EXPECT_TRUE(loaded.graph.nodes.size() > 0) << name;
    return loaded.graph;
}

TEST(Arrange, LinksRunLeftToRightAndNothingOverlaps) {
    graph::Graph g = example("marble.json");  // 14 nodes, shared inputs, two branches
    for (auto& n : g.nodes) n.pos = {0, 0};    // all on top of each other
    place(g, editor::arrangeNodes(g, registry(), always));
    EXPECT_EQ(overlapping(g), "");
    for (const graph::Node& n : g.nodes)
        for (const auto& input : n.inputs)
            if (const graph::Link* link = graph::asLink(input.second)) {
                EXPECT_LT(g.find(link->node)->pos[0] + editor::kNodeWidth, n.pos[0])
                    << link->node << " feeds " << n.id << " but is not to its left";
            }
    const graph::Node* out = g.find("out");
    for (const graph::Node& n : g.nodes) EXPECT_LE(n.pos[0], out->pos[0]) << n.id << " is right of the output";
}

TEST(Arrange, IsStableAndKeepsTheGraphsCorner) {
    graph::Graph g = example("waves.json");
    g.nodes[0].pos = {-500, -300};
    place(g, editor::arrangeNodes(g, registry(), always));
    const auto again = editor::arrangeNodes(g, registry(), always);
    double minX = 1e9, minY = 1e9;
    for (const auto& [id, pos] : again) {
        EXPECT_EQ(pos, g.find(id)->pos) << id << " moved when arranging an arranged graph";
        minX = std::min(minX, pos[0]);
        minY = std::min(minY, pos[1]);
    }
    EXPECT_EQ(minX, -500);
    EXPECT_EQ(minY, -300);
}

TEST(Arrange, ACycleOrAnUnknownTypeDoesNotStopIt) {
    graph::Graph g;
    for (const char* id : {"a", "b", "c"}) {
        graph::Node n;
        n.id = id;
        n.type = "add";
        g.nodes.push_back(n);
    }
    g.nodes[0].setInput("a", graph::Link{"b", "value"});
    g.nodes[1].setInput("a", graph::Link{"a", "value"});
    g.nodes[2].type = "no_such_type";
    place(g, editor::arrangeNodes(g, registry(), always));
    EXPECT_EQ(overlapping(g), "");
}

TEST(Arrange, TheExamplesNodesDoNotOverlapWithTheirThumbnails) {
    for (const auto& entry : fs::directory_iterator(fs::path(SHADEGRAPH_SOURCE_DIR) / "examples")) {
        if (entry.path().extension() != ".json") continue;
        const graph::Graph g = example(entry.path().filename().string());
        EXPECT_EQ(overlapping(g), "") << entry.path().filename() << ": Edit > Arrange nodes, then save";
    }
}

}  // namespace
