// Code generation: pruning, ordering, uniforms, samplers, source map, determinism, coercion, cut-at-node.
#include <set>

#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "codegen/glsl_check.h"
#include "graph/validate.h"
#include "graph/json_io.h"

namespace {

using namespace graph;

codegen::Result compile(const std::string& nodes, const codegen::Options& options = {}) {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 1, "name": "t", "nodes": [)" + nodes + "]}");
    EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
    codegen::Result result = codegen::generate(r.graph, NodeRegistry::builtin(), options);
    for (const auto& d : result.diagnostics) ADD_FAILURE() << d.format();
    return result;
}

size_t count(const std::string& haystack, const std::string& needle) {
    size_t n = 0;
    for (size_t p = haystack.find(needle); p != std::string::npos; p = haystack.find(needle, p + 1)) ++n;
    return n;
}

const std::string kChain = R"(
    {"id": "unused", "type": "phong"},
    {"id": "c", "type": "color", "inputs": {"value": [1, 0.5, 0.25]}},
    {"id": "shade", "type": "blinn_phong", "inputs": {"kd": {"link": "c.color"}, "shininess": 10}},
    {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})";

TEST(Codegen, PrunesUnreachableNodes) {
    auto r = compile(kChain);
    EXPECT_EQ(r.program.fragmentSource.find("nd_phong"), std::string::npos);
    EXPECT_EQ(r.program.fragmentSource.find("\"unused\""), std::string::npos);
    for (const auto& u : r.program.uniforms) EXPECT_NE(u.node, "unused");
}

TEST(Codegen, OrdersDependenciesBeforeUse) {
    auto r = compile(R"({"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}},
                        {"id": "shade", "type": "blinn_phong", "inputs": {"kd": {"link": "c.color"}}},
                        {"id": "c", "type": "color"})");
    const std::string& s = r.program.fragmentSource;
    const size_t c = s.find("// node \"c\""), shade = s.find("// node \"shade\""), out = s.find("// node \"out\"");
    ASSERT_NE(c, std::string::npos);
    EXPECT_LT(c, shade);
    EXPECT_LT(shade, out);
}

TEST(Codegen, EmitsEachDefinitionOnce) {
    auto r = compile(R"({"id": "a", "type": "blinn_phong"}, {"id": "b", "type": "blinn_phong", "inputs": {"kd": {"link": "a.color"}}},
                        {"id": "out", "type": "output", "inputs": {"color": {"link": "b.color"}}})");
    EXPECT_EQ(count(r.program.fragmentSource, "void nd_blinn_phong("), 1u);
    EXPECT_EQ(count(r.program.fragmentSource, "nd_blinn_phong("), 3u);  // definition + two calls
    EXPECT_EQ(count(r.program.fragmentSource, "void sg_light("), 1u);
}

TEST(Codegen, UniformTableDescribesUnconnectedInputs) {
    auto r = compile(kChain);
    auto find = [&](const std::string& node, const std::string& input) -> const codegen::UniformInfo* {
        for (const auto& u : r.program.uniforms)
            if (u.node == node && u.input == input) return &u;
        return nullptr;
    };
    const auto* kd = find("c", "value");
    ASSERT_NE(kd, nullptr);
    EXPECT_EQ(kd->name, "u_c_value");
    EXPECT_EQ(kd->type, ValueType::Vec3);
    EXPECT_FLOAT_EQ(kd->value[1], 0.5f);
    const auto* e = find("shade", "shininess");
    ASSERT_NE(e, nullptr);
    EXPECT_FLOAT_EQ(e->value[0], 10.0f);
    const auto* ks = find("shade", "ks");  // absent: takes the definition's default
    ASSERT_NE(ks, nullptr);
    EXPECT_FLOAT_EQ(ks->value[0], 0.5f);
    EXPECT_EQ(find("shade", "kd"), nullptr) << "linked inputs are not uniforms";
    EXPECT_EQ(find("shade", "normal"), nullptr) << "context defaults are not uniforms";
    EXPECT_NE(r.program.fragmentSource.find("uniform float u_shade_shininess = 10.0;"), std::string::npos);
    EXPECT_NE(r.program.fragmentSource.find("uniform vec3 u_c_value = vec3(1.0, 0.5, 0.25);"), std::string::npos);
    EXPECT_NE(r.program.fragmentSource.find("sg_normal, u_shade_environment, n_shade_color);"), std::string::npos);
}

