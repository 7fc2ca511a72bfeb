// Node groups in the model: the file shape, the version rule, instance types, and validation
// across group boundaries (every problem named through the instances that reach it).
#include <algorithm>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "graph/groups.h"
#include "graph/json_io.h"
#include "graph/validate.h"
#include "tests/support/test_paths.h"

namespace {

using namespace graph;

// A version 2 graph of `groups` (the JSON object's members) and `nodes` (the array's elements).
LoadResult grouped(const std::string& groups, const std::string& nodes, int version = 2) {
    return parseGraph(R"({"format": "shadegraph", "version": )" + std::to_string(version) + R"(, "groups": {)" + groups +
                      R"(}, "nodes": [)" + nodes + "]}");
}

// A group "skin": noise at the instance's scale, one output.
const std::string kSkin = R"("skin": {
    "inputs": [{"name": "scale", "type": "float", "default": 40, "ui": {"min": 1, "max": 200}}],
    "outputs": [{"name": "value", "type": "float"}],
    "nodes": [{"id": "in", "type": "group_input"},
              {"id": "n", "type": "noise", "inputs": {"scale": {"link": "in.scale"}}},
              {"id": "out", "type": "group_output", "inputs": {"value": {"link": "n.value"}}}]})";

const std::string kSkinUser = R"({"id": "s", "type": "skin", "inputs": {"scale": 60}},
    {"id": "out", "type": "output", "inputs": {"color": {"link": "s.value"}}})";

std::vector<Diagnostic> problems(const LoadResult& r) {
    EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
    return validateGraph(r.graph, NodeRegistry::builtin(), nullptr, false);
}

// The first error whose message holds `text`, or nullptr.
const Diagnostic* findMessage(const std::vector<Diagnostic>& ds, const std::string& text) {
    for (const Diagnostic& d : ds)
        if (d.message.find(text) != std::string::npos) return &d;
    return nullptr;
}

std::string all(const std::vector<Diagnostic>& ds) {
    std::string out;
    for (const Diagnostic& d : ds) out += d.format() + "\n";
    return out;
}

TEST(Groups, TheExampleRoundTripsByteForByteAndValidates) {
    const auto path = testing_support::examplesDir() / "grouped_orange.json";
    const LoadResult r = loadGraphFile(path);
    ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
    ASSERT_EQ(r.graph.groups.size(), 1u);
    const Group& skin = r.graph.groups[0];
    EXPECT_EQ(skin.name, "orange_skin");
    EXPECT_EQ(skin.category, "Normals");
    ASSERT_EQ(skin.inputs.size(), 2u);
    EXPECT_EQ(skin.inputs[0].name, "scale");
    EXPECT_EQ(skin.inputs[0].defaultValue, Value::scalar(40));
    EXPECT_EQ(skin.inputs[0].max, 200.0);
    EXPECT_EQ(skin.outputs[0].type, ValueType::Vec3);
    EXPECT_EQ(skin.nodes.size(), 5u);
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(serializeGraph(r.graph), text);
    EXPECT_EQ(all(validateGraph(r.graph, NodeRegistry::builtin())), "");
}

TEST(Groups, AGroupNeedsVersionTwoAndKeepsAFileThere) {
    const LoadResult old = grouped(kSkin, kSkinUser, 1);
    const Diagnostic* d = findMessage(old.diagnostics, "needs format version 2");
    ASSERT_TRUE(d);
    EXPECT_EQ(d->field, "groups");
    const LoadResult r = grouped(kSkin, kSkinUser);
    std::string feature;
    EXPECT_EQ(formatVersionNeeded(r.graph, &feature), 2);
    EXPECT_EQ(feature, "groups");
}

