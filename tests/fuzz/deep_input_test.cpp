// Inputs whose size would become stack depth in a recursive implementation: a 100,000-node chain
// through validation, codegen and save/load, and JSON nested a million levels deep in every field.
#include <gtest/gtest.h>

#include <chrono>

#include "codegen/codegen.h"
#include "graph/json_io.h"
#include "graph/node_registry.h"
#include "graph/validate.h"

namespace {

using namespace graph;

constexpr int kChain = 100000;

// s0 -> s1 -> ... -> s<count-1> -> out, each a node of `type` linked through `input`.
Graph chain(int count, const std::string& type, const std::string& input) {
    Graph g;
    g.nodes.reserve(count + 1);
    for (int i = 0; i < count; ++i) {
        Node n;
        n.id = "s" + std::to_string(i);
        n.type = type;
        if (i > 0) n.setInput(input, Link{"s" + std::to_string(i - 1), "value"});
        g.nodes.push_back(std::move(n));
    }
    Node out;
    out.id = "out";
    out.type = "output";
    out.setInput("color", Link{"s" + std::to_string(count - 1), "value"});
    g.nodes.push_back(std::move(out));
    return g;
}

TEST(DeepInput, ChainOf100000NodesValidatesGeneratesAndRoundTrips) {
    const Graph g = chain(kChain, "sin", "x");
    EXPECT_TRUE(validateGraph(g, NodeRegistry::builtin()).empty());

    codegen::Result r = codegen::generate(g, NodeRegistry::builtin());
    ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
    EXPECT_NE(r.program.fragmentSource.find("n_s99999_value"), std::string::npos);

    const std::string saved = serializeGraph(g);
    LoadResult loaded = parseGraph(saved);
    ASSERT_TRUE(loaded.ok()) << loaded.diagnostics[0].format();
    EXPECT_EQ(loaded.graph.nodes.size(), g.nodes.size());
    EXPECT_EQ(serializeGraph(loaded.graph), saved);
}

TEST(DeepInput, ChainOf100000NodesInsideAFunctionInput) {
    // The whole chain is the height of a bump node: compiled as a function of (s, t).
    Graph g = chain(kChain, "sin", "x");
    Node bump;
    bump.id = "bump";
    bump.type = "bump";
    bump.setInput("height", Link{"s" + std::to_string(kChain - 1), "value"});
    g.nodes.back().setInput("color", Link{"bump", "normal"});
    g.nodes.insert(g.nodes.end() - 1, bump);
    codegen::Result r = codegen::generate(g, NodeRegistry::builtin());
    ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
    EXPECT_NE(r.program.fragmentSource.find("n_bump_height_fn(vec2 st)"), std::string::npos);
}

TEST(DeepInput, ChainOf100000NodesBehindACycleIsReportedPromptly) {
    Graph g = chain(kChain, "sin", "x");
    g.nodes[0].setInput("x", Link{"s1", "value"});  // s0 <-> s1, and the rest of the chain waits on them
    const auto start = std::chrono::steady_clock::now();
    const auto problems = validateGraph(g, NodeRegistry::builtin());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].message.find("cycle \"s0\" -> \"s1\" -> \"s0\""), std::string::npos) << problems[0].message;
    EXPECT_LT(seconds, 30.0) << "cycle reporting must not be quadratic in the chain behind the cycle";
    EXPECT_FALSE(codegen::generate(g, NodeRegistry::builtin()).ok());
}

TEST(DeepInput, ChainOf100000NodesFromJsonText) {
    std::string text = R"({"format": "shadegraph", "version": 1, "nodes": [{"id": "s0", "type": "time"})";
    for (int i = 1; i < kChain; ++i)
        text += ",\n{\"id\": \"s" + std::to_string(i) + "\", \"type\": \"fract\", \"inputs\": {\"x\": {\"link\": \"s" +
                std::to_string(i - 1) + ".value\"}}}";
    text += ",\n{\"id\": \"out\", \"type\": \"output\", \"inputs\": {\"color\": {\"link\": \"s" +
            std::to_string(kChain - 1) + ".value\"}}}]}";
    LoadResult loaded = parseGraph(text);
    ASSERT_TRUE(loaded.ok()) << loaded.diagnostics[0].format();
    EXPECT_TRUE(codegen::generate(loaded.graph, NodeRegistry::builtin()).ok());
}

