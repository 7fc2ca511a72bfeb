// A grouped graph renders the pixels of its flattened form: the group's nodes written out once per
// instance by hand, independently of the code generator's functions.
#include <gtest/gtest.h>

#include "graph/group_edit.h"
#include "graph/groups.h"
#include "graph/json_io.h"
#include "tests/render/gl_fixture.h"
#include "tests/render/graph_render.h"
#include "tests/support/test_paths.h"

namespace {

class Groups : public rendertest::GlTest {};

// Channel by channel within `tolerance` (linear light); a function call may round differently.
void expectSameImage(const render::Image& a, const render::Image& b, float tolerance) {
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    size_t differing = 0;
    float worst = 0.0f;
    for (size_t k = 0; k < a.pixels.size(); ++k) {
        const float d = std::abs(a.pixels[k] - b.pixels[k]);
        worst = std::max(worst, d);
        differing += d > tolerance;
    }
    EXPECT_EQ(differing, 0u) << "worst difference " << worst;
}

graph::Graph loadExample(const std::string& name) {
    graph::LoadResult r = graph::loadGraphFile(testing_support::examplesDir() / name);
    EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
    return r.graph;
}

// The grouped orange's two skins, each instance's nodes written out with its values.
const char* kFlattenedOrange = R"(
    {"id": "coarse_uv", "type": "uv_transform", "inputs": {"scale": [2, 1]}},
    {"id": "coarse_n", "type": "noise", "inputs": {"uv": {"link": "coarse_uv.uv"}, "scale": 8}},
    {"id": "coarse_b", "type": "bump", "inputs": {"height": {"link": "coarse_n.value"}, "strength": 0.02}},
    {"id": "fine_uv", "type": "uv_transform", "inputs": {"scale": [2, 1]}},
    {"id": "fine_n", "type": "noise", "inputs": {"uv": {"link": "fine_uv.uv"}, "scale": 60}},
    {"id": "fine_b", "type": "bump", "inputs": {"height": {"link": "fine_n.value"}, "strength": 0.006}},
    {"id": "both", "type": "add", "inputs": {"a": {"link": "coarse_b.normal"}, "b": {"link": "fine_b.normal"}}},
    {"id": "unit", "type": "normalize", "inputs": {"x": {"link": "both.value"}}},
    {"id": "shade", "type": "blinn_phong",
     "inputs": {"kd": [1, 0.45, 0], "ks": [0.3, 0.3, 0.3], "shininess": 40, "normal": {"link": "unit.value"}}},
    {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})";

TEST_F(Groups, TheGroupedOrangeRendersAsItsFlattenedForm) {
    const graph::Graph grouped = loadExample("grouped_orange.json");
    graph::Graph flat = rendertest::graphFrom(kFlattenedOrange);
    flat.preview = grouped.preview;
    const auto a = rendertest::renderGraph(grouped, 128);
    const auto b = rendertest::renderGraph(flat, 128);
    ASSERT_TRUE(a && b);
    expectSameImage(*a, *b, 1.0f / 512.0f);
}

// A group made inside a group (Ctrl+G after Tab): the grouped orange renders as before.
TEST_F(Groups, AGroupMadeInsideAGroupRendersTheSamePixels) {
    graph::Graph g = loadExample("grouped_orange.json");
    const auto before = rendertest::renderGraph(g, 96);
    const auto types = graph::registryWithGroups(g, graph::NodeRegistry::builtin());
    const graph::NodeRegistry scopeTypes = graph::bodyRegistry(*g.findGroup("orange_skin"), *types);
    std::string name, instance, error;
    graph::CommandPtr command = graph::withinGroup(
        g, "orange_skin", [&](const graph::Graph& body) { return graph::groupNodes(body, scopeTypes, {"b", "n"}, &name, &instance, &error); },
        &error);
    ASSERT_TRUE(command) << error;
    command->apply(g);
    ASSERT_EQ(g.groups.size(), 2u);
    const auto after = rendertest::renderGraph(g, 96);
    ASSERT_TRUE(before && after);
    expectSameImage(*before, *after, 1.0f / 512.0f);
}

// One instance at the bumpy orange's values is the bumpy orange, per fragment and per vertex.
TEST_F(Groups, OneSkinInstanceRendersAsTheBumpyOrange) {
    graph::Graph grouped = loadExample("grouped_orange.json");
    graph::Graph plain = loadExample("bumpy_orange.json");
    for (const char* id : {"fine", "both", "unit"}) grouped.nodes.erase(grouped.nodes.begin() + grouped.indexOf(id));
    grouped.find("coarse")->setInput("scale", graph::Value::scalar(40));
    grouped.find("coarse")->setInput("strength", graph::Value::scalar(0.01));
    grouped.find("shade")->setInput("normal", graph::Link{"coarse", "normal"});
    for (const graph::Shading shading : {graph::Shading::Fragment, graph::Shading::Vertex}) {
        SCOPED_TRACE(shading == graph::Shading::Vertex ? "vertex" : "fragment");
        grouped.shading = plain.shading = shading;
        const auto a = rendertest::renderGraph(grouped, 128);
        const auto b = rendertest::renderGraph(plain, 128);
        ASSERT_TRUE(a && b);
        expectSameImage(*a, *b, 1.0f / 512.0f);
    }
}

// Ctrl+G and Alt+G change no pixel: the bumpy orange with its skin grouped, the grouped orange
// with both instances ungrouped.
TEST_F(Groups, GroupingAndUngroupingChangeNoPixel) {
    const graph::Graph plain = loadExample("bumpy_orange.json");
    graph::Graph grouped = plain;
    std::string error;
    graph::CommandPtr group = graph::groupNodes(grouped, graph::NodeRegistry::builtin(), {"n", "bump"}, nullptr, nullptr, &error);
    ASSERT_TRUE(group) << error;
    group->apply(grouped);
    const auto a = rendertest::renderGraph(plain, 128);
    const auto b = rendertest::renderGraph(grouped, 128);
    ASSERT_TRUE(a && b);
    expectSameImage(*a, *b, 1.0f / 512.0f);

    const graph::Graph orange = loadExample("grouped_orange.json");
    graph::Graph flat = orange;
    for (const char* instance : {"coarse", "fine"}) {
        graph::CommandPtr ungroup = graph::ungroupNode(flat, instance, nullptr, &error);
        ASSERT_TRUE(ungroup) << error;
        ungroup->apply(flat);
    }
    ASSERT_TRUE(flat.groups.empty());
    const auto c = rendertest::renderGraph(orange, 128);
    const auto d = rendertest::renderGraph(flat, 128);
    ASSERT_TRUE(c && d);
    expectSameImage(*c, *d, 1.0f / 512.0f);
}

}  // namespace
