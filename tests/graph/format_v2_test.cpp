// File format version 2, its first features: frames, muted nodes, reroutes; the version rule.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "graph/json_io.h"
#include "graph/node_registry.h"
#include "graph/validate.h"

namespace {

using namespace graph;

const std::string kHeader = R"({"format": "shadegraph", "version": )";

LoadResult parseWith(int version, const std::string& rest) { return parseGraph(kHeader + std::to_string(version) + ", " + rest + "}"); }

const Diagnostic* findField(const LoadResult& r, const std::string& field) {
    for (const Diagnostic& d : r.diagnostics)
        if (d.field == field) return &d;
    return nullptr;
}

TEST(FormatV2, AVersionOneFileThatUsesAVersionTwoFeatureSaysWhichVersionItNeeds) {
    struct Case {
        const char* rest;
        const char* field;
        const char* node;
    };
    const Case cases[] = {
        {R"("nodes": [{"id": "m", "type": "multiply", "mute": true}])", "mute", "m"},
        {R"("frames": [{"id": "f"}], "nodes": [{"id": "m", "type": "multiply", "frame": "f"}])", "frame", "m"},
        {R"("frames": [], "nodes": [])", "frames", ""},
        {R"("nodes": [{"id": "r", "type": "reroute"}])", "type", "r"},
    };
    for (const Case& c : cases) {
        const LoadResult r = parseWith(1, c.rest);
        const Diagnostic* d = findField(r, c.field);
        ASSERT_TRUE(d) << c.rest;
        EXPECT_EQ(d->node, c.node);
        EXPECT_NE(d->message.find("needs format version 2"), std::string::npos) << d->message;
        EXPECT_NE(d->message.find("says version 1"), std::string::npos) << d->message;
        EXPECT_TRUE(parseWith(2, c.rest).ok()) << c.rest << ": version 2 reads it";
    }
}

TEST(FormatV2, FilesAreSavedAtTheOldestVersionThatHoldsThem) {
    LoadResult r = parseWith(1, R"("nodes": [{"id": "m", "type": "multiply"}, {"id": "out", "type": "output"}])");
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(formatVersionNeeded(r.graph), 1);
    EXPECT_NE(serializeGraph(r.graph).find("\"version\": 1,"), std::string::npos) << "untouched files diff clean";
    r.graph.nodes[0].mute = true;
    std::string feature;
    EXPECT_EQ(formatVersionNeeded(r.graph, &feature), 2);
    EXPECT_EQ(feature, "node \"m\" is muted");
    EXPECT_NE(serializeGraph(r.graph).find("\"version\": 2,"), std::string::npos);
    r.graph.nodes[0].mute = false;
    EXPECT_NE(serializeGraph(r.graph).find("\"version\": 1,"), std::string::npos) << "and back when it no longer does";
}

TEST(FormatV2, FramesMuteAndReroutesRoundTripByteForByte) {
    const LoadResult r = parseWith(2, R"(
        "frames": [{"id": "skin", "label": "Skin", "color": [0.3, 0.4, 0.2], "pos": [-20, -40], "size": [480, 260]}],
        "nodes": [{"id": "c", "type": "color", "frame": "skin"},
                  {"id": "r", "type": "reroute", "frame": "skin", "inputs": {"in": {"link": "c.color"}}},
                  {"id": "t", "type": "multiply", "mute": true, "inputs": {"a": {"link": "r.out"}}},
                  {"id": "out", "type": "output", "inputs": {"color": {"link": "t.value"}}}])");
    ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
    ASSERT_EQ(r.graph.frames.size(), 1u);
    EXPECT_EQ(r.graph.frames[0].label, "Skin");
    EXPECT_EQ(r.graph.frames[0].size[1], 260);
    EXPECT_EQ(r.graph.nodes[1].frame, "skin");
    EXPECT_TRUE(r.graph.nodes[2].mute);
    const std::string saved = serializeGraph(r.graph);
    const LoadResult again = parseGraph(saved);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(serializeGraph(again.graph), saved);
    EXPECT_TRUE(again.graph.frames == r.graph.frames);
    EXPECT_NE(saved.find("\"type\": \"multiply\",\n      \"mute\": true,\n      \"pos\""), std::string::npos)
        << "after the type, as DESIGN.md shows it:\n" << saved;
}

TEST(FormatV2, BadFramesAreErrorsNamingTheFrameOrNodeAndField) {
    struct Case {
        const char* rest;
        const char* field;
        const char* text;
    };
    const Case cases[] = {
        {R"("frames": [{"id": "f"}, {"id": "f"}], "nodes": [])", "id", "another frame has this id"},
        {R"("frames": [{"id": "f", "size": [0, 10]}], "nodes": [])", "size", "must be positive"},
        {R"("frames": [{"id": "f", "colour": [1, 0, 0]}], "nodes": [])", "colour", "unknown field"},
        {R"("frames": [{"label": "no id"}], "nodes": [])", "id", "non-empty string"},
        {R"("nodes": [{"id": "m", "type": "multiply", "frame": "nowhere"}])", "frame", "no frame has the id \"nowhere\""},
        {R"("nodes": [{"id": "m", "type": "multiply", "mute": "yes"}])", "mute", "must be true or false"},
    };
    for (const Case& c : cases) {
        const LoadResult r = parseWith(2, c.rest);
        const Diagnostic* d = findField(r, c.field);
        ASSERT_TRUE(d) << c.rest;
        EXPECT_NE(d->message.find(c.text), std::string::npos) << d->message;
    }
}

TEST(FormatV2, MutingTheOutputNodeIsAWarningAndIgnored) {
    const LoadResult r = parseWith(2, R"("nodes": [{"id": "out", "type": "output", "mute": true}])");
    ASSERT_TRUE(r.ok());
    const auto diagnostics = validateGraph(r.graph, NodeRegistry::builtin());
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].severity, Severity::Warning);
    EXPECT_EQ(diagnostics[0].field, "mute");
    EXPECT_FALSE(hasErrors(diagnostics));
}

