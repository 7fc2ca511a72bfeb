// Graphs written as their nodes' JSON in tests, and what a node's input links to.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "graph/graph.h"
#include "graph/json_io.h"

namespace testing_support {

// A version 1 graph of `nodes` (the inside of the "nodes" array); a parse problem fails the test.
inline graph::Graph graphOfNodes(const std::string& nodes) {
    graph::LoadResult r = graph::parseGraph(R"({"format": "shadegraph", "version": 1, "nodes": [)" + nodes + "]}");
    EXPECT_TRUE(r.ok());
    return r.graph;
}

// The link in `node`'s input `input`, or null when it holds none.
inline const graph::Link* linkOf(const graph::Graph& g, const std::string& node, const std::string& input) {
    const graph::InputValue* v = g.find(node) ? g.find(node)->input(input) : nullptr;
    return v ? graph::asLink(*v) : nullptr;
}

}  // namespace testing_support