TEST(Groups, InstancesTakeTheInterfaceAsTheirPorts) {
    const LoadResult r = grouped(kSkin, kSkinUser);
    GraphTyping typing;
    EXPECT_EQ(all(validateGraph(r.graph, NodeRegistry::builtin(), &typing, false)), "");
    ASSERT_TRUE(typing.types);
    const NodeDefinition* def = typing.definitions[0];
    ASSERT_TRUE(def);
    EXPECT_EQ(def->groupRole, NodeDefinition::GroupRole::Instance);
    ASSERT_EQ(def->inputs.size(), 1u);
    EXPECT_EQ(def->inputs[0].name, "scale");
    EXPECT_EQ(def->inputs[0].min, 1.0);
    EXPECT_EQ(typing.find("s")->outputs[0], ValueType::Float);
    // The built-in types are all still there, and the group's with them.
    const auto types = registryWithGroups(r.graph, NodeRegistry::builtin());
    EXPECT_TRUE(types->find("noise"));
    const auto names = types->typeNames();
    EXPECT_NE(std::find(names.begin(), names.end(), "skin"), names.end());
    EXPECT_EQ(names.size(), NodeRegistry::builtin().typeNames().size() + 1);
    EXPECT_EQ(types->everyDefinition().size(), NodeRegistry::builtin().all().size() + 1);
}

TEST(Groups, AGraphRegistryFromAnEarlierRevisionIsLookedThrough) {
    LoadResult r = grouped(kSkin, kSkinUser);
    const auto earlier = registryWithGroups(r.graph, NodeRegistry::builtin());
    r.graph.groups[0].inputs[0].name = "size";  // the interface changes
    r.graph.nodes[0].inputs.clear();
    const auto now = registryWithGroups(r.graph, *earlier);
    EXPECT_EQ(&withoutGroups(*now), &NodeRegistry::builtin());
    EXPECT_EQ(now->find("skin")->inputs[0].name, "size");
    const auto ds = validateGraph(r.graph, *earlier, nullptr, false);
    EXPECT_FALSE(findMessage(ds, "built-in")) << all(ds);
    EXPECT_TRUE(findMessage(ds, "unknown output \"scale\"")) << "the group's own nodes see the new interface: " << all(ds);
    r.graph.groups.clear();
    r.graph.nodes[0].type = "noise";
    r.graph.nodes[1].setInput("color", Link{"s", "value"});
    EXPECT_EQ(all(validateGraph(r.graph, *earlier, nullptr, false)), "") << "no stale instance types without groups";
}

TEST(Groups, AProblemInsideAGroupIsNamedThroughItsInstance) {
    const std::string skin = R"("skin": {
        "inputs": [{"name": "scale", "type": "float"}],
        "outputs": [{"name": "value", "type": "float"}],
        "nodes": [{"id": "in", "type": "group_input"},
                  {"id": "n", "type": "noise", "inputs": {"scael": {"link": "in.scale"}}},
                  {"id": "out", "type": "group_output", "inputs": {"value": {"link": "n.value"}}}]})";
    const auto ds = problems(grouped(skin, kSkinUser));
    const Diagnostic* d = findMessage(ds, "unknown input \"scael\"");
    ASSERT_TRUE(d) << all(ds);
    EXPECT_EQ(d->node, "s/n");
    EXPECT_EQ(d->field, "scael");
    EXPECT_EQ(d->path, "/groups/skin/nodes/1/inputs/scael");
    EXPECT_NE(d->message.find("in group \"skin\" (at \"s\")"), std::string::npos) << d->message;
}

