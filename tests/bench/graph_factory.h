// Graphs for benchmarks: a chain and a wide random DAG of math nodes into one output, a grid;
// and the node their topology edits mute and unmute.
#pragma once

#include <random>
#include <string>
#include <utility>

#include "graph/graph.h"

namespace bench {

// The node the output node's colour reads: muting it changes the shader and the picture. Null if
// the colour is not linked.
inline const graph::Node* feedingTheOutput(const graph::Graph& g) {
    for (const graph::Node& n : g.nodes)
        if (n.type == "output")
            if (const graph::InputValue* v = n.input("color"); v && graph::asLink(*v)) return g.find(graph::asLink(*v)->node);
    return nullptr;
}
inline graph::Node* feedingTheOutput(graph::Graph& g) { return const_cast<graph::Node*>(feedingTheOutput(std::as_const(g))); }

// n `sin`/`add`/`multiply` nodes, each fed by the one before, into an output node.
inline graph::Graph chainGraph(int n) {
    graph::Graph g;
    g.name = "chain of " + std::to_string(n);
    const char* types[] = {"sin", "add", "multiply"};
    g.nodes.reserve(n + 1);
    for (int i = 0; i < n; ++i) {
        graph::Node node;
        node.id = "n" + std::to_string(i);
        node.type = types[i % 3];
        node.pos = {i * 200.0, 0.0};
        const std::string input = node.type == "sin" ? "x" : "a";
        if (i > 0) node.setInput(input, graph::Link{"n" + std::to_string(i - 1), "value"});
        if (node.type != "sin") node.setInput("b", graph::Value::scalar(0.5 + i % 7));
        g.nodes.push_back(std::move(node));
    }
    graph::Node out;
    out.id = "out";
    out.type = "output";
    out.setInput("color", graph::Link{"n" + std::to_string(n - 1), "value"});
    g.nodes.push_back(out);
    return g;
}

// n binary math nodes, each linking both inputs to random earlier nodes (or constants), and
// the last few summed into the output: wide, with shared subexpressions. Reproducible.
inline graph::Graph wideGraph(int n, unsigned seed = 1) {
    std::mt19937 random(seed);
    graph::Graph g;
    g.name = "wide DAG of " + std::to_string(n);
    const char* types[] = {"add", "multiply", "max", "min", "subtract"};
    g.nodes.reserve(n + 2);
    graph::Node uv;
    uv.id = "uv";
    uv.type = "texcoord";
    g.nodes.push_back(uv);
    for (int i = 0; i < n; ++i) {
        graph::Node node;
        node.id = "w" + std::to_string(i);
        node.type = types[random() % 5];
        node.pos = {double(i % 100) * 200.0, double(i / 100) * 150.0};
        for (const char* input : {"a", "b"}) {
            if (i > 0 && random() % 4 != 0) node.setInput(input, graph::Link{"w" + std::to_string(random() % i), "value"});
            else if (random() % 2) node.setInput(input, graph::Link{"uv", "uv"});
            else node.setInput(input, graph::Value::scalar(double(random() % 100) / 100.0));
        }
        g.nodes.push_back(std::move(node));
    }
    graph::Node out;
    out.id = "out";
    out.type = "output";
    out.setInput("color", graph::Link{"w" + std::to_string(n - 1), "value"});
    g.nodes.push_back(out);
    return g;
}

// A grid of n nodes, 20 a row, for the canvas: chains of noise -> multiply -> mix -> one_minus,
// each chain feeding the next, the last into an output.
inline graph::Graph gridGraph(int count) {
    graph::Graph g;
    g.name = "grid of " + std::to_string(count);
    const char* types[] = {"noise", "multiply", "mix", "one_minus"};
    for (int i = 0; i < count; ++i) {
        graph::Node node;
        node.id = "n" + std::to_string(i);
        node.type = types[i % 4];
        node.pos = {static_cast<double>((i % 20) * 200), static_cast<double>((i / 20) * 160)};
        if (i > 0 && node.type != "noise")
            node.setInput(node.type == "one_minus" ? "x" : "a", graph::Link{"n" + std::to_string(i - 1), "value"});
        g.nodes.push_back(std::move(node));
    }
    graph::Node out;
    out.id = "out";
    out.type = "output";
    out.pos = {4200, 0};
    out.setInput("color", graph::Link{"n" + std::to_string(count - 1), "value"});
    g.nodes.push_back(std::move(out));
    return g;
}

}  // namespace bench
