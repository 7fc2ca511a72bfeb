// Sweep files: grid and zip of lists and ranges, and their errors.
#include <gtest/gtest.h>

#include "graph/sweep.h"

namespace {

using namespace graph;

std::vector<std::string> texts(const std::vector<Override>& point) {
    std::vector<std::string> out;
    for (const Override& o : point) out.push_back(o.node + "." + o.name + "=" + o.value);
    return out;
}

TEST(Sweep, AGridIsEveryCombinationWithTheLastInputFastest) {
    std::vector<Diagnostic> problems;
    const Sweep s = parseSweep(R"({"mode": "grid", "inputs": {"n.scale": [10, 40], "b.strength": {"from": 0, "to": 0.5, "steps": 3},
                                  "shade.kd": [[1, 0, 0]]}})", "s.json", problems);
    ASSERT_TRUE(problems.empty()) << problems[0].format();
    ASSERT_EQ(s.points.size(), 6u);
    EXPECT_EQ(texts(s.points[0]), (std::vector<std::string>{"n.scale=10.0", "b.strength=0.0", "shade.kd=1.0,0.0,0.0"}));
    EXPECT_EQ(texts(s.points[1])[1], "b.strength=0.25");
    EXPECT_EQ(texts(s.points[2])[1], "b.strength=0.5") << "a range includes both ends";
    EXPECT_EQ(texts(s.points[3])[0], "n.scale=40.0");
}

TEST(Sweep, AZipTakesTheIthValueOfEach) {
    std::vector<Diagnostic> problems;
    const Sweep s = parseSweep(R"({"mode": "zip", "inputs": {"n.scale": [1, 2, 3], "tex.min_filter": ["nearest", "linear", "linear"]}})",
                               "s.json", problems);
    ASSERT_TRUE(problems.empty());
    ASSERT_EQ(s.points.size(), 3u);
    EXPECT_EQ(texts(s.points[1]), (std::vector<std::string>{"n.scale=2.0", "tex.min_filter=linear"}));
}

TEST(Sweep, BadFilesAreErrorsNamingTheFileAndPath) {
    struct Case {
        const char* text;
        const char* path;
        const char* words;
    };
    const Case cases[] = {
        {"[1]", "", "holds an object"},
        {R"({"mode": "cartesian", "inputs": {"n.scale": [1]}})", "/mode", "expected one of: grid, zip"},
        {R"({"inputs": {}})", "/inputs", "must be an object"},
        {R"({"inputs": {"n.scale": [1, {"a": 2}]}})", "/inputs/n.scale/1", "must be a number"},
        {R"({"inputs": {"n.scale": {"from": 0, "to": 1}}})", "/inputs/n.scale", "steps"},
        {R"({"inputs": {"noscale": [1]}})", "/inputs/noscale", "node.input"},
        {R"({"mode": "zip", "inputs": {"n.scale": [1, 2], "m.scale": [1]}})", "/inputs", "one length"},
        {R"({"inputs": {"a.x": {"from": 0, "to": 1, "steps": 1000}, "b.y": {"from": 0, "to": 1, "steps": 1001}}})", "/inputs",
         "more than 1000000 points"},
        {R"({"inputs": {"n.scale": [1]}, "grid": true})", "/grid", "unknown field"},
    };
    for (const Case& c : cases) {
        std::vector<Diagnostic> problems;
        parseSweep(c.text, "s.json", problems);
        ASSERT_FALSE(problems.empty()) << c.text;
        EXPECT_EQ(problems[0].file, "s.json");
        EXPECT_EQ(problems[0].path, c.path) << c.text << ": " << problems[0].message;
        EXPECT_NE(problems[0].message.find(c.words), std::string::npos) << problems[0].message;
    }
}

}  // namespace