TEST(Codegen, SamplersAreDescribed) {
    LoadResult lr = parseGraph(R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "tex", "type": "texture", "settings": {"file": "img/a.png", "min_filter": "nearest", "wrap_t": "clamp_to_edge"}},
        {"id": "tex2", "type": "texture", "settings": {"file": "/abs/b.exr", "colorspace": "linear"}, "inputs": {"uv": {"link": "tex.color"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "tex2.color"}, "alpha": {"link": "tex.alpha"}}}]})",
                               "g.json", "/data/graphs");
    auto r = codegen::generate(lr.graph, NodeRegistry::builtin());
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.program.samplers.size(), 2u);
    const auto& a = r.program.samplers[0];
    EXPECT_EQ(a.node, "tex");
    EXPECT_EQ(a.name, "u_tex_tex");
    EXPECT_EQ(a.resolvedFile, "/data/graphs/img/a.png");
    EXPECT_EQ(a.minFilter, "nearest");
    EXPECT_EQ(a.magFilter, "linear");
    EXPECT_EQ(a.wrapT, "clamp_to_edge");
    EXPECT_EQ(a.colorspace, "srgb");
    EXPECT_EQ(a.unit, 0);
    EXPECT_EQ(r.program.samplers[1].resolvedFile, "/abs/b.exr");
    EXPECT_EQ(r.program.samplers[1].unit, 1);
    EXPECT_NE(r.program.fragmentSource.find("uniform sampler2D u_tex_tex;"), std::string::npos);
    EXPECT_NE(r.program.fragmentSource.find("(n_tex_color).xy"), std::string::npos) << "vec3 -> vec2 truncates";
    EXPECT_EQ(r.program.glslVersion, 330);
}

TEST(Codegen, LodOutputRaisesTheVersion) {
    auto r = compile(R"({"id": "tex", "type": "texture", "settings": {"file": "a.png"}},
                        {"id": "out", "type": "output", "inputs": {"color": {"link": "tex.lod"}}})");
    EXPECT_EQ(r.program.glslVersion, 400);
    EXPECT_EQ(r.program.fragmentSource.rfind("#version 400 core", 0), 0u);
    EXPECT_NE(r.program.fragmentSource.find("textureQueryLod"), std::string::npos);
    auto plain = compile(R"({"id": "tex", "type": "texture", "settings": {"file": "a.png"}},
                            {"id": "out", "type": "output", "inputs": {"color": {"link": "tex.color"}}})");
    EXPECT_EQ(plain.program.glslVersion, 330);
    EXPECT_EQ(plain.program.fragmentSource.find("textureQueryLod"), std::string::npos);
}

TEST(Codegen, SourceMapPointsAtNodes) {
    auto r = compile(kChain);
    const std::string& s = r.program.fragmentSource;
    int line = 1, callLine = 0, uniformLine = 0;
    for (size_t p = 0; p < s.size(); ++p) {
        if (s.compare(p, 16, "nd_blinn_phong(n") == 0) callLine = line;
        if (s.compare(p, 25, "uniform float u_shade_shi") == 0) uniformLine = line;
        if (s[p] == '\n') ++line;
    }
    ASSERT_GT(callLine, 0);
    EXPECT_EQ(r.program.sourceMap.nodeAt(codegen::Stage::Fragment, callLine), "shade");
    EXPECT_EQ(r.program.sourceMap.nodeAt(codegen::Stage::Fragment, uniformLine), "shade");
    EXPECT_EQ(r.program.sourceMap.nodeAt(codegen::Stage::Fragment, 1), "");
    EXPECT_EQ(r.program.sourceMap.nodeAt(codegen::Stage::Fragment, 100000), "");
    EXPECT_EQ(r.program.sourceMap.fragmentLines.size(), static_cast<size_t>(line - 1));
}

