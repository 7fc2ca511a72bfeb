// Ctrl+G and Alt+G as commands: grouping a selection makes the interface from the links that cross
// it, ungrouping puts the nodes back linked as the instance was; each is one undo step.
#include <gtest/gtest.h>

#include "graph/group_edit.h"
#include "graph/groups.h"
#include "graph/json_io.h"
#include "graph/validate.h"
#include "tests/support/test_paths.h"

namespace {

using namespace graph;

Graph example(const std::string& name) {
    LoadResult r = loadGraphFile(testing_support::examplesDir() / name);
    EXPECT_TRUE(r.ok());
    return r.graph;
}

std::string problems(const Graph& g) {
    std::string out;
    for (const Diagnostic& d : validateGraph(g, NodeRegistry::builtin(), nullptr, false)) out += d.format() + "\n";
    return out;
}

TEST(GroupEdit, GroupingASelectionMakesTheInterfaceFromTheLinksThatCrossIt) {
    Graph g = example("bumpy_orange.json");
    const std::string before = serializeGraph(g);
    std::string name, instance, error;
    std::vector<std::string> grouped;
    CommandPtr command = groupNodes(g, NodeRegistry::builtin(), {"bump", "n"}, &name, &instance, &error, &grouped);
    ASSERT_TRUE(command) << error;
    // uv feeds bump's height (through n): it is evaluated at the height's offset coordinates only
    // inside the group, so it joins.
    EXPECT_EQ(grouped, (std::vector<std::string>{"bump", "n", "uv"}));
    EXPECT_EQ(name, "group");
    EXPECT_EQ(instance, "group");
    History history;
    history.execute(g, std::move(command));
    EXPECT_EQ(problems(g), "");
    ASSERT_EQ(g.groups.size(), 1u);
    const Group& group = g.groups[0];
    EXPECT_TRUE(group.inputs.empty()) << "no link comes in";
    ASSERT_EQ(group.outputs.size(), 1u);
    EXPECT_EQ(group.outputs[0].name, "normal");
    EXPECT_EQ(group.outputs[0].type, ValueType::Vec3);
    const Node* inst = g.find(instance);
    ASSERT_TRUE(inst);
    EXPECT_EQ(inst->type, "group");
    EXPECT_EQ(*asLink(*g.find("shade")->input("normal")), (Link{"group", "normal"}));
    EXPECT_FALSE(g.find("n")) << "the selection moved into the group";
    // Inside: the selection, its constants kept, its outside links through group_input.
    const auto inner = [&](const std::string& id) -> const Node* {
        for (const Node& n : group.nodes)
            if (n.id == id) return &n;
        return nullptr;
    };
    ASSERT_TRUE(inner("uv") && inner("n") && inner("bump") && inner("group_input") && inner("group_output"));
    EXPECT_EQ(*asConstant(*inner("n")->input("scale")), Value::scalar(40));
    EXPECT_EQ(*asLink(*inner("n")->input("uv")), (Link{"uv", "uv"}));
    EXPECT_EQ(*asLink(*inner("group_output")->input("normal")), (Link{"bump", "normal"}));
    EXPECT_EQ(formatVersionNeeded(g), 2);
    ASSERT_TRUE(history.undo(g));
    EXPECT_EQ(serializeGraph(g), before) << "one undo step puts it all back";
    ASSERT_TRUE(history.redo(g));
    EXPECT_EQ(problems(g), "");
}

TEST(GroupEdit, ALinkIntoTheSelectionBecomesAnInterfaceInputOfItsSourcesType) {
    Graph g = example("bumpy_orange.json");
    std::string error;
    CommandPtr command = groupNodes(g, NodeRegistry::builtin(), {"shade"}, nullptr, nullptr, &error);
    ASSERT_TRUE(command) << error;
    command->apply(g);
    EXPECT_EQ(problems(g), "");
    ASSERT_EQ(g.groups[0].inputs.size(), 1u);
    EXPECT_EQ(g.groups[0].inputs[0].name, "normal");
    EXPECT_EQ(g.groups[0].inputs[0].type, ValueType::Vec3);
    EXPECT_EQ(*asLink(*g.find("group")->input("normal")), (Link{"bump", "normal"}));
    EXPECT_EQ(g.groups[0].outputs[0].name, "color");
}

TEST(GroupEdit, OneSourceFeedingTwoInputsIsOneInterfaceInput) {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "c", "type": "constant", "inputs": {"value": 0.5}},
        {"id": "a", "type": "add", "inputs": {"a": {"link": "c.value"}, "b": {"link": "c.value"}}},
        {"id": "m", "type": "multiply", "inputs": {"a": {"link": "a.value"}, "b": {"link": "c.value"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "m.value"}, "alpha": {"link": "a.value"}}}]})");
    ASSERT_TRUE(r.ok());
    Graph g = r.graph;
    std::string error;
    CommandPtr command = groupNodes(g, NodeRegistry::builtin(), {"a", "m"}, nullptr, nullptr, &error);
    ASSERT_TRUE(command) << error;
    command->apply(g);
    EXPECT_EQ(problems(g), "");
    ASSERT_EQ(g.groups[0].inputs.size(), 1u) << "c.value crosses once";
    ASSERT_EQ(g.groups[0].outputs.size(), 2u) << "m.value and a.value are both read outside";
    EXPECT_EQ(g.groups[0].outputs[0].name, "value");
    EXPECT_EQ(g.groups[0].outputs[1].name, "value_2");
}

