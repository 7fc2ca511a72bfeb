// Viewing a node's output in the preview (Ctrl+Shift+click): the output node shows that value,
// opaque; the document's graph is not touched, and what cannot be shown says why.
#include <gtest/gtest.h>

#include "graph/json_io.h"
#include "tests/support/graph_text.h"
#include "graph/validate.h"
#include "graph/view_output.h"

namespace {

using namespace graph;

Graph parse(const std::string& nodes) { return testing_support::graphOfNodes(nodes); }

const char* kGlass = R"(
    {"id": "n", "type": "noise"},
    {"id": "c", "type": "checker"},
    {"id": "out", "type": "output", "inputs": {"color": {"link": "c.color"}, "alpha": {"link": "n.value"}}})";

TEST(ViewOutput, TheOutputNodeShowsTheValueOpaque) {
    const Graph g = parse(kGlass);
    std::string why;
    const std::optional<Graph> shown = viewingOutput(g, NodeRegistry::builtin(), Link{"n", "value"}, &why);
    ASSERT_TRUE(shown) << why;
    const Node& out = *shown->find("out");
    ASSERT_TRUE(out.input("color"));
    const Link* link = asLink(*out.input("color"));
    ASSERT_TRUE(link);
    EXPECT_EQ(link->node, "n");
    EXPECT_EQ(link->output, "value");
    EXPECT_FALSE(out.input("alpha")) << "alpha at its default, 1: the value is seen whole";
    // A float into the colour broadcasts: the graph is valid as it stands.
    EXPECT_FALSE(hasErrors(validateGraph(*shown, NodeRegistry::builtin())));
    EXPECT_EQ(asLink(*g.find("out")->input("color"))->node, "c") << "the document's graph is unchanged";
    EXPECT_EQ(shown->nodes.size(), g.nodes.size());
}

TEST(ViewOutput, WhatCannotBeShownSaysWhy) {
    std::string why;
    const Graph g = parse(kGlass);
    EXPECT_FALSE(viewingOutput(g, NodeRegistry::builtin(), Link{"gone", "value"}, &why));
    EXPECT_NE(why.find("\"gone\""), std::string::npos) << why;
    EXPECT_FALSE(viewingOutput(g, NodeRegistry::builtin(), Link{"c", "nope"}, &why));
    EXPECT_NE(why.find("\"nope\""), std::string::npos) << why;
    EXPECT_FALSE(viewingOutput(parse(R"({"id": "c", "type": "checker"})"), NodeRegistry::builtin(), Link{"c", "color"}, &why));
    EXPECT_NE(why.find("no output node"), std::string::npos) << why;
}

}  // namespace
