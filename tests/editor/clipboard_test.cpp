// Copy/paste of nodes as graph JSON.
#include <gtest/gtest.h>

#include "editor/clipboard.h"
#include "editor/starter_graph.h"

namespace {

TEST(Clipboard, CopyDropsLinksToNodesLeftBehind) {
    const graph::Graph g = editor::starterGraph();
    const std::string text = editor::copyNodes(g, {"shade"});
    EXPECT_NE(text.find("\"shade\""), std::string::npos);
    EXPECT_EQ(text.find("base.color"), std::string::npos);
}

TEST(Clipboard, PasteRenamesAndPlacesAtTheCorner) {
    graph::Graph g = editor::starterGraph();
    const std::string text = editor::copyNodes(g, {"base", "shade"});
    std::vector<std::string> ids;
    graph::CommandPtr paste = editor::pasteNodes(g, text, {1000, 500}, &ids);
    ASSERT_TRUE(paste);
    paste->apply(g);
    EXPECT_EQ(ids, (std::vector<std::string>{"base_2", "shade_2"}));
    EXPECT_EQ(g.find("base_2")->pos, (std::array<double, 2>{1000, 500}));
    EXPECT_EQ(g.find("shade_2")->pos, (std::array<double, 2>{1240, 500}));
    const graph::Link* kd = graph::asLink(*g.find("shade_2")->input("kd"));
    ASSERT_TRUE(kd);
    EXPECT_EQ(kd->node, "base_2");
    paste->revert(g);
    EXPECT_EQ(g.nodes.size(), 3u);
}

TEST(Clipboard, PasteOfTextThatIsNotAGraphDoesNothing) {
    const graph::Graph g = editor::starterGraph();
    EXPECT_FALSE(editor::pasteNodes(g, "hello", {0, 0}, nullptr));
    EXPECT_FALSE(editor::pasteNodes(g, "", {0, 0}, nullptr));
}

}  // namespace