TEST(GroupEdit, UngroupingPutsTheNodesBackAndDropsAGroupNoLongerUsed) {
    Graph g = example("grouped_orange.json");
    std::vector<std::string> added;
    std::string error;
    CommandPtr first = ungroupNode(g, "coarse", &added, &error);
    ASSERT_TRUE(first) << error;
    first->apply(g);
    EXPECT_EQ(problems(g), "");
    EXPECT_EQ(added, (std::vector<std::string>{"uv", "n", "b"}));
    EXPECT_FALSE(g.find("coarse"));
    EXPECT_EQ(*asConstant(*g.find("n")->input("scale")), Value::scalar(8)) << "the instance's value";
    EXPECT_EQ(*asConstant(*g.find("b")->input("strength")), Value::scalar(0.02));
    EXPECT_EQ(*asLink(*g.find("both")->input("a")), (Link{"b", "normal"}));
    EXPECT_EQ(g.groups.size(), 1u) << "\"fine\" still uses it";
    added.clear();
    CommandPtr second = ungroupNode(g, "fine", &added, &error);
    ASSERT_TRUE(second) << error;
    second->apply(g);
    EXPECT_EQ(problems(g), "");
    EXPECT_EQ(added, (std::vector<std::string>{"uv_2", "n_2", "b_2"})) << "ids made unique";
    EXPECT_EQ(*asLink(*g.find("n_2")->input("uv")), (Link{"uv_2", "uv"}));
    EXPECT_TRUE(g.groups.empty());
    EXPECT_EQ(formatVersionNeeded(g), 1) << "no group left: a version 1 file again";
}

TEST(GroupEdit, AnInterfaceEditIsFollowedByInstancesLinksAndTheGroupsNodes) {
    Graph g = example("grouped_orange.json");
    const Group& before = *g.findGroup("orange_skin");
    // Rename "scale" to "size", drop "strength", add "tint" (vec3); rename output "normal" to "n".
    std::vector<GroupPort> inputs = {before.inputs[0], GroupPort{}};
    inputs[0].name = "size";
    inputs[1].name = "tint";
    inputs[1].type = ValueType::Vec3;
    inputs[1].defaultValue = Value::vec({1, 1, 1});
    std::vector<GroupPort> outputs = before.outputs;
    outputs[0].name = "n";
    std::string error;
    CommandPtr edit = editGroupInterface(g, "orange_skin", inputs, outputs, {"scale", ""}, {"normal"}, &error);
    ASSERT_TRUE(edit) << error;
    const std::string text = serializeGraph(g);
    History history;
    history.execute(g, std::move(edit));
    EXPECT_EQ(problems(g), "");
    const Node& coarse = *g.find("coarse");
    EXPECT_EQ(*asConstant(*coarse.input("size")), Value::scalar(8)) << "the instance's value follows the rename";
    EXPECT_FALSE(coarse.input("strength")) << "a removed socket's value goes";
    EXPECT_EQ(*asLink(*g.find("both")->input("a")), (Link{"coarse", "n"}));
    const Group& after = *g.findGroup("orange_skin");
    for (const Node& n : after.nodes) {
        if (n.id == "n") {
            EXPECT_EQ(*asLink(*n.input("scale")), (Link{"in", "size"}));
        } else if (n.id == "b") {
            EXPECT_FALSE(n.input("strength")) << "the removed socket's link inside goes";
        } else if (n.id == "out") {
            EXPECT_TRUE(n.input("n") && !n.input("normal"));
        }
    }
    ASSERT_TRUE(history.undo(g));
    EXPECT_EQ(serializeGraph(g), text);
    // A type change drops an instance constant of the old shape; two sockets of one name are refused.
    std::vector<GroupPort> vec2 = before.inputs;
    vec2[0].type = ValueType::Vec2;
    vec2[0].defaultValue = Value::vec({1, 1});
    CommandPtr retype = editGroupInterface(g, "orange_skin", vec2, before.outputs, {"scale", "strength"}, {"normal"}, &error);
    ASSERT_TRUE(retype) << error;
    retype->apply(g);
    EXPECT_FALSE(g.find("coarse")->input("scale"));
    EXPECT_NE(problems(g).find("expects float, got vec2"), std::string::npos) << "inside, the type mismatch is said";
    std::vector<GroupPort> twice = {before.inputs[0], before.inputs[0]};
    EXPECT_FALSE(editGroupInterface(g, "orange_skin", twice, before.outputs, {"scale", ""}, {"normal"}, &error));
    EXPECT_NE(error.find("two sockets"), std::string::npos);
}