TEST(Groups, NestedGroupsAreNamedOuterInstanceFirst) {
    const std::string groups = kSkin + R"(, "rind": {
        "outputs": [{"name": "value", "type": "vec3"}],
        "nodes": [{"id": "inner", "type": "skin", "inputs": {"scale": "big"}},
                  {"id": "out", "type": "group_output", "inputs": {"value": {"link": "inner.value"}}}]})";
    const LoadResult r = grouped(groups, R"({"id": "r", "type": "rind"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "r.value"}}})");
    // "big" is not a value: a load error, in the group's node.
    const Diagnostic* d = findMessage(r.diagnostics, "input \"scale\" must be");
    ASSERT_TRUE(d) << all(r.diagnostics);
    EXPECT_EQ(d->path, "/groups/rind/nodes/0/inputs/scale");
    const LoadResult fixed = grouped(groups.substr(0, groups.find("\"big\"")) + "3" + groups.substr(groups.find("\"big\"") + 5),
                                     R"({"id": "r", "type": "rind"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "r.value"}}})");
    EXPECT_EQ(all(problems(fixed)), "");
    EXPECT_EQ(groupPaths(fixed.graph).at("skin"), "r/inner");
    EXPECT_EQ(groupPaths(fixed.graph).at("rind"), "r");
}

TEST(Groups, AGroupThatUsesItselfNamesTheChain) {
    const std::string groups = R"("a": {"outputs": [{"name": "v", "type": "float"}],
            "nodes": [{"id": "x", "type": "b"}, {"id": "out", "type": "group_output", "inputs": {"v": {"link": "x.v"}}}]},
        "b": {"outputs": [{"name": "v", "type": "float"}],
            "nodes": [{"id": "y", "type": "a"}, {"id": "out", "type": "group_output", "inputs": {"v": {"link": "y.v"}}}]})";
    const auto ds = problems(grouped(groups, R"({"id": "g", "type": "a"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "g.v"}}})"));
    const Diagnostic* d = findMessage(ds, "uses itself");
    ASSERT_TRUE(d) << all(ds);
    EXPECT_NE(d->message.find("\"a\" -> \"b\" -> \"a\""), std::string::npos) << d->message;
    EXPECT_EQ(std::count_if(ds.begin(), ds.end(), [](const Diagnostic& x) { return x.message.find("uses itself") != std::string::npos; }), 1)
        << "one cycle, one error: " << all(ds);
    // Directly, too.
    const std::string self = R"("a": {"outputs": [{"name": "v", "type": "float"}],
            "nodes": [{"id": "x", "type": "a"}, {"id": "out", "type": "group_output", "inputs": {"v": {"link": "x.v"}}}]})";
    const auto direct = problems(grouped(self, R"({"id": "out", "type": "output"})"));
    ASSERT_TRUE(findMessage(direct, "\"a\" -> \"a\"")) << all(direct);
}

TEST(Groups, BoundaryProblemsAreClearErrors) {
    struct Case {
        std::string groups, nodes, message, node;
    };
    const std::string user = R"({"id": "g", "type": "grp"}, {"id": "out", "type": "output"})";
    const std::vector<Case> cases = {
        {R"("noise": {"nodes": []})", R"({"id": "out", "type": "output"})", "has the name of a built-in node type", "noise"},
        {R"("grp": {"outputs": [{"name": "v", "type": "float"}], "nodes": []})", user, "has no group_output node", "g"},
        {R"("grp": {"nodes": [{"id": "o1", "type": "group_output"}, {"id": "o2", "type": "group_output"}]})", user,
         "a second group_output", "g/o2"},
        {R"("grp": {"nodes": [{"id": "o", "type": "group_output"}, {"id": "x", "type": "output"}]})", user,
         "belongs to the graph, not inside a group", "g/x"},
        // A vec3 into an interface output of type float.
        {R"("grp": {"outputs": [{"name": "v", "type": "float"}],
                    "nodes": [{"id": "c", "type": "normal"}, {"id": "o", "type": "group_output", "inputs": {"v": {"link": "c.value"}}}]})",
         user, "expects float, got vec3", "g/o"},
        // An instance input the interface lacks.
        {R"("grp": {"inputs": [{"name": "a", "type": "float"}], "nodes": [{"id": "o", "type": "group_output"}]})",
         R"({"id": "g", "type": "grp", "inputs": {"b": 1}}, {"id": "out", "type": "output"})", "unknown input \"b\"", "g"},
        // An instance output the interface lacks.
        {R"("grp": {"nodes": [{"id": "o", "type": "group_output"}]})",
         R"({"id": "g", "type": "grp"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "g.v"}}})",
         "unknown output \"v\"", "out"},
        // The group's input read where the interface lacks it.
        {R"("grp": {"outputs": [{"name": "v", "type": "float"}],
                    "nodes": [{"id": "i", "type": "group_input"}, {"id": "o", "type": "group_output", "inputs": {"v": {"link": "i.nope"}}}]})",
         user, "unknown output \"nope\"", "g/o"},
        {"", R"({"id": "i", "type": "group_input"}, {"id": "out", "type": "output"})", "belongs inside a group", "i"},
    };
    for (const Case& c : cases) {
        const auto ds = problems(grouped(c.groups, c.nodes));
        const Diagnostic* d = findMessage(ds, c.message);
        ASSERT_TRUE(d) << c.groups << "\n" << all(ds);
        EXPECT_EQ(d->node, c.node) << d->format();
        EXPECT_EQ(d->severity, Severity::Error);
    }
}

