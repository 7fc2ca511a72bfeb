// The procedural and stylised-shading nodes: ports as DESIGN.md names them, docs, examples, stage helpers.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "codegen/codegen.h"
#include "graph/json_io.h"
#include "graph/node_registry.h"
#include "tests/support/glslang_check.h"
#include "tests/support/test_paths.h"

namespace {

using namespace graph;

struct Port {
    std::string name;
    std::string type;            // "vec3", "float", ...
    std::string context = "";    // context default, e.g. "texcoord"
};

struct Contract {
    std::string type;
    std::string category;
    std::vector<Port> inputs;   // in this order; a definition may add more inputs after or between them
    std::vector<Port> outputs;  // exactly these
};

// The node catalogue of DESIGN.md for the procedural, stylised-shading and environment families.
const std::vector<Contract>& contracts() {
    static const std::vector<Contract> c = {
        {"checker", "Procedural",
         {{"uv", "vec2", "texcoord"}, {"scale", "float"}, {"color_a", "vec3"}, {"color_b", "vec3"}},
         {{"color", "vec3"}}},
        {"noise", "Procedural", {{"uv", "vec2", "texcoord"}, {"scale", "float"}}, {{"value", "float"}}},
        {"fbm", "Procedural",
         {{"uv", "vec2", "texcoord"}, {"scale", "float"}, {"octaves", "float"}, {"lacunarity", "float"}, {"gain", "float"}},
         {{"value", "float"}}},
        {"voronoi", "Procedural", {{"uv", "vec2", "texcoord"}, {"scale", "float"}}, {{"distance", "float"}, {"cell", "float"}}},
        {"stripes", "Procedural",
         {{"uv", "vec2", "texcoord"}, {"scale", "float"}, {"color_a", "vec3"}, {"color_b", "vec3"}, {"width", "float"}},
         {{"color", "vec3"}}},
        {"gooch", "Shading",
         {{"kd", "vec3"}, {"cool", "vec3"}, {"warm", "vec3"}, {"alpha", "float"}, {"beta", "float"}, {"normal", "vec3", "normal"}},
         {{"color", "vec3"}}},
        {"toon", "Shading",
         {{"color", "vec3"}, {"bands", "float"}, {"spec_threshold", "float"}, {"normal", "vec3", "normal"}},
         {{"color", "vec3"}}},
        {"outline", "Shading",
         {{"color", "vec3"}, {"threshold", "float"}, {"outline_color", "vec3"}, {"normal", "vec3", "normal"}},
         {{"color", "vec3"}}},
        {"fresnel", "Shading", {{"f0", "float"}, {"normal", "vec3", "normal"}}, {{"value", "float"}}},
        // Environment light (DESIGN.md, "Meshes and environment light").
        {"reflect", "Geometry", {{"incident", "vec3", "view_ray"}, {"normal", "vec3", "normal"}}, {{"value", "vec3"}}},
        {"environment", "Texture", {{"direction", "vec3", "reflection"}, {"blur", "float"}}, {{"color", "vec3"}}},
        {"refract", "Geometry",
         {{"incident", "vec3", "view_ray"}, {"normal", "vec3", "normal"}, {"eta", "float"}},
         {{"value", "vec3"}}},
    };
    return c;
}

std::vector<std::string> contractTypes() {
    std::vector<std::string> out;
    for (const auto& c : contracts()) out.push_back(c.type);
    return out;
}

const Contract& contractOf(const std::string& type) {
    for (const auto& c : contracts())
        if (c.type == type) return c;
    throw std::logic_error("no contract for " + type);
}

const NodeDefinition& definition(const std::string& type) {
    const NodeDefinition* d = NodeRegistry::builtin().find(type);
    if (!d) throw std::logic_error("node type \"" + type + "\" is not in the built-in registry");
    return *d;
}

class NodeContract : public ::testing::TestWithParam<std::string> {};

TEST_P(NodeContract, PortsMatchTheCatalogue) {
    const Contract& c = contractOf(GetParam());
    const NodeDefinition* d = NodeRegistry::builtin().find(c.type);
    ASSERT_NE(d, nullptr) << "node type \"" << c.type << "\" is missing";
    EXPECT_EQ(d->category, c.category);
    int previous = -1;
    for (const auto& port : c.inputs) {
        const int k = d->inputIndex(port.name);
        ASSERT_GE(k, 0) << c.type << ": no input \"" << port.name << "\"";
        EXPECT_GT(k, previous) << c.type << ": input \"" << port.name << "\" is out of the catalogue's order";
        previous = k;
        const InputDef& in = d->inputs[k];
        EXPECT_EQ(in.type.describe(), port.type) << c.type << "." << port.name;
        EXPECT_EQ(in.contextDefault, port.context) << c.type << "." << port.name;
    }
    ASSERT_EQ(d->outputs.size(), c.outputs.size()) << c.type;
    for (size_t k = 0; k < c.outputs.size(); ++k) {
        EXPECT_EQ(d->outputs[k].name, c.outputs[k].name) << c.type;
        EXPECT_EQ(d->outputs[k].type.describe(), c.outputs[k].type) << c.type << "." << c.outputs[k].name;
    }
}

TEST_P(NodeContract, EverythingHasAOneLineDoc) {
    const NodeDefinition& d = definition(GetParam());
    EXPECT_FALSE(d.doc.empty());
    EXPECT_EQ(d.doc.find('\n'), std::string::npos);
    for (const auto& in : d.inputs) {
        EXPECT_FALSE(in.doc.empty()) << d.type << " input " << in.name;
        EXPECT_EQ(in.doc.find('\n'), std::string::npos) << d.type << " input " << in.name;
    }
    for (const auto& out : d.outputs) EXPECT_FALSE(out.doc.empty()) << d.type << " output " << out.name;
    for (const auto& s : d.settings) EXPECT_FALSE(s.doc.empty()) << d.type << " setting " << s.name;
}

TEST_P(NodeContract, AppearsInAnExampleThatUsesIt) {
    // Some example reaches the node from its output, so the generated shader calls its function.
    const NodeDefinition& d = definition(GetParam());
    ASSERT_FALSE(d.function.empty());
    std::vector<std::string> seenIn;
    for (const auto& file : testing_support::exampleFiles()) {
        LoadResult loaded = loadGraphFile(testing_support::examplesDir() / file);
        if (!loaded.ok()) continue;  // a broken example is the round-trip tests' failure, not this node's
        for (const auto& n : loaded.graph.nodes) {
            if (n.type != d.type) continue;
            codegen::Result r = codegen::generate(loaded.graph, NodeRegistry::builtin());
            ASSERT_TRUE(r.ok()) << file << ": " << r.diagnostics[0].format();
            const std::string& s = r.program.graphStage == codegen::Stage::Fragment ? r.program.fragmentSource
                                                                                     : r.program.vertexSource;
            const size_t marker = s.find("// node \"" + n.id + "\" (" + d.type + ")");
            ASSERT_NE(marker, std::string::npos) << file << ": node \"" << n.id << "\" was pruned; link it to the output";
            EXPECT_NE(s.find(d.function + "(", marker), std::string::npos) << file << ": no call of " << d.function;
            EXPECT_NE(s.find("void " + d.function + "("), std::string::npos) << file;
            seenIn.push_back(file);
        }
    }
    EXPECT_FALSE(seenIn.empty()) << "no example in examples/ uses \"" << d.type << "\"";
}

INSTANTIATE_TEST_SUITE_P(Nodes, NodeContract, ::testing::ValuesIn(contractTypes()),
                         [](const auto& info) { return info.param; });

// Defaults are part of what a user gets from a fresh node.
double scalarDefault(const std::string& type, const std::string& input) {
    const InputDef* in = definition(type).findInput(input);
    if (!in) throw std::logic_error(type + " has no input " + input);
    return in->defaultValue.v[0];
}

TEST(NodeDefaults, GoochUsesThePapersTones) {
    const NodeDefinition& d = definition("gooch");
    EXPECT_EQ(d.findInput("cool")->defaultValue, Value::vec({0.0, 0.0, 0.55}));
    EXPECT_EQ(d.findInput("warm")->defaultValue, Value::vec({0.3, 0.3, 0.0}));
    EXPECT_DOUBLE_EQ(scalarDefault("gooch", "alpha"), 0.25);
    EXPECT_DOUBLE_EQ(scalarDefault("gooch", "beta"), 0.5);
}

TEST(NodeDefaults, ToonHasThreeBands) { EXPECT_DOUBLE_EQ(scalarDefault("toon", "bands"), 3.0); }

TEST(NodeDefaults, FresnelStartsAtDielectricF0) { EXPECT_DOUBLE_EQ(scalarDefault("fresnel", "f0"), 0.04); }

// A graph of one node of `type` (optionally fed by another node) whose output `output` is previewed.
codegen::Result compileNode(const std::string& type, const std::string& output, Shading shading,
                            const std::vector<std::pair<std::string, Link>>& links = {}, const std::string& sourceType = "") {
    Graph g;
    g.shading = shading;
    if (!sourceType.empty()) {
        Node src;
        src.id = "src";
        src.type = sourceType;
        g.nodes.push_back(src);
    }
    Node n;
    n.id = "n";
    n.type = type;
    for (const auto& [input, link] : links) n.setInput(input, link);
    g.nodes.push_back(n);
    codegen::Options options;
    options.root = Link{"n", output};
    return codegen::generate(g, NodeRegistry::builtin(), options);
}

class ProceduralNode : public ::testing::TestWithParam<std::string> {};

TEST_P(ProceduralNode, TakesAPositionAsItsCoordinates) {
    const NodeDefinition& d = definition(GetParam());
    codegen::Result r = compileNode(d.type, d.outputs[0].name, Shading::Fragment, {{"uv", Link{"src", "value"}}}, "position");
    ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
    // The vec3 position is truncated to its x, y for the vec2 input.
    EXPECT_NE(r.program.fragmentSource.find(d.function + "((n_src_value).xy"), std::string::npos) << r.program.fragmentSource;
    EXPECT_EQ(testing_support::glslangErrors(r.program), "");
}

INSTANTIATE_TEST_SUITE_P(Nodes, ProceduralNode, ::testing::Values("checker", "noise", "fbm", "voronoi", "stripes"),
                         [](const auto& info) { return info.param; });

class FilteredPattern : public ::testing::TestWithParam<std::string> {};

TEST_P(FilteredPattern, FiltersByTheFootprintPerFragmentAndPointSamplesPerVertex) {
    codegen::Result frag = compileNode(GetParam(), "color", Shading::Fragment);
    ASSERT_TRUE(frag.ok()) << frag.diagnostics[0].format();
    EXPECT_NE(frag.program.fragmentSource.find("fwidth("), std::string::npos) << "the fragment stage filters with fwidth";
    EXPECT_NE(frag.program.fragmentSource.find("sg_fwidth(p)"), std::string::npos);
    codegen::Result vert = compileNode(GetParam(), "color", Shading::Vertex);
    ASSERT_TRUE(vert.ok()) << vert.diagnostics[0].format();
    // A vertex has no derivatives: the vertex helper must not call fwidth (glslang would reject it).
    EXPECT_EQ(vert.program.vertexSource.find(" fwidth("), std::string::npos) << vert.program.vertexSource;
    EXPECT_NE(vert.program.vertexSource.find("sg_fwidth(vec2 x) { return vec2(0.0); }"), std::string::npos);
    EXPECT_EQ(testing_support::glslangErrors(frag.program), "");
    EXPECT_EQ(testing_support::glslangErrors(vert.program), "");
}

TEST_P(FilteredPattern, AntialiasIsALiveUniform) {
    codegen::Result r = compileNode(GetParam(), "color", Shading::Fragment);
    ASSERT_TRUE(r.ok());
    bool found = false;
    for (const auto& u : r.program.uniforms)
        if (u.input == "antialias") {
            found = true;
            EXPECT_FLOAT_EQ(u.value[0], 1.0f) << "anti-aliased by default";
        }
    EXPECT_TRUE(found) << "antialias should be an input the inspector edits (0 turns filtering off)";
}

INSTANTIATE_TEST_SUITE_P(Nodes, FilteredPattern, ::testing::Values("checker", "stripes"),
                         [](const auto& info) { return info.param; });

TEST(NodeLibrary, AllNewNodesTogetherInBothStages) {
    // Helpers of different nodes share one shader: their names must not collide.
    for (const Shading shading : {Shading::Fragment, Shading::Vertex}) {
        Graph g;
        g.shading = shading;
        std::string previous;
        std::string previousOutput;
        for (const auto& c : contracts()) {
            Node n;
            n.id = c.type;
            n.type = c.type;
            if (!previous.empty() && c.inputs[0].type == "vec3" && c.outputs[0].type == "vec3")
                n.setInput(c.inputs[0].name, Link{previous, previousOutput});
            if (c.outputs[0].type == "vec3") {
                previous = c.type;
                previousOutput = c.outputs[0].name;
            }
            g.nodes.push_back(n);
        }
        // Sum every output into the colour, so that no node is pruned.
        std::string sum;
        int k = 0;
        for (const auto& c : contracts()) {
            for (const auto& out : c.outputs) {
                Node add;
                add.id = "sum" + std::to_string(k++);
                add.type = "add";
                add.setInput("a", Link{c.type, out.name});
                if (!sum.empty()) add.setInput("b", Link{sum, "value"});
                else add.setInput("b", Value::vec({0.0, 0.0, 0.0}));
                g.nodes.push_back(add);
                sum = add.id;
            }
        }
        Node out;
        out.id = "out";
        out.type = "output";
        out.setInput("color", Link{sum, "value"});
        g.nodes.push_back(out);
        codegen::Result r = codegen::generate(g, NodeRegistry::builtin());
        ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
        const std::string& s = shading == Shading::Fragment ? r.program.fragmentSource : r.program.vertexSource;
        for (const auto& c : contracts()) EXPECT_NE(s.find("// node \"" + c.type + "\""), std::string::npos) << c.type;
        EXPECT_EQ(testing_support::glslangErrors(r.program), "") << s;
    }
}

}  // namespace