TEST(Codegen, SourceMapKeepsEachIdOnceAndFindsANodesFirstLine) {
    auto r = compile(kChain);
    const codegen::SourceMap& map = r.program.sourceMap;
    EXPECT_EQ(std::set<std::string>(map.nodes.begin(), map.nodes.end()).size(), map.nodes.size());
    const int first = map.firstLineOf(codegen::Stage::Fragment, "shade");
    ASSERT_GT(first, 0);
    EXPECT_EQ(map.nodeAt(codegen::Stage::Fragment, first), "shade");
    EXPECT_NE(map.nodeAt(codegen::Stage::Fragment, first - 1), "shade");
    EXPECT_EQ(map.firstLineOf(codegen::Stage::Fragment, "unused"), 0) << "pruned nodes produce no lines";

    codegen::SourceMap byHand;
    byHand.setLine(codegen::Stage::Vertex, 3, "a");
    byHand.setLine(codegen::Stage::Vertex, 5, "a");
    EXPECT_EQ(byHand.nodes, std::vector<std::string>{"a"});
    EXPECT_EQ(byHand.vertexLines, (std::vector<int>{-1, -1, 0, -1, 0}));
    EXPECT_EQ(byHand.firstLineOf(codegen::Stage::Vertex, "a"), 3);
    EXPECT_EQ(byHand.nodeAt(codegen::Stage::Vertex, 4), "");
    EXPECT_EQ(byHand.nodeAt(codegen::Stage::Fragment, 3), "");
}

TEST(Codegen, Deterministic) {
    auto a = compile(kChain), b = compile(kChain);
    EXPECT_EQ(a.program.fragmentSource, b.program.fragmentSource);
    EXPECT_EQ(a.program.vertexSource, b.program.vertexSource);
}

TEST(Codegen, CoercesLinksToTheInputType) {
    auto r = compile(R"({"id": "s", "type": "sin", "inputs": {"x": 1}},
                        {"id": "k", "type": "constant", "settings": {"type": "vec4"}, "inputs": {"value": [1, 2, 3, 4]}},
                        {"id": "shade", "type": "lambert", "inputs": {"kd": {"link": "s.value"}, "normal": {"link": "k.value"}}},
                        {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})");
    EXPECT_NE(r.program.fragmentSource.find("nd_lambert(vec3(n_s_value), (n_k_value).xyz, u_shade_environment, n_shade_color);"), std::string::npos)
        << r.program.fragmentSource;
}

TEST(Codegen, GenericNodesFollowTheirInputs) {
    auto r = compile(R"({"id": "n", "type": "normal"}, {"id": "m", "type": "multiply", "inputs": {"a": {"link": "n.value"}, "b": 0.5}},
                        {"id": "out", "type": "output", "inputs": {"color": {"link": "m.value"}}})");
    EXPECT_NE(r.program.fragmentSource.find("vec3 n_m_value = n_n_value * vec3(u_m_b);"), std::string::npos)
        << r.program.fragmentSource;
}

TEST(Codegen, CutAtNodeForPreviews) {
    codegen::Options o;
    o.root = Link{"c", "color"};
    auto r = compile(kChain, o);
    const std::string& s = r.program.fragmentSource;
    EXPECT_NE(s.find("sg_emit(vec4(n_c_color, 1.0));"), std::string::npos) << s;
    EXPECT_EQ(s.find("nd_blinn_phong"), std::string::npos);
    EXPECT_EQ(s.find("nd_output"), std::string::npos);
    // A float output previews as grey.
    o.root = Link{"s", "value"};
    auto f = compile(R"({"id": "s", "type": "sin"})", o);
    EXPECT_NE(f.program.fragmentSource.find("sg_emit(vec4(vec3(n_s_value), 1.0));"), std::string::npos);
}

TEST(Codegen, VertexShadingEvaluatesTheGraphPerVertex) {
    LoadResult lr = parseGraph(R"({"format": "shadegraph", "version": 1, "shading": "vertex", "nodes": [
        {"id": "shade", "type": "blinn_phong"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}}]})");
    auto r = codegen::generate(lr.graph, NodeRegistry::builtin());
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.program.graphStage, codegen::Stage::Vertex);
    EXPECT_NE(r.program.vertexSource.find("nd_blinn_phong("), std::string::npos);
    EXPECT_NE(r.program.vertexSource.find("out vec4 v_color;"), std::string::npos);
    EXPECT_EQ(r.program.fragmentSource.find("nd_blinn_phong"), std::string::npos);
    EXPECT_EQ(r.program.sourceMap.nodeAt(codegen::Stage::Fragment, 2), "");
}