TEST(Groups, ALinkIntoAnInputThatAFunctionInputSamplesIsAWarning) {
    const std::string groups = R"("bumpy": {
        "inputs": [{"name": "uv", "type": "vec2"}, {"name": "k", "type": "float"}],
        "outputs": [{"name": "normal", "type": "vec3"}],
        "nodes": [{"id": "in", "type": "group_input"},
                  {"id": "n", "type": "noise", "inputs": {"uv": {"link": "in.uv"}, "scale": {"link": "in.k"}}},
                  {"id": "b", "type": "bump", "inputs": {"height": {"link": "n.value"}}},
                  {"id": "o", "type": "group_output", "inputs": {"normal": {"link": "b.normal"}}}]})";
    const auto ds = problems(grouped(groups, R"({"id": "t", "type": "uv_transform"}, {"id": "c", "type": "constant"},
        {"id": "g", "type": "bumpy", "inputs": {"uv": {"link": "t.uv"}, "k": {"link": "c.value"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "g.normal"}}})"));
    const Diagnostic* d = findMessage(ds, "is sampled by a function input");
    ASSERT_TRUE(d) << all(ds);
    EXPECT_EQ(d->severity, Severity::Warning);
    EXPECT_EQ(d->node, "g");
    EXPECT_EQ(d->path, "/nodes/2/inputs/uv");
    const auto constants = problems(grouped(groups, R"({"id": "g", "type": "bumpy", "inputs": {"uv": [1, 2], "k": 3}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "g.normal"}}})"));
    EXPECT_FALSE(findMessage(constants, "is sampled")) << "a constant is the same at every sample";
}

// Nested (a group made inside a group): the inner instance's input comes through the outer
// group's group_input, which is no outside value yet; the warning is on the outer instance, where
// a value from outside is linked into what the inner function input samples.
TEST(Groups, ASampledInputPassedThroughAnOuterGroupIsWarnedAtTheOuterInstance) {
    const std::string groups = R"("bumpy": {
        "inputs": [{"name": "uv", "type": "vec2"}],
        "outputs": [{"name": "normal", "type": "vec3"}],
        "nodes": [{"id": "in", "type": "group_input"},
                  {"id": "n", "type": "noise", "inputs": {"uv": {"link": "in.uv"}}},
                  {"id": "b", "type": "bump", "inputs": {"height": {"link": "n.value"}}},
                  {"id": "o", "type": "group_output", "inputs": {"normal": {"link": "b.normal"}}}]},
      "outer": {
        "inputs": [{"name": "coords", "type": "vec2"}],
        "outputs": [{"name": "normal", "type": "vec3"}],
        "nodes": [{"id": "in", "type": "group_input"},
                  {"id": "x", "type": "bumpy", "inputs": {"uv": {"link": "in.coords"}}},
                  {"id": "o", "type": "group_output", "inputs": {"normal": {"link": "x.normal"}}}]})";
    const auto linked = problems(grouped(groups, R"({"id": "t", "type": "uv_transform"},
        {"id": "g", "type": "outer", "inputs": {"coords": {"link": "t.uv"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "g.normal"}}})"));
    const Diagnostic* d = findMessage(linked, "is sampled by a function input");
    ASSERT_TRUE(d) << all(linked);
    EXPECT_EQ(d->node, "g") << d->format();
    EXPECT_EQ(d->field, "coords");
    size_t warnings = 0;
    for (const Diagnostic& w : linked) warnings += w.message.find("is sampled") != std::string::npos;
    EXPECT_EQ(warnings, 1u) << "none inside, at g/x: " << all(linked);
    const auto constant = problems(grouped(groups, R"({"id": "g", "type": "outer", "inputs": {"coords": [0.5, 0.5]}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "g.normal"}}})"));
    EXPECT_FALSE(findMessage(constant, "is sampled")) << all(constant);
}