// A million '[' (closed or not) in each place a value can stand: an error, never a crash. And 90,
// under the nesting limit, so that the reader itself meets the deep value.
TEST(DeepInput, MillionNestedArraysAnywhereAreAnError) {
    for (const size_t depth : {size_t{90}, size_t{1000000}}) {
        const std::string open(depth, '['), close(depth, ']');
        const std::vector<std::string> places = {
            "@",
            R"({"format": @})",
            R"({"format": "shadegraph", "version": @})",
            R"({"format": "shadegraph", "version": 1, "name": @, "nodes": []})",
            R"({"format": "shadegraph", "version": 1, "shading": @, "nodes": []})",
            R"({"format": "shadegraph", "version": 1, "preview": @, "nodes": []})",
            R"({"format": "shadegraph", "version": 1, "preview": {"mesh": @}, "nodes": []})",
            R"({"format": "shadegraph", "version": 1, "preview": {"detail": @}, "nodes": []})",
            R"({"format": "shadegraph", "version": 1, "preview": {"camera": {"fov": @}}, "nodes": []})",
            R"({"format": "shadegraph", "version": 1, "preview": {"lights": [{"type": @}]}, "nodes": []})",
            R"({"format": "shadegraph", "version": 1, "preview": {"background": @}, "nodes": []})",
            R"({"format": "shadegraph", "version": 1, "preview": {"model": {"scale": @}}, "nodes": []})",
            R"({"format": "shadegraph", "version": 1, "nodes": @})",
            R"({"format": "shadegraph", "version": 1, "nodes": [@]})",
            R"({"format": "shadegraph", "version": 1, "nodes": [{"id": @, "type": "time"}]})",
            R"({"format": "shadegraph", "version": 1, "nodes": [{"id": "a", "type": @}]})",
            R"({"format": "shadegraph", "version": 1, "nodes": [{"id": "a", "type": "time", "pos": @}]})",
            R"({"format": "shadegraph", "version": 1, "nodes": [{"id": "a", "type": "sin", "inputs": @}]})",
            R"({"format": "shadegraph", "version": 1, "nodes": [{"id": "a", "type": "sin", "inputs": {"x": @}}]})",
            R"({"format": "shadegraph", "version": 1, "nodes": [{"id": "a", "type": "sin", "inputs": {"x": {"link": @}}}]})",
            R"({"format": "shadegraph", "version": 1, "nodes": [{"id": "a", "type": "texture", "settings": @}]})",
            R"({"format": "shadegraph", "version": 1, "nodes": [{"id": "a", "type": "texture", "settings": {"file": @}}]})",
            R"({"format": "shadegraph", "version": 1, "nodes": [{"id": "a", "type": "sin", "extra": @}]})",
            R"({"format": "shadegraph", "version": 1, "unknown": @, "nodes": []})",
        };
        for (const auto& place : places) {
            const size_t at = place.find('@');
            for (const bool closed : {true, false}) {
                const std::string text = place.substr(0, at) + open + (closed ? close : "") + place.substr(at + 1);
                LoadResult r = parseGraph(text);
                EXPECT_FALSE(r.ok()) << place << (closed ? " (closed)" : " (unclosed)");
                EXPECT_FALSE(r.diagnostics.empty());
                for (const auto& d : r.diagnostics) EXPECT_LT(d.message.size(), 2000u) << place;
            }
        }
    }
}

TEST(DeepInput, MillionNestedObjectsAreAnError) {
    std::string text;
    for (int i = 0; i < 1000000; ++i) text += "{\"a\":";
    LoadResult unclosed = parseGraph(text);
    EXPECT_FALSE(unclosed.ok());
    text += "1" + std::string(1000000, '}');
    LoadResult closed = parseGraph(text);
    EXPECT_FALSE(closed.ok());
}

// ordered_json reads an object in time quadratic in its members: a 100,000-member object (1 MB)
// took minutes. Objects past 10,000 members are refused at once; arrays are not limited.
TEST(DeepInput, ObjectOf100000MembersIsRefusedPromptly) {
    auto text = [](int members) {
        std::string t = R"({"format": "shadegraph", "version": 1, "nodes": [{"id": "a", "type": "sin", "inputs": {)";
        for (int i = 0; i < members; ++i) t += (i ? ", \"k" : "\"k") + std::to_string(i) + "\": 1";
        return t + "}}]}";
    };
    const auto start = std::chrono::steady_clock::now();
    LoadResult huge = parseGraph(text(100000));
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
    ASSERT_EQ(huge.diagnostics.size(), 1u);
    EXPECT_NE(huge.diagnostics[0].message.find("more than 10000 members"), std::string::npos)
        << huge.diagnostics[0].message;
    EXPECT_GT(huge.diagnostics[0].column, 1);

    LoadResult large = parseGraph(text(10000));  // at the limit: read, and every unknown input reported
    EXPECT_TRUE(large.ok());
    EXPECT_EQ(validateGraph(large.graph, NodeRegistry::builtin()).size(), 10001u);  // and no output node
}

}  // namespace