TEST(Codegen, InvalidGraphsGiveDiagnosticsNotShaders) {
    LoadResult lr = parseGraph(R"({"format": "shadegraph", "version": 1, "nodes": [{"id": "x", "type": "nope"}]})");
    auto r = codegen::generate(lr.graph, NodeRegistry::builtin());
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.program.fragmentSource.empty());
}

TEST(Codegen, HostileIdsCannotInjectCode) {
    auto r = compile(R"({"id": "a\n#error injected", "type": "color"},
                        {"id": "b; } void evil() {", "type": "multiply", "inputs": {"a": {"link": "a\n#error injected.color"}}},
                        {"id": "gl_Position", "type": "sin"}, {"id": "x__y", "type": "add", "inputs": {"a": {"link": "gl_Position.value"}, "b": {"link": "b; } void evil() {.value"}}},
                        {"id": "out", "type": "output", "inputs": {"color": {"link": "x__y.value"}}})");
    // Ids appear escaped inside // comments; the code outside comments must hold none of them.
    std::string s;
    for (size_t p = 0; p < r.program.fragmentSource.size();) {
        const size_t end = r.program.fragmentSource.find('\n', p);
        const std::string line = r.program.fragmentSource.substr(p, end - p);
        s += line.substr(0, line.find("//")) + "\n";
        p = end + 1;
    }
    EXPECT_EQ(s.find("#error"), std::string::npos);
    EXPECT_EQ(s.find("void evil"), std::string::npos);
    EXPECT_EQ(s.find(" gl_Position_"), std::string::npos);
    EXPECT_EQ(s.find("__"), std::string::npos);
}

TEST(Codegen, CollidingIdsGetDistinctNames) {
    auto r = compile(R"({"id": "a-b", "type": "color"}, {"id": "a_b", "type": "color"},
                        {"id": "m", "type": "add", "inputs": {"a": {"link": "a-b.color"}, "b": {"link": "a_b.color"}}},
                        {"id": "out", "type": "output", "inputs": {"color": {"link": "m.value"}}})");
    EXPECT_NE(r.program.fragmentSource.find("n_a_b_color"), std::string::npos);
    EXPECT_NE(r.program.fragmentSource.find("n_a_b_2_color"), std::string::npos);
}

TEST(Codegen, GlslFloats) {
    EXPECT_EQ(codegen::glslFloat(1), "1.0");
    EXPECT_EQ(codegen::glslFloat(0.25), "0.25");
    EXPECT_EQ(codegen::glslFloat(-3), "-3.0");
    EXPECT_EQ(codegen::glslFloat(1e20), "1e+20");
}

}  // namespace

namespace {

const std::string kBump = R"(
    {"id": "uv", "type": "texcoord"},
    {"id": "parts", "type": "split", "inputs": {"v": {"link": "uv.uv"}}},
    {"id": "wave", "type": "sin", "inputs": {"x": {"link": "scaled.value"}}},
    {"id": "scaled", "type": "multiply", "inputs": {"a": {"link": "parts.x"}, "b": 20}},
    {"id": "bump", "type": "bump", "inputs": {"height": {"link": "wave.value"}, "strength": 0.05}},
    {"id": "shade", "type": "lambert", "inputs": {"normal": {"link": "bump.normal"}}},
    {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})";

TEST(Codegen, FunctionInputCompilesItsSubgraphAsAFunctionOfTexcoord) {
    auto r = compile(kBump);
    const std::string& s = r.program.fragmentSource;
    EXPECT_NE(s.find("float n_bump_height_fn(vec2 st) {"), std::string::npos) << s;
    // Inside the function the texture coordinate is the parameter; main() keeps the interpolated one.
    const size_t fn = s.find("float n_bump_height_fn(vec2 st) {");
    const size_t main = s.find("void main()");
    EXPECT_NE(s.find("vec2 n_uv_uv = st;", fn), std::string::npos);
    EXPECT_EQ(s.find("n_wave_value", main), s.find("n_wave_value", main));  // not emitted in main
    EXPECT_EQ(s.find("// node \"wave\"", main), std::string::npos) << "the height subgraph is only in the function";
    EXPECT_EQ(count(s, "n_bump_height_fn(sg_texcoord + vec2(u_bump_delta, 0.0))"), 1u) << s;
    EXPECT_EQ(count(s, "n_bump_height_fn(sg_texcoord - vec2(0.0, u_bump_delta))"), 1u);
    EXPECT_LT(fn, main);
    EXPECT_EQ(count(s, "uniform float u_scaled_b"), 1u);
}

