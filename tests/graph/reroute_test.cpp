// Reroute insertion (Shift+right-drag across links, a double-click on one): one reroute per source
// output, every crossed link through it, the shader unchanged, one undo step.
#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "graph/json_io.h"
#include "tests/support/graph_text.h"
#include "graph/reroute.h"
#include "graph/validate.h"

namespace {

using namespace graph;

Graph parse(const std::string& nodes) { return testing_support::graphOfNodes(nodes); }

using testing_support::linkOf;

const char* kFanOut = R"(
    {"id": "c", "type": "checker"},
    {"id": "n", "type": "noise"},
    {"id": "m", "type": "multiply", "inputs": {"a": {"link": "c.color"}, "b": {"link": "c.color"}}},
    {"id": "mix", "type": "mix", "inputs": {"a": {"link": "m.value"}, "b": [1, 0, 0], "t": {"link": "n.value"}}},
    {"id": "out", "type": "output", "inputs": {"color": {"link": "mix.value"}}})";

TEST(Reroute, EachSourceGetsOneRerouteAndItsLinksPassThroughIt) {
    Graph g = parse(kFanOut);
    const Graph before = g;
    std::vector<std::string> ids;
    // Both of the checker's links, and the noise's: two reroutes, the checker's at its links' mean.
    CommandPtr command = insertReroutes(
        g, {{"m", "a", {100, 0}}, {"m", "b", {100, 40}}, {"mix", "t", {300, 10}}, {"m", "a", {120, 5}}}, &ids);
    ASSERT_TRUE(command);
    command->apply(g);
    ASSERT_EQ(ids.size(), 2u);
    EXPECT_EQ(ids[0], "reroute");
    EXPECT_NE(ids[0], ids[1]);
    const Node* checkers = g.find(ids[0]);
    ASSERT_TRUE(checkers);
    EXPECT_EQ(checkers->type, "reroute");
    EXPECT_EQ(checkers->pos, (std::array<double, 2>{100, 20})) << "an input crossed twice counts once";
    EXPECT_EQ(*linkOf(g, ids[0], "in"), (Link{"c", "color"}));
    EXPECT_EQ(*linkOf(g, "m", "a"), (Link{ids[0], "out"}));
    EXPECT_EQ(*linkOf(g, "m", "b"), (Link{ids[0], "out"}));
    EXPECT_EQ(*linkOf(g, ids[1], "in"), (Link{"n", "value"}));
    EXPECT_EQ(*linkOf(g, "mix", "t"), (Link{ids[1], "out"}));
    EXPECT_TRUE(validateGraph(g, NodeRegistry::builtin(), nullptr, false).empty());
    // A reroute generates no code: the shader is the one before.
    EXPECT_EQ(codegen::generate(g, NodeRegistry::builtin()).program.fragmentSource,
              codegen::generate(before, NodeRegistry::builtin()).program.fragmentSource);
    command->revert(g);
    EXPECT_EQ(serializeGraph(g), serializeGraph(before)) << "one undo step";
}

TEST(Reroute, CrossingsOfUnlinkedInputsAreLeftOut) {
    const Graph g = parse(kFanOut);
    EXPECT_FALSE(insertReroutes(g, {{"mix", "b", {0, 0}}, {"nobody", "a", {0, 0}}}, nullptr));
    EXPECT_FALSE(insertReroutes(g, {}, nullptr));
}

}  // namespace
