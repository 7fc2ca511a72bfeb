// Validation: each kind of problem, from a small bad file, names its node and field.
#include <gtest/gtest.h>

#include "graph/json_io.h"
#include "graph/validate.h"
#include "tests/support/test_paths.h"

namespace {

using namespace graph;

struct BadFile {
    const char* file;
    const char* node;
    const char* field;
    const char* says;  // a piece of the message
};

const BadFile kBadFiles[] = {
    {"unknown_type.json", "shade", "type", "unknown node type \"blin_phong\" (did you mean \"blinn_phong\"?)"},
    {"unknown_input.json", "shade", "kdd", "unknown input \"kdd\" (did you mean \"kd\"?)"},
    {"unknown_output.json", "out", "color", "unknown output \"colour\" of node \"shade\""},
    {"dangling_link.json", "out", "color", "links to missing node \"ghost\""},
    {"cycle.json", "a", "inputs", "cycle"},
    {"type_mismatch.json", "shade", "shininess", "expects float, got vec3 from \"n.value\""},
    {"duplicate_id.json", "c", "id", "duplicate id"},
    {"no_output.json", "", "nodes", "no output node"},
    {"two_outputs.json", "out2", "type", "a second output node"},
    {"wrong_shape.json", "shade", "kd", "expects vec3 (an array of 3 numbers), got an array of 2 numbers"},
    {"unknown_setting_value.json", "tex", "min_filter", "unknown min_filter \"linera\" (did you mean \"linear\"?)"},
    {"unknown_setting.json", "k", "typ", "unknown setting \"typ\" (did you mean \"type\"?)"},
    {"missing_texture.json", "tex", "file", "file not found"},
    {"newer_version.json", "", "version", "newer than this shadegraph reads"},
    {"malformed.json", "", "", "malformed JSON"},
    {"wrong_setting_type.json", "k", "value", "expects vec3"},
};

class BadFileTest : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadFileTest, ReportsNodeAndField) {
    const BadFile& bad = GetParam();
    const auto path = testing_support::sourceDir() / "tests/data/bad" / bad.file;
    LoadResult loaded = loadGraphFile(path);
    std::vector<Diagnostic> problems = loaded.diagnostics;
    if (loaded.ok()) problems = validateGraph(loaded.graph, NodeRegistry::builtin());
    ASSERT_FALSE(problems.empty()) << bad.file << " should be invalid";
    bool found = false;
    std::string all;
    for (const auto& d : problems) {
        all += d.format() + "\n";
        found = found || (d.node == bad.node && d.field == bad.field && d.message.find(bad.says) != std::string::npos);
    }
    EXPECT_TRUE(found) << "expected node \"" << bad.node << "\", field \"" << bad.field << "\", message with \""
                       << bad.says << "\"; got:\n" << all;
    if (*bad.node) {
        EXPECT_NE(all.find(std::string("\"") + bad.node + "\""), std::string::npos) << "the message names the node";
    }
}

INSTANTIATE_TEST_SUITE_P(Validate, BadFileTest, ::testing::ValuesIn(kBadFiles), [](const auto& info) {
    return testing_support::testName(info.param.file);
});

TEST(Validate, MalformedFileHasLineAndColumn) {
    LoadResult loaded = loadGraphFile(testing_support::sourceDir() / "tests/data/bad/malformed.json");
    ASSERT_EQ(loaded.diagnostics.size(), 1u);
    EXPECT_EQ(loaded.diagnostics[0].line, 5);
    EXPECT_GT(loaded.diagnostics[0].column, 1);
}

TEST(Validate, ReturnsEveryProblemNotJustTheFirst) {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "a", "type": "nope"}, {"id": "b", "type": "blinn_phong", "inputs": {"kd": 1, "zz": 2}},
        {"id": "c", "type": "texture", "settings": {"wrap_s": "loop"}}]})");
    ASSERT_TRUE(r.ok());
    auto problems = validateGraph(r.graph, NodeRegistry::builtin(), nullptr, false);
    EXPECT_EQ(problems.size(), 5u);  // unknown type, kd shape, unknown input, wrap value, no output
}

TEST(Validate, ExamplesAreValid) {
    for (const auto& file : testing_support::exampleFiles()) {
        LoadResult r = loadGraphFile(testing_support::examplesDir() / file);
        ASSERT_TRUE(r.ok()) << file;
        auto problems = validateGraph(r.graph, NodeRegistry::builtin());
        for (const auto& p : problems) ADD_FAILURE() << file << ": " << p.format();
    }
}

TEST(Validate, InfersGenericAndSettingTypes) {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "n", "type": "normal"}, {"id": "k", "type": "constant", "settings": {"type": "vec2"}, "inputs": {"value": [1, 2]}},
        {"id": "add", "type": "add", "inputs": {"a": {"link": "n.value"}, "b": 0.5}},
        {"id": "len", "type": "length", "inputs": {"x": {"link": "add.value"}}},
        {"id": "comb", "type": "combine", "settings": {"type": "vec4"}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "add.value"}, "alpha": {"link": "len.value"}}}]})");
    ASSERT_TRUE(r.ok());
    GraphTyping typing;
    auto problems = validateGraph(r.graph, NodeRegistry::builtin(), &typing);
    ASSERT_TRUE(problems.empty()) << problems[0].format();
    EXPECT_EQ(typing.find("add")->outputs[0], ValueType::Vec3);
    EXPECT_EQ(typing.find("add")->inputs[1], ValueType::Vec3);
    EXPECT_EQ(typing.find("len")->outputs[0], ValueType::Float);
    EXPECT_EQ(typing.find("k")->outputs[0], ValueType::Vec2);
    EXPECT_EQ(typing.find("comb")->outputs[0], ValueType::Vec4);
}

TEST(Validate, LongChainIsHandledWithoutDeepRecursion) {
    Graph g;
    const int count = 100000;
    g.nodes.reserve(count + 1);
    for (int i = 0; i < count; ++i) {
        Node n;
        n.id = "s" + std::to_string(i);
        n.type = "sin";
        if (i > 0) n.setInput("x", Link{"s" + std::to_string(i - 1), "value"});
        g.nodes.push_back(std::move(n));
    }
    Node out;
    out.id = "out";
    out.type = "output";
    out.setInput("color", Link{"s" + std::to_string(count - 1), "value"});
    g.nodes.push_back(out);
    GraphTyping typing;
    EXPECT_TRUE(validateGraph(g, NodeRegistry::builtin(), &typing).empty());
    EXPECT_EQ(typing.typedCount(), static_cast<size_t>(count + 1));
}

// A texture picked in the file browser was stored absolute even under the graph's folder.
TEST(Validate, PickedFilesAreStoredRelativeUnderTheGraphsFolderElseAbsolute) {
    graph::Graph g;
    g.baseDir = "/work/graphs";
    EXPECT_EQ(graph::storedPath(g, "/work/graphs/textures/brick.png"), "textures/brick.png");
    EXPECT_EQ(graph::storedPath(g, "/work/graphs/./textures/../a.png"), "a.png");
    EXPECT_EQ(graph::storedPath(g, "/work/other/a.png"), "/work/other/a.png") << "outside the folder: absolute";
    g.baseDir = std::filesystem::path("relative") / "graphs";  // a folder given relative to the working one
    EXPECT_EQ(graph::storedPath(g, std::filesystem::current_path() / "relative/graphs/t.png"), "t.png");
    g.baseDir.clear();  // an untitled graph: absolute until it is saved (Save As rebases)
    EXPECT_EQ(graph::storedPath(g, "/x/t.png"), "/x/t.png");
}

}  // namespace