TEST(GroupEdit, AnInputPassedStraightToAnOutputFollowsItsRename) {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 2, "groups": {"pass": {
        "inputs": [{"name": "x", "type": "float"}], "outputs": [{"name": "y", "type": "float"}],
        "nodes": [{"id": "in", "type": "group_input"}, {"id": "o", "type": "group_output", "inputs": {"y": {"link": "in.x"}}}]}},
        "nodes": [{"id": "p", "type": "pass", "inputs": {"x": 0.5}}, {"id": "out", "type": "output", "inputs": {"alpha": {"link": "p.y"}}}]})");
    ASSERT_TRUE(r.ok());
    Graph g = r.graph;
    GroupPort x = g.groups[0].inputs[0];
    x.name = "z";
    std::string error;
    CommandPtr edit = editGroupInterface(g, "pass", {x}, g.groups[0].outputs, {"x"}, {"y"}, &error);
    ASSERT_TRUE(edit) << error;
    edit->apply(g);
    EXPECT_EQ(problems(g), "");
    EXPECT_EQ(*asLink(*g.groups[0].nodes[1].input("y")), (Link{"in", "z"}));
    x.name = "a.b";
    EXPECT_FALSE(editGroupInterface(g, "pass", {x}, g.groups[0].outputs, {"z"}, {"y"}, &error)) << "a dot would split links";
}

TEST(GroupEdit, WhatCannotBeGroupedOrUngroupedSaysWhy) {
    const Graph g = example("bumpy_orange.json");
    std::string error;
    EXPECT_FALSE(groupNodes(g, NodeRegistry::builtin(), {}, nullptr, nullptr, &error));
    EXPECT_NE(error.find("select"), std::string::npos);
    EXPECT_FALSE(groupNodes(g, NodeRegistry::builtin(), {"shade", "out"}, nullptr, nullptr, &error));
    EXPECT_NE(error.find("output node"), std::string::npos) << error;
    EXPECT_FALSE(groupNodes(g, NodeRegistry::builtin(), {"ghost"}, nullptr, nullptr, &error));
    EXPECT_FALSE(ungroupNode(g, "shade", nullptr, &error));
    EXPECT_NE(error.find("not a group instance"), std::string::npos) << error;
}