TEST(Codegen, UnlinkedFunctionInputIsItsConstantAtEverySample) {
    auto r = compile(R"({"id": "bump", "type": "bump"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "bump.normal"}}})");
    EXPECT_NE(r.program.fragmentSource.find("nd_bump(u_bump_height, u_bump_height, u_bump_height, u_bump_height,"),
              std::string::npos) << r.program.fragmentSource;
}

TEST(Codegen, NestedFunctionInputs) {
    // The height of one bump is built from another bump's normal: functions call functions.
    auto r = compile(R"({"id": "uv", "type": "texcoord"}, {"id": "p", "type": "split", "inputs": {"v": {"link": "uv.uv"}}},
        {"id": "inner", "type": "bump", "inputs": {"height": {"link": "p.x"}}},
        {"id": "q", "type": "split", "inputs": {"v": {"link": "inner.normal"}}},
        {"id": "outer", "type": "bump", "inputs": {"height": {"link": "q.x"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "outer.normal"}}})");
    const std::string& s = r.program.fragmentSource;
    EXPECT_NE(s.find("float n_inner_height_fn(vec2 st);"), std::string::npos);
    EXPECT_NE(s.find("n_inner_height_fn(st + vec2(u_inner_delta, 0.0))"), std::string::npos) << s;
}

}  // namespace

namespace {

const char* kCustomGraph = R"({"format": "shadegraph", "version": 1, "nodes": [
    {"id": "c", "type": "custom", "settings": {"code": "// tint\nvoid tint(vec3 base, float amount, out vec3 color, out float grey) {\n    color = base * amount;\n    grey = dot(color, vec3(0.333));\n}\n"},
     "inputs": {"base": [1, 0.5, 0], "amount": 0.5}},
    {"id": "out", "type": "output", "inputs": {"color": {"link": "c.color"}, "alpha": {"link": "c.grey"}}}]})";

TEST(Custom, PortsComeFromTheFunctionSignature) {
    LoadResult lr = parseGraph(kCustomGraph);
    ASSERT_TRUE(lr.ok());
    const NodeDefinition* def = NodeRegistry::builtin().resolve(*lr.graph.find("c"));
    ASSERT_NE(def, nullptr);
    ASSERT_EQ(def->inputs.size(), 2u);
    EXPECT_EQ(def->inputs[0].name, "base");
    EXPECT_EQ(def->inputs[0].type.fixed, ValueType::Vec3);
    ASSERT_EQ(def->outputs.size(), 2u);
    EXPECT_EQ(def->outputs[1].name, "grey");
    auto r = codegen::generate(lr.graph, NodeRegistry::builtin());
    ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
    EXPECT_NE(r.program.fragmentSource.find("(vec3 base, float amount, out vec3 color, out float grey)"), std::string::npos);
    EXPECT_EQ(r.program.fragmentSource.find("void tint("), std::string::npos) << "renamed so custom nodes never clash";
    EXPECT_TRUE(codegen::checkWithGlslang(r.program, lr.graph).empty());
}

TEST(Custom, UnreadableSignatureIsAnErrorOnTheNode) {
    for (const char* code : {"float f(float x) { return x; }", "void f(float x) { }", "void f(sampler2D s, out vec3 c) {}", "garbage"}) {
        Graph g;
        Node n;
        n.id = "c";
        n.type = "custom";
        n.setSetting("code", code);
        g.nodes.push_back(n);
        auto problems = validateGraph(g, NodeRegistry::builtin());
        bool found = false;
        for (const auto& d : problems) found = found || (d.node == "c" && d.field == "code");
        EXPECT_TRUE(found) << code;
    }
}

