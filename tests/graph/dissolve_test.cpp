// Dissolve (Ctrl+X): the nodes go and what read them reads what they passed on, as a mute passes
// it; a constant or an untyped pass leaves the reader unlinked; one undo step; what cannot be
// dissolved says why.
#include <gtest/gtest.h>

#include "graph/dissolve.h"
#include "graph/json_io.h"
#include "tests/support/graph_text.h"
#include "graph/validate.h"

namespace {

using namespace graph;

Graph parse(const std::string& nodes) { return testing_support::graphOfNodes(nodes); }

CommandPtr dissolve(const Graph& g, const std::vector<std::string>& ids, std::string* error = nullptr) {
    GraphTyping typing;
    validateGraph(g, NodeRegistry::builtin(), &typing, false);
    return dissolveNodes(g, typing, ids, error);
}

using testing_support::linkOf;

const char* kChain = R"(
    {"id": "c", "type": "checker"},
    {"id": "n", "type": "noise"},
    {"id": "m", "type": "multiply", "inputs": {"a": {"link": "c.color"}, "b": [0.5, 0.5, 0.5]}},
    {"id": "s", "type": "smoothstep", "inputs": {"x": {"link": "n.value"}}},
    {"id": "mix", "type": "mix", "inputs": {"a": {"link": "m.value"}, "b": [1, 0, 0], "t": {"link": "s.value"}}},
    {"id": "out", "type": "output", "inputs": {"color": {"link": "mix.value"}}})";

TEST(Dissolve, ReadersAreReconnectedToWhatTheNodePassedOn) {
    Graph g = parse(kChain);
    const Graph before = g;
    CommandPtr command = dissolve(g, {"m"});
    ASSERT_TRUE(command);
    command->apply(g);
    EXPECT_FALSE(g.find("m"));
    ASSERT_TRUE(linkOf(g, "mix", "a"));
    EXPECT_EQ(*linkOf(g, "mix", "a"), (Link{"c", "color"})) << "multiply's a passes the checker on";
    EXPECT_TRUE(validateGraph(g, NodeRegistry::builtin(), nullptr, false).empty());
    command->revert(g);
    EXPECT_EQ(serializeGraph(g), serializeGraph(before)) << "one undo step gives the graph back";
}

TEST(Dissolve, AChainIsFollowedAndAConstantPassLeavesTheReaderUnlinked) {
    Graph g = parse(kChain);
    // smoothstep's inputs are all of its output's type: a linked one first, as a mute passes.
    CommandPtr command = dissolve(g, {"s"});
    ASSERT_TRUE(command);
    command->apply(g);
    ASSERT_TRUE(linkOf(g, "mix", "t"));
    EXPECT_EQ(*linkOf(g, "mix", "t"), (Link{"n", "value"}));
    // The checker's colour inputs are constants: nothing to pass, multiply's a takes its own value.
    Graph constant = parse(kChain);
    CommandPtr checker = dissolve(constant, {"c"});
    ASSERT_TRUE(checker);
    checker->apply(constant);
    EXPECT_FALSE(constant.find("m")->input("a")) << "unlinked: the input's default";
    EXPECT_TRUE(validateGraph(constant, NodeRegistry::builtin(), nullptr, false).empty());

    Graph chain = parse(kChain);
    CommandPtr both = dissolve(chain, {"m", "mix"});
    ASSERT_TRUE(both);
    both->apply(chain);
    ASSERT_TRUE(linkOf(chain, "out", "color"));
    EXPECT_EQ(*linkOf(chain, "out", "color"), (Link{"c", "color"})) << "mix passes a, which m passed: the checker";
}

TEST(Dissolve, WhatCannotBeDissolvedSaysWhy) {
    const Graph g = parse(kChain);
    std::string error;
    EXPECT_FALSE(dissolve(g, {}, &error));
    EXPECT_NE(error.find("nothing"), std::string::npos) << error;
    EXPECT_FALSE(dissolve(g, {"out"}, &error));
    EXPECT_NE(error.find("output node"), std::string::npos) << error;
    EXPECT_FALSE(dissolve(g, {"nope"}, &error));
    EXPECT_NE(error.find("\"nope\""), std::string::npos) << error;
}

}  // namespace