// Ctrl+G and Alt+G inside a group (withinGroup): the new group's instance among the group's nodes,
// what came through group_input an input of the new group (it stays outside), one undo step; the
// graph's own nodes untouched; ungrouping inside puts the nodes back.
TEST(GroupEdit, GroupingAndUngroupingInsideAGroup) {
    Graph g = example("grouped_orange.json");
    const std::string before = serializeGraph(g);
    const auto types = registryWithGroups(g, NodeRegistry::builtin());
    const NodeRegistry scopeTypes = bodyRegistry(*g.findGroup("orange_skin"), *types);
    std::string name, instance, error;
    std::vector<std::string> grouped;
    CommandPtr command = withinGroup(
        g, "orange_skin",
        [&](const Graph& body) { return groupNodes(body, scopeTypes, {"b"}, &name, &instance, &error, &grouped); }, &error);
    ASSERT_TRUE(command) << error;
    EXPECT_EQ(grouped, (std::vector<std::string>{"b", "n", "uv"})) << "bump's height's nodes join; group_input does not";
    History history;
    history.execute(g, std::move(command));
    EXPECT_EQ(problems(g), "");
    const Group& skin = *g.findGroup("orange_skin");
    const Group* inner = g.findGroup(name);
    ASSERT_TRUE(inner);
    std::vector<std::string> ids;
    for (const Node& n : skin.nodes) ids.push_back(n.id);
    EXPECT_EQ(ids, (std::vector<std::string>{"in", instance, "out"}));
    std::vector<std::string> inputs;
    for (const GroupPort& p : inner->inputs) inputs.push_back(p.name);
    EXPECT_EQ(inputs, (std::vector<std::string>{"scale", "strength"})) << "the skin's inputs, through its group_input";
    ASSERT_TRUE(g.find("coarse") && g.find("fine"));
    EXPECT_EQ(g.find("coarse")->type, "orange_skin") << "the graph's own nodes stay";
    EXPECT_NE(serializeGraph(g).find("\"" + name + "\": {"), std::string::npos) << "saved with the file";

    std::vector<std::string> added;
    CommandPtr ungroup = withinGroup(
        g, "orange_skin", [&](const Graph& body) { return ungroupNode(body, instance, &added, &error); }, &error);
    ASSERT_TRUE(ungroup) << error;
    history.execute(g, std::move(ungroup));
    EXPECT_EQ(problems(g), "");
    EXPECT_FALSE(g.findGroup(name)) << "no instance uses it any more";
    EXPECT_EQ(g.findGroup("orange_skin")->nodes.size(), 5u);
    ASSERT_TRUE(history.undo(g));
    ASSERT_TRUE(history.undo(g));
    EXPECT_EQ(serializeGraph(g), before) << "each one undo step";
    EXPECT_FALSE(withinGroup(g, "nope", [&](const Graph& body) { return ungroupNode(body, "x", &added, &error); }, &error));
    EXPECT_FALSE(withinGroup(g, "orange_skin", [&](const Graph& body) { return groupNodes(body, scopeTypes, {"in"}, &name, &instance, &error); },
                             &error));
    EXPECT_NE(error.find("group_input"), std::string::npos) << error;
}

// What the editor previews inside a group: the instances along the path dissolved, each of the
// innermost group's nodes mapped to its copy; a missing or muted instance on the path refused.
TEST(GroupEdit, DissolvedAlongAPathMapsTheInnermostGroupsNodes) {
    Graph g = example("grouped_orange.json");
    std::map<std::string, std::string> inner;
    std::string error;
    const std::optional<Graph> flat = dissolvedAlong(g, {"fine"}, &inner, &error);
    ASSERT_TRUE(flat) << error;
    EXPECT_EQ(problems(*flat), "");
    EXPECT_EQ(inner.size(), 3u) << "uv, n and b; not the boundary";
    for (const auto& [id, copy] : inner) EXPECT_TRUE(flat->find(copy)) << id << " -> " << copy;
    EXPECT_FALSE(flat->find("fine")) << "the instance is dissolved";
    ASSERT_TRUE(flat->find("coarse")) << "the other instance stays";
    EXPECT_EQ(asConstant(*flat->find(inner.at("n"))->input("scale"))->v[0], 60.0) << "with this instance's values";
    // Nested: into a group made inside orange_skin, through the coarse instance.
    const auto types = registryWithGroups(g, NodeRegistry::builtin());
    const NodeRegistry scopeTypes = bodyRegistry(*g.findGroup("orange_skin"), *types);
    std::string name, instance;
    CommandPtr command = withinGroup(
        g, "orange_skin", [&](const Graph& body) { return groupNodes(body, scopeTypes, {"n"}, &name, &instance, &error); }, &error);
    ASSERT_TRUE(command) << error;
    command->apply(g);
    const std::optional<Graph> deep = dissolvedAlong(g, {"coarse", instance}, &inner, &error);
    ASSERT_TRUE(deep) << error;
    ASSERT_EQ(inner.count("n"), 1u);
    EXPECT_EQ(asConstant(*deep->find(inner.at("n"))->input("scale"))->v[0], 8.0) << "coarse's scale, through two boundaries";
    EXPECT_EQ(problems(*deep), "");
    EXPECT_FALSE(dissolvedAlong(g, {"nope"}, &inner, &error));
    EXPECT_NE(error.find("\"nope\""), std::string::npos);
    g.find("coarse")->mute = true;
    EXPECT_FALSE(dissolvedAlong(g, {"coarse"}, &inner, &error));
    EXPECT_NE(error.find("muted"), std::string::npos);
}

}  // namespace