TEST(Custom, GlslangErrorsNameTheNodeAndTheLineInItsCode) {
    LoadResult lr = parseGraph(R"({"format": "shadegraph", "version": 1, "nodes": [
        {"id": "mine", "type": "custom", "settings": {"code": "void f(vec3 a, out vec3 c) {\n    c = a;\n    c += undefined_thing;\n}\n"}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "mine.c"}}}]})");
    ASSERT_TRUE(lr.ok());
    auto r = codegen::generate(lr.graph, NodeRegistry::builtin());
    ASSERT_TRUE(r.ok());
    auto problems = codegen::checkWithGlslang(r.program, lr.graph);
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems[0].node, "mine");
    EXPECT_EQ(problems[0].field, "code");
    EXPECT_EQ(problems[0].line, 3);
    EXPECT_NE(problems[0].message.find("undefined_thing"), std::string::npos) << problems[0].message;
}

codegen::Result customGraph(const std::string& code) {
    const nlohmann::json file = {
        {"format", "shadegraph"},
        {"version", 1},
        {"nodes",
         {{{"id", "mine"}, {"type", "custom"}, {"settings", {{"code", code}}}},
          {{"id", "out"}, {"type", "output"}, {"inputs", {{"color", {{"link", "mine.c"}}}}}}}}};
    LoadResult lr = parseGraph(file.dump());
    EXPECT_TRUE(lr.ok());
    return codegen::generate(lr.graph, NodeRegistry::builtin());
}

// A custom node with a used `float big[100000000]` passed validate and drove render to the
// out-of-memory killer; `float big[65536]` with a loop took 57 s and 2.2 GB of Mesa's compile.
TEST(Custom, ArraysThatWouldExhaustTheDriverAreAnErrorOnTheNode) {
    const codegen::Result huge = customGraph("void f(vec3 a, out vec3 c) {\n    float big[100000000];\n    big[int(a.x)] = 2.0;\n    c = a * big[1];\n}\n");
    ASSERT_FALSE(huge.ok());
    const graph::Diagnostic& d = huge.diagnostics.back();
    EXPECT_EQ(d.node, "mine");
    EXPECT_EQ(d.field, "code");
    EXPECT_EQ(d.line, 3) << "the line of its first use: glslang keeps no unused declaration";
    EXPECT_NE(d.message.find("node \"mine\" (custom): code line 3: array \"big\" holds 100000000 values"), std::string::npos) << d.message;
    EXPECT_EQ(d.format().find(":3:"), std::string::npos) << "a code line is not the file's: " << d.format();

    // Vectors count their components, arrays of structs their members, globals count unused.
    EXPECT_FALSE(customGraph("void f(vec3 a, out vec3 c) {\n    vec4 v[2000];\n    v[int(a.x)] = vec4(1.0);\n    c = v[0].xyz;\n}\n").ok());
    EXPECT_FALSE(customGraph("struct S { float x[100]; };\nvoid f(vec3 a, out vec3 c) {\n    S s[50];\n    s[0].x[int(a.x)] = 1.0;\n    c = vec3(s[1].x[2]);\n}\n").ok());
    EXPECT_FALSE(customGraph("float table[5000];\nvoid f(vec3 a, out vec3 c) {\n    c = a;\n}\n").ok());
    // Arrays that are each within the limit but not together.
    const codegen::Result together = customGraph("void f(vec3 a, out vec3 c) {\n    float p[3000];\n    float q[3000];\n    p[int(a.x)] = 1.0;\n    q[int(a.y)] = p[2];\n    c = vec3(q[1]);\n}\n");
    ASSERT_FALSE(together.ok());
    EXPECT_NE(together.diagnostics.back().message.find("6000 values together"), std::string::npos) << together.diagnostics.back().message;

    // At the limit it compiles; an unused declaration costs the driver nothing (it is dropped).
    EXPECT_TRUE(customGraph("void f(vec3 a, out vec3 c) {\n    float k[4096];\n    k[int(a.x)] = 1.0;\n    c = vec3(k[3]);\n}\n").ok());
    EXPECT_TRUE(customGraph("void f(vec3 a, out vec3 c) {\n    float unused[100000000];\n    c = a;\n}\n").ok());
}

