// Every node type alone, in combination, and every example: glslang accepts and links the shaders.
#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "graph/groups.h"
#include "graph/json_io.h"
#include "graph/node_registry.h"
#include "tests/support/glslang_check.h"
#include "tests/support/test_paths.h"

namespace {

using namespace graph;

// One node of `def`, every output previewed in turn, once with default inputs and once with
// every input linked to a vec3 source (exercising coercions and generic types).
class EveryNodeType : public ::testing::TestWithParam<std::string> {};

std::vector<std::vector<std::pair<std::string, std::string>>> settingVariants(const NodeDefinition& def) {
    std::vector<std::vector<std::pair<std::string, std::string>>> variants{{}};
    for (const auto& s : def.settings)
        if (s.kind == SettingDef::Kind::Enum)
            for (const auto& v : s.values) variants.push_back({{s.name, v}});
    return variants;
}

TEST_P(EveryNodeType, GlslangAcceptsEachOutput) {
    const NodeRegistry& registry = NodeRegistry::builtin();
    const NodeDefinition* def = registry.find(GetParam());
    ASSERT_NE(def, nullptr);
    for (const bool linked : {false, true}) {
        for (const auto& settings : settingVariants(*def)) {
            for (const graph::Shading shading : {graph::Shading::Fragment, graph::Shading::Vertex}) {
                Graph g;
                g.shading = shading;
                Node src;
                src.id = "src";
                src.type = "normal";
                g.nodes.push_back(src);
                Node n;
                n.id = "n";
                n.type = def->type;
                for (const auto& [k, v] : settings) n.setSetting(k, v);
                if (linked)
                    for (const auto& in : def->inputs) n.setInput(in.name, Link{"src", "value"});
                g.nodes.push_back(n);
                std::vector<std::optional<Link>> roots;
                for (const auto& out : def->outputs) roots.push_back(Link{"n", out.name});
                if (def->isOutput) roots.push_back(std::nullopt);
                for (const auto& root : roots) {
                    codegen::Options options;
                    options.root = root;
                    codegen::Result r = codegen::generate(g, registry, options);
                    const std::string what = def->type + (root ? "." + root->output : "") + (linked ? " linked" : "") +
                                             (settings.empty() ? "" : " " + settings[0].first + "=" + settings[0].second) +
                                             (shading == graph::Shading::Vertex ? " per-vertex" : "");
                    // A vec3 link into a float input is a type error by design; that variant is skipped.
                    if (!r.ok() && linked) continue;
                    ASSERT_TRUE(r.ok()) << what << ": " << r.diagnostics[0].format();
                    EXPECT_EQ(testing_support::glslangErrors(r.program), "") << what << "\n" << r.program.fragmentSource;
                }
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Glslang, EveryNodeType, ::testing::ValuesIn(NodeRegistry::builtin().typeNames()));

class ExampleShaders : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleShaders, GlslangAccepts) {
    LoadResult loaded = loadGraphFile(testing_support::examplesDir() / GetParam());
    ASSERT_TRUE(loaded.ok());
    codegen::Result r = codegen::generate(loaded.graph, NodeRegistry::builtin());
    ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
    EXPECT_EQ(testing_support::glslangErrors(r.program), "") << r.program.fragmentSource;
    // Every node's preview program too (a group instance's type is the graph's own).
    const auto types = graph::registryWithGroups(loaded.graph, NodeRegistry::builtin());
    for (const auto& n : loaded.graph.nodes) {
        const NodeDefinition* def = types->find(n.type);
        ASSERT_TRUE(def) << n.id;
        if (def->outputs.empty()) continue;
        codegen::Options options;
        options.root = Link{n.id, def->outputs[0].name};
        codegen::Result p = codegen::generate(loaded.graph, NodeRegistry::builtin(), options);
        ASSERT_TRUE(p.ok()) << n.id;
        EXPECT_EQ(testing_support::glslangErrors(p.program), "") << n.id;
    }
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleShaders, ::testing::ValuesIn(testing_support::exampleFiles()),
                         [](const auto& info) { return testing_support::testName(info.param); });

TEST(Glslang, CombinationOfEveryNode) {
    // A chain through every non-output node type, each fed by the previous one where it can be.
    const NodeRegistry& registry = NodeRegistry::builtin();
    Graph g;
    std::string previous;
    for (const auto& def : registry.all()) {
        if (def.isOutput || def.outputs.empty()) continue;
        Node n;
        n.id = def.type + "_node";
        n.type = def.type;
        if (!previous.empty() && !def.inputs.empty() && def.inputs[0].type.kind == PortType::Kind::Generic)
            n.setInput(def.inputs[0].name, Link{previous, "value"});
        g.nodes.push_back(n);
        if (def.outputs[0].name == "value") previous = n.id;
    }
    Node out;
    out.id = "out";
    out.type = "output";
    out.setInput("color", Link{previous, "value"});
    g.nodes.push_back(out);
    codegen::Result r = codegen::generate(g, registry);
    ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
    EXPECT_EQ(testing_support::glslangErrors(r.program), "") << r.program.fragmentSource;
}

TEST(Glslang, RejectsBrokenGlsl) {
    EXPECT_NE(testing_support::glslangStageErrors("#version 330 core\nvoid main() { undefined_call(); }\n",
                                                   codegen::Stage::Fragment), "");
}

}  // namespace

namespace {

TEST(Glslang, BumpWithItsHeightSubgraph) {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "uv", "type": "texcoord"}, {"id": "parts", "type": "split", "inputs": {"v": {"link": "uv.uv"}}},
        {"id": "wave", "type": "sin", "inputs": {"x": {"link": "parts.x"}}},
        {"id": "bump", "type": "bump", "inputs": {"height": {"link": "wave.value"}}},
        {"id": "q", "type": "split", "inputs": {"v": {"link": "bump.normal"}}},
        {"id": "outer", "type": "bump", "inputs": {"height": {"link": "q.x"}}},
        {"id": "shade", "type": "blinn_phong", "inputs": {"normal": {"link": "outer.normal"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}}]})");
    ASSERT_TRUE(r.ok());
    for (auto shading : {graph::Shading::Fragment, graph::Shading::Vertex}) {
        r.graph.shading = shading;
        codegen::Result c = codegen::generate(r.graph, NodeRegistry::builtin());
        ASSERT_TRUE(c.ok()) << c.diagnostics[0].format();
        EXPECT_EQ(testing_support::glslangErrors(c.program), "") << c.program.fragmentSource;
    }
}

}  // namespace
