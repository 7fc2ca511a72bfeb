// --set node.input=value: parsed, applied as constants or settings, checked like a file's values.
#include "graph/overrides.h"

#include <gtest/gtest.h>

#include "graph/json_io.h"
#include "graph/validate.h"
#include "tests/support/test_paths.h"

namespace {

using namespace graph;

Graph bumpyOrange() {
    LoadResult r = loadGraphFile(testing_support::examplesDir() / "bumpy_orange.json");
    EXPECT_TRUE(r.ok());
    return r.graph;
}

std::vector<Diagnostic> apply(Graph& g, std::initializer_list<const char*> arguments) {
    std::vector<Override> overrides;
    for (const char* a : arguments) {
        std::string error;
        std::optional<Override> o = parseOverride(a, &error);
        EXPECT_TRUE(o) << error;
        if (o) overrides.push_back(*o);
    }
    return applyOverrides(g, NodeRegistry::builtin(), overrides);
}

TEST(Overrides, ParseSplitsAtTheLastDotBeforeTheValue) {
    std::string error;
    const std::optional<Override> o = parseOverride("my.node.kd=1,0.5,0", &error);
    ASSERT_TRUE(o) << error;
    EXPECT_EQ(o->node, "my.node");
    EXPECT_EQ(o->name, "kd");
    EXPECT_EQ(o->value, "1,0.5,0");
    for (const char* bad : {"kd=1", "shade.kd", ".kd=1", "shade.=1", ""}) {
        EXPECT_FALSE(parseOverride(bad, &error)) << bad;
        EXPECT_NE(error.find("expected node.input=value"), std::string::npos) << error;
    }
}

TEST(Overrides, ValuesAndSettingsAreSetAndTheGraphStillValidates) {
    Graph g = bumpyOrange();
    EXPECT_TRUE(apply(g, {"shade.kd=0.1,0.4,1", "n.scale=10", "shade.shininess=80"}).empty());
    const Value* kd = asConstant(*g.find("shade")->input("kd"));
    ASSERT_TRUE(kd);
    EXPECT_EQ(kd->size, 3);
    EXPECT_DOUBLE_EQ(kd->v[2], 1.0);
    EXPECT_DOUBLE_EQ(asConstant(*g.find("n")->input("scale"))->v[0], 10.0);
    EXPECT_TRUE(validateGraph(g, NodeRegistry::builtin()).empty());
    // A generic math node takes any shape; a setting takes its string (validation checks it).
    Graph floor = loadGraphFile(testing_support::examplesDir() / "filter_min_linear.json").graph;
    EXPECT_TRUE(apply(floor, {"tex.min_filter=nearest", "tex.anisotropy=4"}).empty());
    EXPECT_EQ(*floor.find("tex")->setting("min_filter"), "nearest");
    EXPECT_TRUE(validateGraph(floor, NodeRegistry::builtin(), nullptr, false).empty());
    EXPECT_TRUE(apply(floor, {"tex.min_filter=linera"}).empty());
    EXPECT_FALSE(validateGraph(floor, NodeRegistry::builtin(), nullptr, false).empty())
        << "an unknown enum value is still caught";
}

TEST(Overrides, EachProblemNamesTheOverrideNodeInputAndType) {
    Graph g = bumpyOrange();
    auto message = [&](const char* argument) {
        const std::vector<Diagnostic> d = apply(g, {argument});
        EXPECT_EQ(d.size(), 1u) << argument;
        return d.empty() ? std::string() : d[0].message;
    };
    EXPECT_EQ(message("shade.kd=1,2"),
              "--set shade.kd=1,2: node \"shade\" (blinn_phong): input \"kd\" expects vec3 (3 numbers, "
              "comma-separated), got \"1,2\"");
    EXPECT_NE(message("shade.shininess=lots").find("expects float (one number), got \"lots\""), std::string::npos);
    EXPECT_NE(message("shade.shininess=1e40").find("expects float"), std::string::npos) << "beyond a 32-bit float";
    EXPECT_NE(message("nope.kd=1").find("no node \"nope\" in this graph (nodes: uv, n, bump, shade, out)"),
              std::string::npos);
    EXPECT_NE(
        message("shade.kdd=1").find("has no input or setting \"kdd\" (it has: kd, ks, shininess, ambient, normal, environment)"),
        std::string::npos);
    EXPECT_NE(message("shade.normal=0,0,1").find("is linked to \"bump.normal\"; --set replaces values, not links"),
              std::string::npos);
}

}  // namespace
