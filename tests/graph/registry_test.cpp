// The node catalogue: DESIGN.md's public names exist with their ports; every definition is documented.
#include <gtest/gtest.h>

#include "graph/node_registry.h"

namespace {

using namespace graph;

struct Contract {
    const char* type;
    std::vector<std::string> inputs;
    std::vector<std::string> outputs;
};

// DESIGN.md's node catalogue (type and port names are a public contract).
const Contract kContract[] = {
    {"texcoord", {}, {"uv"}}, {"position", {}, {"value"}}, {"normal", {}, {"value"}}, {"tangent", {}, {"value"}},
    {"bitangent", {}, {"value"}}, {"view_dir", {}, {"value"}}, {"time", {}, {"value"}},
    {"constant", {"value"}, {"value"}}, {"color", {"value"}, {"color"}},
    {"texture", {"uv"}, {"color", "alpha", "lod"}},
    {"add", {"a", "b"}, {"value"}}, {"subtract", {"a", "b"}, {"value"}}, {"multiply", {"a", "b"}, {"value"}},
    {"divide", {"a", "b"}, {"value"}}, {"min", {"a", "b"}, {"value"}}, {"max", {"a", "b"}, {"value"}},
    {"power", {"a", "b"}, {"value"}}, {"dot", {"a", "b"}, {"value"}}, {"cross", {"a", "b"}, {"value"}},
    {"abs", {"x"}, {"value"}}, {"sin", {"x"}, {"value"}}, {"cos", {"x"}, {"value"}}, {"fract", {"x"}, {"value"}},
    {"floor", {"x"}, {"value"}}, {"one_minus", {"x"}, {"value"}}, {"normalize", {"x"}, {"value"}},
    {"length", {"x"}, {"value"}}, {"mix", {"a", "b", "t"}, {"value"}}, {"clamp", {"x", "lo", "hi"}, {"value"}},
    {"step", {"edge", "x"}, {"value"}}, {"smoothstep", {"edge0", "edge1", "x"}, {"value"}},
    {"remap", {"x", "in_min", "in_max", "out_min", "out_max"}, {"value"}},
    {"split", {"v"}, {"x", "y", "z", "w"}}, {"combine", {"x", "y", "z", "w"}, {"value"}},
    {"uv_transform", {"uv", "scale", "offset", "rotation"}, {"uv"}},
    {"lambert", {"kd", "normal"}, {"color"}}, {"blinn_phong", {"kd", "ks", "shininess", "ambient", "normal"}, {"color"}},
    {"phong", {"kd", "ks", "shininess", "ambient", "normal"}, {"color"}},
    {"output", {"color", "alpha"}, {}},
};

TEST(Registry, DesignCatalogueNamesExist) {
    const NodeRegistry& r = NodeRegistry::builtin();
    for (const auto& c : kContract) {
        const NodeDefinition* def = r.find(c.type);
        ASSERT_NE(def, nullptr) << c.type;
        for (const auto& in : c.inputs) EXPECT_NE(def->findInput(in), nullptr) << c.type << "." << in;
        for (const auto& out : c.outputs) EXPECT_NE(def->findOutput(out), nullptr) << c.type << "." << out;
    }
    const NodeDefinition* tex = r.find("texture");
    for (const char* s : {"file", "mag_filter", "min_filter", "wrap_s", "wrap_t", "colorspace"})
        EXPECT_NE(tex->findSetting(s), nullptr) << s;
    EXPECT_EQ(tex->findSetting("min_filter")->values.size(), 6u);
}

TEST(Registry, EveryDefinitionIsDocumented) {
    for (const auto& def : NodeRegistry::builtin().all()) {
        EXPECT_FALSE(def.doc.empty()) << def.type;
        EXPECT_FALSE(def.category.empty()) << def.type;
        for (const auto& in : def.inputs) EXPECT_FALSE(in.doc.empty()) << def.type << "." << in.name;
        for (const auto& out : def.outputs) EXPECT_FALSE(out.doc.empty()) << def.type << "." << out.name;
        for (const auto& s : def.settings) EXPECT_FALSE(s.doc.empty()) << def.type << "." << s.name;
    }
}

TEST(Registry, EveryDefinitionHasAnImplementation) {
    for (const auto& def : NodeRegistry::builtin().all())
        for (const auto& out : def.outputs)
            EXPECT_TRUE(!out.expr.empty() || !out.alias.empty() || !def.function.empty()) << def.type;
}

TEST(Registry, BrokenDefinitionsAreReported) {
    std::vector<Diagnostic> d;
    NodeRegistry r = NodeRegistry::fromFiles(
        {{"nodes/a.json", R"({"name": "a", "category": "X", "doc": "d", "function": "nd_a", "outputs": [{"name": "v", "type": "vec9"}]})"},
         {"nodes/b.json", R"({"name": "c", "category": "X", "doc": "d", "outputs": [{"name": "v", "type": "float", "expr": "1.0"}]})"},
         {"nodes/d.json", "{not json"}},
        d);
    EXPECT_TRUE(r.all().empty());
    EXPECT_GE(d.size(), 3u);
}

}  // namespace