// A mesh file in the preview (issue 13): a version 2 feature, kept as written, resolved against the
// graph's folder, checked to exist, refused by --confine outside the folder.
TEST(FormatV2, APreviewMeshFileNeedsVersionTwoAndIsCheckedLikeAFile) {
    const std::string nodes = R"("nodes": [{"id": "out", "type": "output"}])";
    const LoadResult v1 = parseWith(1, R"("preview": {"mesh": "models/pot.obj"}, )" + nodes);
    const Diagnostic* d = findField(v1, "mesh");
    ASSERT_TRUE(d);
    EXPECT_EQ(d->path, "/preview/mesh");
    EXPECT_NE(d->message.find("needs format version 2"), std::string::npos) << d->message;

    const std::filesystem::path folder = std::filesystem::temp_directory_path() / "shadegraph_mesh_file_test";
    std::filesystem::create_directories(folder / "models");
    const std::string text = kHeader + "2, " + R"("preview": {"mesh": "models/pot.obj"}, )" + nodes + "}";
    LoadResult v2 = parseGraph(text, "pot.json", folder);
    ASSERT_TRUE(v2.ok());
    EXPECT_EQ(v2.graph.preview.mesh, "models/pot.obj");
    std::string feature;
    EXPECT_EQ(formatVersionNeeded(v2.graph, &feature), 2);
    EXPECT_EQ(feature, "the preview's mesh is a file");
    EXPECT_NE(serializeGraph(v2.graph).find(R"("mesh": "models/pot.obj")"), std::string::npos) << "saved as written";
    EXPECT_EQ(scenePreview(v2.graph).mesh, (folder / "models/pot.obj").lexically_normal().string());

    const NodeRegistry& types = NodeRegistry::builtin();
    std::filesystem::remove(folder / "models/pot.obj");
    std::vector<Diagnostic> problems = validateGraph(v2.graph, types);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].field, "mesh");
    EXPECT_NE(problems[0].message.find("mesh file not found"), std::string::npos) << problems[0].message;
    EXPECT_NE(problems[0].message.find("pot.obj"), std::string::npos) << problems[0].message;
    { std::ofstream(folder / "models/pot.obj") << "v 0 0 0\n"; }
    EXPECT_TRUE(validateGraph(v2.graph, types).empty());
    EXPECT_TRUE(checkConfinement(v2.graph, types).empty());
    v2.graph.preview.mesh = "../elsewhere.obj";
    problems = checkConfinement(v2.graph, types);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].field, "mesh");
    EXPECT_NE(problems[0].message.find("outside the graph's folder"), std::string::npos) << problems[0].message;

    // Not a built-in name and not a mesh file's extension: the error lists both.
    const LoadResult unknown = parseWith(2, R"("preview": {"mesh": "teapot"}, )" + nodes);
    d = findField(unknown, "mesh");
    ASSERT_TRUE(d);
    EXPECT_NE(d->message.find("sphere, plane, cube, torus, or a mesh file: .obj"), std::string::npos) << d->message;
    EXPECT_TRUE(parseWith(2, R"("preview": {"mesh": "Pot.GLB"}, )" + nodes).ok()) << "extensions in any case";
}

