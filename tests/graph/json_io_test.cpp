// JSON load/save: round trips, canonical layout, malformed input, versions, atomic writes.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "graph/json_io.h"
#include "graph/validate.h"
#include "tests/support/test_paths.h"

namespace {

using namespace graph;

std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

class ExampleRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleRoundTrip, LoadThenSaveIsByteIdentical) {
    const auto path = testing_support::examplesDir() / GetParam();
    const std::string text = readFile(path);
    LoadResult loaded = parseGraph(text, path.string(), path.parent_path());
    ASSERT_TRUE(loaded.ok()) << loaded.diagnostics.front().format();
    EXPECT_EQ(serializeGraph(loaded.graph), text) << "run `shadegraph format " << path.string() << "`";
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleRoundTrip, ::testing::ValuesIn(testing_support::exampleFiles()),
                         [](const auto& info) { return testing_support::testName(info.param); });

const char* kMinimal = R"({"format": "shadegraph", "version": 1,
  "nodes": [{"id": "c", "type": "color", "inputs": {"value": [1, 0.5, 0.25]}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "c.color"}, "alpha": 0.5}}]})";

TEST(JsonIo, HandWrittenFileBecomesCanonicalAndStaysStable) {
    LoadResult first = parseGraph(kMinimal);
    ASSERT_TRUE(first.ok());
    const std::string once = serializeGraph(first.graph);
    LoadResult second = parseGraph(once);
    ASSERT_TRUE(second.ok());
    EXPECT_EQ(serializeGraph(second.graph), once);
    EXPECT_NE(once.find("  \"nodes\": [\n"), std::string::npos) << once;
}

TEST(JsonIo, LosslessValues) {
    LoadResult r = parseGraph(kMinimal);
    ASSERT_TRUE(r.ok());
    const Node* out = r.graph.find("out");
    ASSERT_NE(out, nullptr);
    ASSERT_NE(out->input("color"), nullptr);
    EXPECT_EQ(*asLink(*out->input("color")), (Link{"c", "color"}));
    EXPECT_EQ(*asConstant(*out->input("alpha")), Value::scalar(0.5));
    const Node* c = r.graph.find("c");
    EXPECT_EQ(*asConstant(*c->input("value")), Value::vec({1, 0.5, 0.25}));
    // 0.1 is not a float: a double survives exactly.
    LoadResult p = parseGraph(R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "k", "type": "constant", "inputs": {"value": 0.1}}]})");
    LoadResult again = parseGraph(serializeGraph(p.graph));
    EXPECT_EQ(asConstant(*again.graph.find("k")->input("value"))->v[0], 0.1);
}

TEST(JsonIo, PreviewIsReadAndWritten) {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 1, "shading": "vertex",
      "preview": {"mesh": "torus", "camera": {"yaw": 30, "pitch": 15, "distance": 4, "fov": 50},
                  "lights": [{"type": "spot", "position": [1, 2, 3], "direction": [0, 0, -1], "spot_angle": 20},
                             {"type": "directional", "direction": [0, -1, 0], "intensity": 0.5}],
                  "background": [0, 0, 0], "model": {"scale": [2, 1, 1], "rotation": [0, 45, 0]}},
      "nodes": []})");
    ASSERT_EQ(r.diagnostics.size(), 0u);
    EXPECT_EQ(r.graph.shading, Shading::Vertex);
    EXPECT_EQ(r.graph.preview.mesh, "torus");
    EXPECT_EQ(r.graph.preview.camera.fov, 50);
    ASSERT_EQ(r.graph.preview.lights.size(), 2u);
    EXPECT_EQ(r.graph.preview.lights[0].type, LightType::Spot);
    EXPECT_EQ(r.graph.preview.lights[0].spotAngle, 20);
    EXPECT_EQ(r.graph.preview.lights[1].intensity, 0.5);
    EXPECT_EQ(r.graph.preview.model.scale, (Vec3d{2, 1, 1}));
    LoadResult again = parseGraph(serializeGraph(r.graph));
    EXPECT_EQ(serializeGraph(again.graph), serializeGraph(r.graph));
    EXPECT_EQ(again.graph.preview.model.rotation, (Vec3d{0, 45, 0}));
}

TEST(JsonIo, MalformedJsonHasLineAndColumn) {
    LoadResult r = parseGraph("{\n  \"format\": \"shadegraph\",\n  \"version\": 1,,\n}", "bad.json");
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].line, 3);
    EXPECT_EQ(r.diagnostics[0].column, 16);  // the second comma
    EXPECT_NE(r.diagnostics[0].format().find("bad.json:3:16: error: malformed JSON"), std::string::npos)
        << r.diagnostics[0].format();
}

TEST(JsonIo, NewerVersionIsRefusedNotGuessed) {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 3, "nodes": [{"id": 5}]})");
    ASSERT_EQ(r.diagnostics.size(), 1u) << "nothing of a newer file is interpreted";
    EXPECT_EQ(r.diagnostics[0].field, "version");
    EXPECT_NE(r.diagnostics[0].message.find("newer"), std::string::npos);
}

TEST(JsonIo, NotAShadegraphFile) {
    for (const char* text : {"[]", "42", R"({"format": "other", "version": 1})", R"({"version": 1})"}) {
        LoadResult r = parseGraph(text);
        EXPECT_FALSE(r.ok()) << text;
    }
}

