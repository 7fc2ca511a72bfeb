// editor/pass_warming.h: the graphs warming draws per node type cover the kinds of pass an edit
// can ask for, so that each kind is built before the user's first edit needs it.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "editor/pass_warming.h"

namespace {

// The kinds of program each graph's passes draw: own programs of passes without a generic one
// (a muted node's choice), generic programs of the rest.
std::vector<std::string> kinds(const editor::WarmingGraph& w) {
    std::vector<std::string> out;
    for (const codegen::Pass& p : w.plan.passes)
        out.push_back(p.generic.fragmentSource.empty() ? p.program.fragmentSource : p.generic.fragmentSource);
    return out;
}

bool any(const std::vector<editor::WarmingGraph>& graphs, bool (*test)(const editor::WarmingGraph&)) {
    return std::any_of(graphs.begin(), graphs.end(), test);
}

TEST(PassWarming, ATypeIsWarmedAsEachEditCanAskForIt) {
    const graph::NodeRegistry& registry = graph::NodeRegistry::builtin();
    const std::vector<editor::WarmingGraph> add = editor::warmingGraphs("add", registry);
    // float, vec3, muted float and vec3, vec2, muted vec2, vec4, muted vec4
    EXPECT_EQ(add.size(), 8u);
    for (graph::ValueType t : {graph::ValueType::Float, graph::ValueType::Vec2, graph::ValueType::Vec3, graph::ValueType::Vec4}) {
        SCOPED_TRACE(graph::typeName(t));
        EXPECT_EQ(std::count_if(add.begin(), add.end(), [&](const editor::WarmingGraph& w) { return w.plan.shown.front().type == t; }), 2)
            << "unmuted and muted";
    }
    EXPECT_TRUE(any(add, [](const editor::WarmingGraph& w) { return w.graph.nodes.front().mute; }));

    // A constant's type is a setting: each value warmed.
    const std::vector<editor::WarmingGraph> constant = editor::warmingGraphs("constant", registry);
    for (graph::ValueType t : {graph::ValueType::Float, graph::ValueType::Vec2, graph::ValueType::Vec3, graph::ValueType::Vec4})
        EXPECT_TRUE(std::any_of(constant.begin(), constant.end(), [&](const editor::WarmingGraph& w) {
            return w.plan.shown.front().type == t && !w.graph.nodes.front().mute;
        })) << graph::typeName(t);

    // bump with its height linked: the passes of the sample coordinates, which an unlinked height
    // does not draw.
    const std::vector<editor::WarmingGraph> bump = editor::warmingGraphs("bump", registry);
    EXPECT_TRUE(any(bump, [](const editor::WarmingGraph& w) {
        return std::any_of(w.plan.passes.begin(), w.plan.passes.end(),
                           [](const codegen::Pass& p) { return p.output.rfind("height#", 0) == 0; });
    }));
    for (const editor::WarmingGraph& w : bump)
        for (const std::string& kind : kinds(w)) EXPECT_FALSE(kind.empty());

    EXPECT_TRUE(editor::warmingGraphs("output", registry).empty());
    EXPECT_TRUE(editor::warmingGraphs("no_such_type", registry).empty());
}

}  // namespace
