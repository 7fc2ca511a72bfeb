// File format version 2, its first features: frames, muted nodes, reroutes; the version rule.
#include <gtest/gtest.h>

#include "graph/json_io.h"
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

}  // namespace