TEST(FormatV2, TheNodesThatReadTheTextureCoordinateAreNamed) {
    const LoadResult r = parseWith(1, R"("nodes": [
        {"id": "c", "type": "checker"},
        {"id": "uv", "type": "texcoord"},
        {"id": "n", "type": "noise", "inputs": {"uv": {"link": "uv.uv"}}},
        {"id": "m", "type": "multiply"},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "c.color"}}}])");
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(nodesReadingTexcoord(r.graph, NodeRegistry::builtin()), (std::vector<std::string>{"c", "uv"}))
        << "noise reads the texcoord node's output, not the context";
}

// The preview's environment (issue 13): version 2, saved as written with defaults left out, its
// file resolved and checked like the mesh's; "background" a boolean.
TEST(FormatV2, APreviewEnvironmentNeedsVersionTwoAndItsFileIsCheckedLikeAFile) {
    const std::string nodes = R"("nodes": [{"id": "out", "type": "output"}])";
    const LoadResult v1 = parseWith(1, R"("preview": {"environment": {}}, )" + nodes);
    const Diagnostic* d = findField(v1, "environment");
    ASSERT_TRUE(d);
    EXPECT_NE(d->message.find("needs format version 2"), std::string::npos) << d->message;

    const LoadResult sky = parseWith(2, R"("preview": {"environment": {}}, )" + nodes);
    ASSERT_TRUE(sky.ok());
    EXPECT_TRUE(sky.graph.preview.environment.enabled);
    EXPECT_TRUE(sky.graph.preview.environment.file.empty()) << "no file: the procedural sky";
    EXPECT_NE(serializeGraph(sky.graph).find(R"("environment": {})"), std::string::npos);
    EXPECT_EQ(formatVersionNeeded(sky.graph), 2);

    const std::filesystem::path folder = std::filesystem::temp_directory_path() / "shadegraph_environment_test";
    std::filesystem::create_directories(folder);
    std::filesystem::remove(folder / "sky.exr");
    const std::string text = kHeader + "2, " +
                             R"("preview": {"environment": {"file": "sky.exr", "rotation": 30, "intensity": 2, "background": true}}, )" +
                             nodes + "}";
    const LoadResult file = parseGraph(text, "g.json", folder);
    ASSERT_TRUE(file.ok());
    EXPECT_TRUE(file.graph.preview.environment.background);
    EXPECT_NE(serializeGraph(file.graph).find(R"("environment": {"file": "sky.exr", "rotation": 30, "intensity": 2, "background": true})"),
              std::string::npos)
        << serializeGraph(file.graph);
    EXPECT_EQ(scenePreview(file.graph).environment.file, (folder / "sky.exr").lexically_normal().string());
    const std::vector<Diagnostic> problems = validateGraph(file.graph, NodeRegistry::builtin());
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].path, "/preview/environment/file");
    EXPECT_NE(problems[0].message.find("environment file not found"), std::string::npos) << problems[0].message;

    for (const char* bad : {R"({"background": 1})", R"({"intensity": -1})", R"({"file": ""})", R"("sky")"}) {
        const LoadResult r = parseWith(2, std::string(R"("preview": {"environment": )") + bad + "}, " + nodes);
        EXPECT_FALSE(r.ok()) << bad;
    }
}

}  // namespace