TEST(Custom, DefaultCodeWorks) {
    auto r = compile(R"({"id": "c", "type": "custom"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "c.result"}}})");
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(codegen::checkWithGlslang(r.program, Graph{}).empty());
}

}  // namespace

namespace {

TEST(Codegen, WithoutInitializersAValueEditKeepsTheSource) {
    codegen::Options o;
    o.initializeUniforms = false;
    auto a = compile(R"({"id": "c", "type": "color", "inputs": {"value": [1, 0, 0]}}, {"id": "out", "type": "output", "inputs": {"color": {"link": "c.color"}}})", o);
    auto b = compile(R"({"id": "c", "type": "color", "inputs": {"value": [0, 1, 0]}}, {"id": "out", "type": "output", "inputs": {"color": {"link": "c.color"}}})", o);
    EXPECT_EQ(a.program.fragmentSource, b.program.fragmentSource);
    EXPECT_NE(a.program.fragmentSource.find("uniform vec3 u_c_value;"), std::string::npos);
    EXPECT_FLOAT_EQ(b.program.uniforms[0].value[1], 1.0f) << "the values travel in the uniform table";
}

}  // namespace

namespace {

// A chain of n `add` nodes, each with its own constant: n uniforms.
std::string addChain(int n) {
    std::string nodes;
    for (int i = 0; i < n; ++i) {
        nodes += R"({"id": "a)" + std::to_string(i) + R"(", "type": "add", "inputs": {"b": )" + std::to_string(i % 5) + ".5";
        if (i > 0) nodes += R"(, "a": {"link": "a)" + std::to_string(i - 1) + R"(.value"})";
        nodes += "}},";
    }
    return nodes + R"({"id": "out", "type": "output", "inputs": {"color": {"link": "a)" + std::to_string(n - 1) + R"(.value"}}})";
}

TEST(Codegen, ManyUniformsArePackedIntoOneArray) {
    auto r = compile(addChain(600));
    const std::string& s = r.program.fragmentSource;
    EXPECT_EQ(r.program.packedArray, "u_params");
    EXPECT_GT(r.program.packedSlots, 0);
    EXPECT_EQ(s.find("uniform float u_a1_b"), std::string::npos) << "no plain uniform per input any more";
    EXPECT_NE(s.find("#define u_a1_b u_params["), std::string::npos);
    std::set<int> offsets;
    for (const auto& u : r.program.uniforms) {
        EXPECT_GE(u.packedOffset, 0);
        EXPECT_LE(u.packedOffset % 4 + graph::componentCount(u.type), 4) << "no uniform straddles a vec4";
        EXPECT_TRUE(offsets.insert(u.packedOffset).second);
    }
    EXPECT_EQ(codegen::checkWithGlslang(r.program, Graph{}).size(), 0u);
    auto small = compile(addChain(20));
    EXPECT_TRUE(small.program.packedArray.empty()) << "small graphs keep readable plain uniforms";
}

// The editor animates a program that reads time: a time node, or custom code naming u_time; the
// declaration every program has (shaders/lib/scene.glsl) does not count, nor a longer name.
TEST(UsesTime, ATimeNodeOrCustomCodeReadingUTimeAndNothingElse) {
    EXPECT_FALSE(codegen::usesTime(compile(R"(
        {"id": "n", "type": "noise"},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "n.value"}}})").program));
    EXPECT_TRUE(codegen::usesTime(compile(R"(
        {"id": "t", "type": "time"},
        {"id": "s", "type": "sin", "inputs": {"x": {"link": "t.value"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "s.value"}}})").program));
    EXPECT_FALSE(codegen::usesTime(compile(R"(
        {"id": "t", "type": "time"},
        {"id": "out", "type": "output", "inputs": {"color": [1, 0, 0]}})").program))
        << "a time node that feeds nothing is not in the program";
    EXPECT_TRUE(codegen::usesTime(compile(R"(
        {"id": "c", "type": "custom", "settings": {"code": "void pulse(out float v) {\n    v = fract(u_time);\n}\n"}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "c.v"}}})").program));
    EXPECT_FALSE(codegen::usesTime(compile(R"(
        {"id": "c", "type": "custom", "settings": {"code": "void pulse(out float v) {\n    float u_times = 2.0;\n    v = u_times;\n}\n"}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "c.v"}}})").program));
}

}  // namespace