TEST(JsonIo, EveryStructuralProblemIsReportedWithNodeFieldAndPath) {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 1, "colour": 1,
      "nodes": [{"id": "a", "type": "color", "inptus": {}},
                {"id": "b", "type": "color", "inputs": {"value": "red"}},
                {"id": "c", "type": "color", "inputs": {"value": {"link": "nodot"}}},
                {"type": "color"},
                {"id": "e", "type": "texture", "settings": {"file": {"nested": 1}}}]})");
    ASSERT_FALSE(r.ok());
    auto has = [&](const std::string& node, const std::string& field, const std::string& path) {
        for (const auto& d : r.diagnostics)
            if (d.node == node && d.field == field && d.path == path) return true;
        return false;
    };
    EXPECT_TRUE(has("", "colour", "/colour"));
    EXPECT_TRUE(has("a", "inptus", "/nodes/0/inptus"));
    EXPECT_TRUE(has("b", "value", "/nodes/1/inputs/value"));
    EXPECT_TRUE(has("c", "value", "/nodes/2/inputs/value/link"));
    EXPECT_TRUE(has("", "id", "/nodes/3/id"));
    EXPECT_TRUE(has("e", "file", "/nodes/4/settings/file"));
    EXPECT_GE(r.diagnostics.size(), 6u);
}

TEST(JsonIo, DeeplyNestedJsonIsAnErrorNotACrash) {
    std::string deep = R"({"format": "shadegraph", "version": 1, "nodes": [{"id": "a", "type": "color", "inputs": {"value": )";
    deep += std::string(100000, '[') + std::string(100000, ']') + "}}]}";
    LoadResult r = parseGraph(deep);
    EXPECT_FALSE(r.ok());
}

TEST(JsonIo, GarbageNeverCrashes) {
    for (const char* text : {"", "{", "\xff\xfe", "{\"format\": \"shadegraph\", \"version\": 1e400}", "null",
                             R"({"format": "shadegraph", "version": 1, "nodes": [null, 1, "x", []]})",
                             R"({"format": "shadegraph", "version": 1, "preview": {"lights": [1, {"type": 3}]}, "nodes": []})"}) {
        LoadResult r = parseGraph(text);
        EXPECT_FALSE(r.ok()) << text;
    }
}

TEST(JsonIo, AtomicSaveReplacesAndNeverTruncates) {
    const auto dir = std::filesystem::temp_directory_path() / ("sg_save_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    std::filesystem::create_directories(dir);
    const auto file = dir / "g.json";
    { std::ofstream(file) << "previous"; }
    LoadResult r = parseGraph(kMinimal);
    std::string error;
    ASSERT_TRUE(saveGraphFile(r.graph, file, &error)) << error;
    EXPECT_EQ(readFile(file), serializeGraph(r.graph));
    // A save that cannot happen leaves the old file and no temporary behind.
    EXPECT_FALSE(saveGraphFile(r.graph, dir / "missing" / "g.json", &error));
    EXPECT_NE(error.find("missing"), std::string::npos);
    size_t count = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++count;
    EXPECT_EQ(count, 1u);
    std::filesystem::remove_all(dir);
}

TEST(JsonIo, FilePathsAreRelativeToTheFile) {
    const auto path = testing_support::examplesDir() / "blinn_phong_sphere.json";
    LoadResult r = loadGraphFile(path);
    EXPECT_EQ(r.graph.baseDir, path.parent_path());
}

}  // namespace

namespace {

TEST(JsonIo, LongStringSettingsRoundTrip) {
    graph::Graph g;
    graph::Node n;
    n.id = "c";
    n.type = "custom";
    const std::string code(500, 'x');
    n.setSetting("code", code + "\n\"quoted\"");
    g.nodes.push_back(n);
    const std::string text = graph::serializeGraph(g);
    graph::LoadResult r = graph::parseGraph(text);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.graph.nodes[0].setting("code")->get<std::string>(), code + "\n\"quoted\"");
    EXPECT_EQ(graph::serializeGraph(r.graph), text);
}

}  // namespace

#include "graph/json_locate.h"

namespace {

TEST(JsonLocate, FindsTheValueOfAPointer) {
    const std::string text = "{\n  \"nodes\": [\n    {\"id\": \"a\"},\n    {\"id\": \"b\", \"inputs\": {\"kd\": [1, 2]}}\n  ]\n}\n";
    EXPECT_EQ(graph::locateJsonPointer(text, "/nodes/1/inputs/kd"), std::make_pair(4, 34));
    EXPECT_EQ(graph::locateJsonPointer(text, "/nodes/0"), std::make_pair(3, 5));
    EXPECT_EQ(graph::locateJsonPointer(text, "/nodes/1/missing"), std::make_pair(4, 5)) << "the closest parent";
    EXPECT_TRUE(graph::locateJsonPointer(std::string(200000, '['), "/0/0/0"));
}

TEST(JsonLocate, ValidationProblemsGetLines) {
    const auto path = testing_support::sourceDir() / "tests/data/bad/wrong_shape.json";
    graph::LoadResult r = graph::loadGraphFile(path);
    ASSERT_TRUE(r.ok());
    auto problems = graph::validateGraph(r.graph, graph::NodeRegistry::builtin());
    ASSERT_FALSE(problems.empty());
    std::ifstream in(path);
    graph::addLineNumbers(problems, std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
    EXPECT_EQ(problems[0].line, 1);
    EXPECT_GT(problems[0].column, 60) << "at the kd value on the one line of that file";
}

}  // namespace