TEST(Groups, NestingDeeperThan64IsAnErrorNotADeepRecursion) {
    // g0 uses g1 uses ... g69, in an order that a search from the first group would not see whole.
    std::string groups;
    for (int k = 69; k >= 0; --k) {
        const std::string inner = k == 69 ? R"({"id": "o", "type": "group_output"})"
                                          : R"({"id": "x", "type": "g)" + std::to_string(k + 1) + R"("}, {"id": "o", "type": "group_output"})";
        groups += (groups.empty() ? "" : ", ") + std::string("\"g") + std::to_string(k) + R"(": {"nodes": [)" + inner + "]}";
    }
    const auto ds = problems(grouped(groups, R"({"id": "top", "type": "g0"}, {"id": "out", "type": "output"})"));
    const Diagnostic* d = findMessage(ds, "more than 64 deep");
    ASSERT_TRUE(d) << all(ds);
    EXPECT_EQ(std::count_if(ds.begin(), ds.end(), [](const Diagnostic& x) { return x.message.find("deep") != std::string::npos; }), 1);
}

TEST(Groups, BadInterfacesAreLoadErrorsAtTheirPath) {
    struct Case {
        std::string groups, path;
    };
    const std::vector<Case> cases = {
        {R"("g": {"inputs": [{"name": "a", "type": "T"}], "nodes": []})", "/groups/g/inputs/0/type"},
        {R"("g": {"inputs": [{"name": "a", "type": "vec3", "default": 1}], "nodes": []})", "/groups/g/inputs/0/default"},
        {R"("g": {"inputs": [{"name": "a", "type": "float"}, {"name": "a", "type": "float"}], "nodes": []})",
         "/groups/g/inputs/1/name"},
        {R"("g": {"outputs": [{"type": "float"}], "nodes": []})", "/groups/g/outputs/0/name"},
        {R"("g": {"inputs": [{"name": "a", "type": "float", "ui": {"min": "low"}}], "nodes": []})", "/groups/g/inputs/0/ui/min"},
        {R"("g": {"nodes": {}})", "/groups/g/nodes"},
        {R"("g": {"nodes": [], "colour": 1})", "/groups/g/colour"},
        {R"("a.b": {"nodes": []})", "/groups/a.b"},
        {R"("g": {"inputs": [{"name": "a", "type": "float", "default": 1e39}], "nodes": []})", "/groups/g/inputs/0/default"},
    };
    for (const Case& c : cases) {
        const LoadResult r = grouped(c.groups, R"({"id": "out", "type": "output"})");
        ASSERT_FALSE(r.ok()) << c.groups;
        bool found = false;
        for (const Diagnostic& d : r.diagnostics) found = found || d.path == c.path;
        EXPECT_TRUE(found) << c.groups << "\n" << all(r.diagnostics);
    }
    const LoadResult notObject = parseGraph(R"({"format": "shadegraph", "version": 2, "groups": [], "nodes": []})");
    ASSERT_FALSE(notObject.ok());
}

}  // namespace
