// codegen/pass_plan.h: the live evaluator's passes. Each pass is a program of the node's kind
// (through glslang), the same source whatever the graph around it, and a function input's
// subgraph runs once per sample at that sample's coordinate.
#include <algorithm>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "codegen/glsl_check.h"
#include "codegen/pass_plan.h"
#include "graph/json_io.h"
#include "tests/support/test_paths.h"

namespace {

using namespace graph;

Graph parsed(const std::string& nodes, const std::string& shading = "") {
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 2, "name": "t", )" + shading + R"("nodes": [)" +
                              nodes + "]}");
    EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics[0].format());
    return r.graph;
}

std::set<std::string> sources(const codegen::PassPlan& plan) {
    std::set<std::string> out;
    for (const codegen::Pass& p : plan.passes) out.insert(p.program.fragmentSource);
    return out;
}

const codegen::UniformInfo* uniformOf(const codegen::Pass& pass, const std::string& input) {
    for (const codegen::UniformInfo& u : pass.program.uniforms)
        if (u.input == input) return &u;
    return nullptr;
}

const char* kBumpy = R"(
    {"id": "uv", "type": "uv_transform", "inputs": {"scale": [2, 1]}},
    {"id": "n", "type": "noise", "inputs": {"uv": {"link": "uv.uv"}, "scale": 40}},
    {"id": "bump", "type": "bump", "inputs": {"height": {"link": "n.value"}, "strength": 0.01}},
    {"id": "shade", "type": "blinn_phong", "inputs": {"normal": {"link": "bump.normal"}}},
    {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})";

TEST(PassPlan, EveryExamplesPassesAreValidGlsl) {
    for (const std::string& file : testing_support::exampleFiles()) {
        SCOPED_TRACE(file);
        const LoadResult loaded = loadGraphFile(testing_support::examplesDir() / file);
        ASSERT_TRUE(loaded.ok());
        const codegen::PassPlanResult r = codegen::planPasses(loaded.graph, NodeRegistry::builtin());
        if (loaded.graph.shading == Shading::Vertex) {
            EXPECT_NE(r.fallback.find("per-vertex"), std::string::npos) << r.fallback;
            continue;
        }
        ASSERT_TRUE(r.ok()) << r.fallback;
        ASSERT_GE(r.plan.result, 0);
        EXPECT_EQ(r.plan.passes.back().target, r.plan.result) << "the output node's pass is the last";
        for (const std::string& source : sources(r.plan)) {
            EXPECT_EQ(codegen::glslangLog(source, codegen::Stage::Fragment), "") << source;
        }
        std::set<std::string> generic;
        for (const codegen::Pass& p : r.plan.passes)
            if (!p.generic.fragmentSource.empty()) generic.insert(p.generic.fragmentSource);
        for (const std::string& source : generic) EXPECT_EQ(codegen::glslangLog(source, codegen::Stage::Fragment), "") << source;
        EXPECT_EQ(codegen::glslangLog(r.plan.passes.front().program.vertexSource, codegen::Stage::Vertex), "");
    }
}

TEST(PassPlan, AFunctionInputsSubgraphRunsOncePerSampleAtItsCoordinate) {
    const codegen::PassPlanResult r = codegen::planPasses(parsed(kBumpy), NodeRegistry::builtin());
    ASSERT_TRUE(r.ok()) << r.fallback;
    auto count = [&](const std::string& node) {
        return std::count_if(r.plan.passes.begin(), r.plan.passes.end(),
                             [&](const codegen::Pass& p) { return p.node == node; });
    };
    EXPECT_EQ(count("n"), 4) << "noise at each of bump's four offset coordinates";
    EXPECT_EQ(count("uv"), 4);
    EXPECT_EQ(count("bump"), 5) << "four sample coordinates and the bumped normal";
    EXPECT_EQ(count("shade"), 1);
    EXPECT_EQ(r.plan.passes.size(), 15u);
    std::set<int> coordinates;
    for (const codegen::Pass& p : r.plan.passes) {
        if (p.node == "n") coordinates.insert(p.texcoord);
        if (p.node == "shade" || p.node == "out") {
            EXPECT_EQ(p.texcoord, -1) << "the main coordinate";
        }
    }
    EXPECT_EQ(coordinates.size(), 4u) << "each sample its own coordinate";
    EXPECT_EQ(coordinates.count(-1), 0u);
    // A value is read only after it is written, and freed after its last reader.
    std::vector<int> writtenAt(static_cast<size_t>(r.plan.valueCount), -1);
    for (size_t p = 0; p < r.plan.passes.size(); ++p) {
        for (int v : r.plan.passes[p].inputs) {
            if (v >= 0) {
                EXPECT_GE(writtenAt[static_cast<size_t>(v)], 0);
            }
        }
        writtenAt[static_cast<size_t>(r.plan.passes[p].target)] = static_cast<int>(p);
    }
    for (int v = 0; v < r.plan.valueCount; ++v)
        if (v != r.plan.result) {
            EXPECT_GT(r.plan.lastRead[static_cast<size_t>(v)], writtenAt[static_cast<size_t>(v)]);
        }
}

// Linking a height into bump, or a value into an input its sample coordinates read, keeps every
// pass's generic program: each sample has a slot of its own, read through a choice of it and the
// function input's constant, linked or not.
TEST(PassPlan, LinkingAFunctionInputKeepsItsNodesGenericPrograms) {
    auto plan = [](const std::string& bump) {
        codegen::PassPlanResult r = codegen::planPasses(parsed(R"(
            {"id": "n", "type": "noise", "inputs": {"scale": 40}},
            {"id": "d", "type": "constant", "inputs": {"value": 0.002}},
            {"id": "bump", "type": "bump", "inputs": {)" + bump + R"(}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "bump.normal"}}})"),
                                                        NodeRegistry::builtin());
        EXPECT_TRUE(r.ok()) << r.fallback;
        return r;
    };
    // The generic programs of bump's passes, by output ("normal", "height#0", ...).
    auto generics = [](const codegen::PassPlanResult& r) {
        std::map<std::string, std::string> out;
        for (const codegen::Pass& p : r.plan.passes)
            if (p.node == "bump") {
                EXPECT_FALSE(p.generic.fragmentSource.empty()) << p.output;
                EXPECT_EQ(codegen::glslangLog(p.generic.fragmentSource, codegen::Stage::Fragment), "") << p.output;
                out[p.output] = p.generic.fragmentSource;
            }
        return out;
    };
    const auto unlinked = generics(plan(R"("height": 0.5, "strength": 0.1)"));
    const codegen::PassPlanResult heightLinked = plan(R"("height": {"link": "n.value"}, "strength": 0.1)");
    const auto linked = generics(heightLinked);
    const auto deltaLinked = generics(plan(R"("height": {"link": "n.value"}, "delta": {"link": "d.value"})"));
    ASSERT_EQ(unlinked.size(), 1u) << "an unlinked height has no samples to draw";
    ASSERT_EQ(linked.size(), 5u) << "four sample coordinates and the normal";
    EXPECT_EQ(linked.at("normal"), unlinked.at("normal"));
    EXPECT_EQ(deltaLinked, linked);
    for (const codegen::Pass& p : heightLinked.plan.passes)
        if (p.node == "bump" && p.output == "normal") {
            ASSERT_EQ(p.inputs.size(), 8u) << "four inputs, then four samples";
            for (size_t k = 4; k < 8; ++k) EXPECT_GE(p.inputs[k], 0);
            EXPECT_EQ(p.scalarInputs, 0xF0u) << "each sample's slot holds a float";
        }
}

TEST(PassPlan, AValueEditChangesUniformsAndATopologyEditNoNewKindOfProgram) {
    const codegen::PassPlanResult before = codegen::planPasses(parsed(kBumpy), NodeRegistry::builtin());
    ASSERT_TRUE(before.ok());
    std::string edited = kBumpy;
    edited.replace(edited.find("\"scale\": 40"), 11, "\"scale\": 25");
    const codegen::PassPlanResult value = codegen::planPasses(parsed(edited), NodeRegistry::builtin());
    ASSERT_TRUE(value.ok());
    EXPECT_EQ(sources(value.plan), sources(before.plan));
    Graph renamed = parsed(kBumpy);
    renamed.name = "another name";
    EXPECT_EQ(sources(codegen::planPasses(renamed, NodeRegistry::builtin()).plan), sources(before.plan));
    for (size_t p = 0; p < value.plan.passes.size(); ++p) {
        if (value.plan.passes[p].node != "n") continue;
        ASSERT_NE(uniformOf(value.plan.passes[p], "scale"), nullptr);
        EXPECT_EQ(uniformOf(value.plan.passes[p], "scale")->value[0], 25.0f);
    }
    // Two chains of the same kinds of node in the other order: the same programs.
    const char* ab = R"({"id": "c", "type": "checker", "inputs": {"scale": 4}},
        {"id": "a", "type": "add", "inputs": {"a": {"link": "c.color"}, "b": [0.1, 0.1, 0.1]}},
        {"id": "m", "type": "multiply", "inputs": {"a": {"link": "a.value"}, "b": [0.5, 1, 1]}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "m.value"}}})";
    const char* ba = R"({"id": "c", "type": "checker", "inputs": {"scale": 4}},
        {"id": "m", "type": "multiply", "inputs": {"a": {"link": "c.color"}, "b": [0.5, 1, 1]}},
        {"id": "a", "type": "add", "inputs": {"a": {"link": "m.value"}, "b": [0.1, 0.1, 0.1]}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "a.value"}}})";
    const codegen::PassPlanResult first = codegen::planPasses(parsed(ab), NodeRegistry::builtin());
    const codegen::PassPlanResult second = codegen::planPasses(parsed(ba), NodeRegistry::builtin());
    ASSERT_TRUE(first.ok() && second.ok());
    EXPECT_EQ(sources(first.plan), sources(second.plan));
    EXPECT_EQ(first.plan.passes.size(), 4u);
}

// The source of the generic program of `node`'s pass (its first) in `plan`.
std::string passSource(const codegen::PassPlan& plan, const std::string& node) {
    for (const codegen::Pass& p : plan.passes)
        if (p.node == node) return p.generic.fragmentSource;
    return "";
}

TEST(PassPlan, LinkingIntoANodeOrUnlinkingItKeepsItsGenericProgram) {
    // Blinn-Phong with its inputs at their defaults, then with its diffuse and specular colours
    // linked (a vec3, and a float broadcast to a vec3).
    const codegen::PassPlanResult alone = codegen::planPasses(parsed(R"(
        {"id": "shade", "type": "blinn_phong", "inputs": {"kd": [0.8, 0.2, 0.1]}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})"), NodeRegistry::builtin());
    const codegen::PassPlanResult linked = codegen::planPasses(parsed(R"(
        {"id": "c", "type": "checker", "inputs": {"scale": 4}},
        {"id": "f", "type": "fresnel"},
        {"id": "shade", "type": "blinn_phong", "inputs": {"kd": {"link": "c.color"}, "ks": {"link": "f.value"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}, "alpha": {"link": "f.value"}}})"),
        NodeRegistry::builtin());
    for (const codegen::PassPlanResult* r : {&alone, &linked}) {
        ASSERT_TRUE(r->ok()) << r->fallback;
    }
    ASSERT_NE(passSource(alone.plan, "shade"), "");
    EXPECT_EQ(passSource(linked.plan, "shade"), passSource(alone.plan, "shade"));
    EXPECT_EQ(passSource(linked.plan, "out"), passSource(alone.plan, "out"));

    // What differs is data: the slots bound, and which of them hold a float.
    const codegen::Pass* shade = nullptr;
    for (const codegen::Pass& p : linked.plan.passes)
        if (p.node == "shade") shade = &p;
    const graph::NodeDefinition* def = NodeRegistry::builtin().find("blinn_phong");
    ASSERT_TRUE(shade && def);
    const size_t kd = static_cast<size_t>(def->inputIndex("kd"));
    const size_t ks = static_cast<size_t>(def->inputIndex("ks"));
    ASSERT_EQ(shade->inputs.size(), def->inputs.size());
    for (size_t k = 0; k < shade->inputs.size(); ++k) {
        EXPECT_EQ(shade->inputs[k] >= 0, k == kd || k == ks) << def->inputs[k].name;
    }
    EXPECT_EQ(shade->scalarInputs, 1u << ks) << "fresnel's float";

    // A generic input: a float constant, a vec3 constant and a linked float are one kind, the
    // constant held at the input's type.
    auto added = [](const std::string& b) {
        return codegen::planPasses(parsed(R"({"id": "c", "type": "checker"}, {"id": "f", "type": "fresnel"},
            {"id": "a", "type": "add", "inputs": {"a": {"link": "c.color"}, "b": )" + b + R"(}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "a.value"}}})"), NodeRegistry::builtin());
    };
    const codegen::PassPlanResult scalar = added("0.5"), vector = added("[0.1, 0.2, 0.3]"),
                                  linkedFloat = added(R"({"link": "f.value"})");
    for (const codegen::PassPlanResult* r : {&scalar, &vector, &linkedFloat}) {
        ASSERT_TRUE(r->ok()) << r->fallback;
    }
    ASSERT_NE(passSource(scalar.plan, "a"), "");
    EXPECT_EQ(passSource(vector.plan, "a"), passSource(scalar.plan, "a"));
    EXPECT_EQ(passSource(linkedFloat.plan, "a"), passSource(scalar.plan, "a"));
    for (const codegen::Pass& p : scalar.plan.passes)
        if (p.node == "a") {
            const codegen::UniformInfo* b = nullptr;
            for (const codegen::UniformInfo& u : p.generic.uniforms)
                if (u.input == "b") b = &u;
            ASSERT_NE(b, nullptr);
            EXPECT_EQ(b->type, graph::ValueType::Vec3);
            EXPECT_EQ(b->value[2], 0.5f) << "broadcast, as the compiled program's coercion does";
            const codegen::UniformInfo* own = uniformOf(p, "b");
            ASSERT_NE(own, nullptr);
            EXPECT_EQ(own->type, graph::ValueType::Float) << "its own program reads the float, as the compiled one";
        }
}

// An input with a context default (the normal, the texture coordinate) reads the context until a
// constant is typed into it (the inspector's "set"): a uniform bit says which, so the pass's
// generic program, and a muted node's pass that passes such an input on, stay the same.
TEST(PassPlan, TypingAConstantIntoAnInputWithAContextDefaultKeepsItsProgram) {
    auto planned = [](const std::string& normal, const std::string& uv) {
        return codegen::planPasses(parsed(R"(
            {"id": "c", "type": "checker", "inputs": {)" + uv + R"(}},
            {"id": "pass", "type": "uv_transform", "mute": true, "inputs": {)" + uv + R"(}},
            {"id": "s", "type": "stripes", "inputs": {"uv": {"link": "pass.uv"}}},
            {"id": "h", "type": "noise"},
            {"id": "b", "type": "bump", "inputs": {"height": {"link": "h.value"}}},
            {"id": "shade", "type": "blinn_phong", "inputs": {"kd": {"link": "c.color"}, "ks": {"link": "s.color"})" +
                                              normal + R"(}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "shade.color"}}})"),
                                   NodeRegistry::builtin());
    };
    const codegen::PassPlanResult context = planned("", ""),
                                  typed = planned(R"(, "normal": [0, 0, 1])", R"("uv": [0.25, 0.75])");
    for (const codegen::PassPlanResult* r : {&context, &typed}) {
        ASSERT_TRUE(r->ok()) << r->fallback;
    }
    auto pass = [](const codegen::PassPlan& plan, const std::string& node) -> const codegen::Pass* {
        for (const codegen::Pass& p : plan.passes)
            if (p.node == node) return &p;
        return nullptr;
    };
    const graph::NodeDefinition* phong = NodeRegistry::builtin().find("blinn_phong");
    const graph::NodeDefinition* checker = NodeRegistry::builtin().find("checker");
    ASSERT_TRUE(phong && checker);
    const unsigned normalBit = 1u << phong->inputIndex("normal"), uvBit = 1u << checker->inputIndex("uv");
    for (const char* node : {"shade", "c"}) {
        SCOPED_TRACE(node);
        const codegen::Pass *a = pass(context.plan, node), *b = pass(typed.plan, node);
        ASSERT_TRUE(a && b);
        ASSERT_NE(a->generic.fragmentSource, "");
        EXPECT_EQ(b->generic.fragmentSource, a->generic.fragmentSource);
        EXPECT_NE(b->program.fragmentSource, a->program.fragmentSource) << "its own program reads the constant";
        EXPECT_EQ(a->constantInputs, 0u);
    }
    EXPECT_EQ(pass(typed.plan, "shade")->constantInputs, normalBit);
    EXPECT_EQ(pass(typed.plan, "c")->constantInputs, uvBit);
    const codegen::PassPlanResult linked = planned(R"(, "normal": {"link": "b.normal"})", "");
    ASSERT_TRUE(linked.ok()) << linked.fallback;
    EXPECT_EQ(pass(linked.plan, "shade")->constantInputs, 0u) << "a linked normal reads its slot";
    EXPECT_GE(pass(linked.plan, "shade")->inputs[static_cast<size_t>(phong->inputIndex("normal"))], 0);
    EXPECT_EQ(pass(linked.plan, "shade")->generic.fragmentSource, pass(context.plan, "shade")->generic.fragmentSource);

    // The muted uv_transform passes its uv on: the context's texture coordinate, or the constant.
    const codegen::Pass *a = pass(context.plan, "pass"), *b = pass(typed.plan, "pass");
    ASSERT_TRUE(a && b);
    EXPECT_EQ(b->program.fragmentSource, a->program.fragmentSource);
    EXPECT_EQ(a->constantInputs, 0u);
    EXPECT_EQ(b->constantInputs, 1u);
    const codegen::UniformInfo* uv = uniformOf(*b, "uv");
    ASSERT_NE(uv, nullptr) << "named as the node's input";
    EXPECT_EQ(uv->value[0], 0.25f);
    EXPECT_EQ(uv->value[1], 0.75f);
}

TEST(PassPlan, GroupsAreEvaluatedAsTheirNodesAndPerVertexShadingFallsBack) {
    const LoadResult grouped = loadGraphFile(testing_support::examplesDir() / "grouped_orange.json");
    ASSERT_TRUE(grouped.ok());
    const codegen::PassPlanResult r = codegen::planPasses(grouped.graph, NodeRegistry::builtin());
    ASSERT_TRUE(r.ok()) << r.fallback;
    for (const codegen::Pass& p : r.plan.passes) {
        const Node* drawn = grouped.graph.find(p.node);
        EXPECT_FALSE(drawn && grouped.graph.findGroup(drawn->type)) << "instance \"" << p.node << "\" is drawn as its nodes";
    }
    std::vector<std::string> everyNode;
    for (const Node& n : grouped.graph.nodes) everyNode.push_back(n.id);
    const codegen::PassPlanResult shown = codegen::planPasses(grouped.graph, NodeRegistry::builtin(), everyNode);
    ASSERT_TRUE(shown.ok());
    for (const codegen::ShownValue& s : shown.plan.shown) {
        const Node* n = grouped.graph.find(s.node);
        ASSERT_NE(n, nullptr);
        EXPECT_EQ(grouped.graph.findGroup(n->type), nullptr) << "an instance's id may go to one of its nodes: not shown";
    }
    EXPECT_EQ(shown.plan.resultPasses, r.plan.passes.size()) << "the output's passes first, the shown ones after";

    // A muted instance passes an input on as a muted node does: it is not dissolved, none of its
    // nodes is drawn.
    Graph muted = grouped.graph;
    for (Node& n : muted.nodes)
        if (muted.findGroup(n.type)) {
            n.mute = true;
            break;
        }
    const codegen::PassPlanResult mutedPlan = codegen::planPasses(muted, NodeRegistry::builtin());
    ASSERT_TRUE(mutedPlan.ok()) << mutedPlan.fallback;
    EXPECT_LT(mutedPlan.plan.passes.size(), r.plan.passes.size()) << "its nodes are not drawn";

    const codegen::PassPlanResult vertex =
        codegen::planPasses(parsed(kBumpy, R"("shading": "vertex", )"), NodeRegistry::builtin());
    EXPECT_FALSE(vertex.ok());
    EXPECT_NE(vertex.fallback.find("per-vertex"), std::string::npos);
}

// A muted node or a reroute computes nothing: its output is the value it passes on (the compiled
// program's pass-through), so muting or unmuting needs no program of a new kind. Where that value
// is linked and of the output's type it is the upstream value itself; else one choice pass, whose
// program depends only on the value's type (and context default), not on the node.
TEST(PassPlan, AMutedNodeOrARerouteHasNoProgramOfItsOwn) {
    const Graph linked = parsed(R"(
        {"id": "c", "type": "checker"},
        {"id": "r", "type": "reroute", "inputs": {"in": {"link": "c.color"}}},
        {"id": "tint", "type": "multiply", "mute": true, "inputs": {"a": [0.5, 0.5, 0.5], "b": {"link": "r.out"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "tint.value"}}})");
    const codegen::PassPlanResult a = codegen::planPasses(linked, NodeRegistry::builtin(), {"c", "r", "tint"});
    ASSERT_TRUE(a.ok()) << a.fallback;
    ASSERT_EQ(a.plan.passes.size(), 2u) << "checker's and the output's";
    EXPECT_EQ(a.plan.passes[0].node, "c");
    ASSERT_EQ(a.plan.shown.size(), 3u);
    EXPECT_EQ(a.plan.shown[1].value, a.plan.shown[0].value) << "the reroute shows the checker's value";
    EXPECT_EQ(a.plan.shown[2].value, a.plan.shown[0].value) << "so does the muted multiply";

    auto mutedAlone = [](const std::string& type, const std::string& inputs) {
        return parsed(R"({"id": "tint", "type": ")" + type + R"(", "mute": true, "inputs": {)" + inputs + R"(}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "tint.value"}}})");
    };
    const codegen::PassPlanResult own =
        codegen::planPasses(mutedAlone("multiply", R"("a": [0.5, 0.25, 1], "b": [2, 2, 2])"), NodeRegistry::builtin());
    ASSERT_TRUE(own.ok()) << own.fallback;
    ASSERT_EQ(own.plan.passes.size(), 2u);
    const codegen::Pass& choice = own.plan.passes[0];
    EXPECT_EQ(choice.node, "tint");
    EXPECT_EQ(choice.inputs, std::vector<int>{-1}) << "the input's own value, not a slot";
    const codegen::UniformInfo* u = uniformOf(choice, "a");
    ASSERT_NE(u, nullptr) << "a's value is the pass's uniform, named as the node's input";
    EXPECT_EQ(u->type, ValueType::Vec3);
    EXPECT_EQ(u->value, (std::array<float, 4>{0.5f, 0.25f, 1.0f, 0.0f}));
    const codegen::PassPlanResult other =
        codegen::planPasses(mutedAlone("add", R"("a": [0.1, 0.2, 0.3])"), NodeRegistry::builtin());
    ASSERT_TRUE(other.ok()) << other.fallback;
    EXPECT_EQ(other.plan.passes[0].program.fragmentSource, choice.program.fragmentSource)
        << "the same program for another muted node of the type";

    // A float linked into a vec3 input: broadcast through the same program's slot.
    const codegen::PassPlanResult coerced = codegen::planPasses(
        parsed(R"({"id": "n", "type": "noise"},
            {"id": "tint", "type": "multiply", "mute": true, "inputs": {"a": {"link": "n.value"}, "b": [1, 1, 1]}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "tint.value"}}})"),
        NodeRegistry::builtin());
    ASSERT_TRUE(coerced.ok()) << coerced.fallback;
    ASSERT_EQ(coerced.plan.passes.size(), 3u);
    EXPECT_EQ(coerced.plan.passes[1].inputs, std::vector<int>{coerced.plan.passes[0].target});
    EXPECT_EQ(coerced.plan.passes[1].scalarInputs, 1u);
    EXPECT_EQ(coerced.plan.passes[1].program.fragmentSource, choice.program.fragmentSource);

    // No input of the output's type (split's outputs are floats, its input a vec3): a zero.
    const codegen::PassPlanResult zero = codegen::planPasses(
        parsed(R"({"id": "c", "type": "color"},
            {"id": "s", "type": "split", "mute": true, "inputs": {"v": {"link": "c.color"}}},
            {"id": "v", "type": "combine", "inputs": {"x": {"link": "s.x"}, "y": {"link": "s.y"}, "z": 1}},
            {"id": "out", "type": "output", "inputs": {"color": {"link": "v.value"}}})"),
        NodeRegistry::builtin());
    ASSERT_TRUE(zero.ok()) << zero.fallback;
    for (const codegen::Pass& p : zero.plan.passes) EXPECT_NE(p.node, "c") << "the colour feeds nothing now";
    size_t zeros = 0;
    for (const codegen::Pass& p : zero.plan.passes)
        if (p.node == "s") {
            ++zeros;
            EXPECT_EQ(p.type, ValueType::Float);
            for (const codegen::UniformInfo& v : p.program.uniforms) EXPECT_EQ(v.value, (std::array<float, 4>{}));
        }
    EXPECT_EQ(zeros, 2u) << "x and y";
    for (const codegen::Pass& p : own.plan.passes) EXPECT_TRUE(p.generic.fragmentSource.empty() || p.node == "out");
    for (const std::string& source : sources(zero.plan)) EXPECT_EQ(codegen::glslangLog(source, codegen::Stage::Fragment), "");
    for (const std::string& source : sources(coerced.plan)) EXPECT_EQ(codegen::glslangLog(source, codegen::Stage::Fragment), "");
}

// The evaluator's memory: values live from their pass to their last reader, so a long chain holds
// a few textures at once, not one per node. A 1,000-node chain with every node shown (its
// thumbnail) at a 512^2 preview: the live values' RGBA float textures (4 MB each) and the
// G-buffer's five stay far under issue 10's 256 MB.
TEST(PassPlan, ValuesAreFreedAfterTheirLastReaderSoAChainHoldsAFew) {
    std::string nodes = R"({"id": "n0", "type": "checker", "inputs": {"scale": 4}})";
    std::vector<std::string> shown = {"n0"};
    for (int k = 1; k < 1000; ++k) {
        const std::string id = "n" + std::to_string(k), previous = "n" + std::to_string(k - 1);
        nodes += R"(, {"id": ")" + id + R"(", "type": "add", "inputs": {"a": {"link": ")" + previous +
                 (k == 1 ? ".color" : ".value") + R"("}, "b": [0.001, 0, 0]}})";
        shown.push_back(id);
    }
    nodes += R"(, {"id": "out", "type": "output", "inputs": {"color": {"link": "n999.value"}}})";
    const codegen::PassPlanResult r = codegen::planPasses(parsed(nodes), NodeRegistry::builtin(), shown);
    ASSERT_TRUE(r.ok()) << r.fallback;
    EXPECT_EQ(r.plan.passes.size(), 1001u);
    EXPECT_EQ(r.plan.shown.size(), 1000u);
    EXPECT_EQ(sources(r.plan).size(), 3u) << "checker, add (of vec3s), output: one program per kind";
    int live = 0, peak = 0;
    std::vector<bool> alive(static_cast<size_t>(r.plan.valueCount), false);
    for (size_t p = 0; p < r.plan.passes.size(); ++p) {
        alive[static_cast<size_t>(r.plan.passes[p].target)] = true;
        peak = std::max(peak, ++live);
        for (int v = 0; v < r.plan.valueCount; ++v)
            if (alive[static_cast<size_t>(v)] && r.plan.lastRead[static_cast<size_t>(v)] == static_cast<int>(p)) {
                alive[static_cast<size_t>(v)] = false;
                --live;
            }
    }
    EXPECT_LE(peak, 3);
    const double megabytes = (peak + 5 + 1) * 512.0 * 512.0 * 16.0 / (1024.0 * 1024.0);  // + G-buffer, result
    EXPECT_LT(megabytes, 256.0);
}

// A very deep graph is the compiled program's: planning stops at kMaxPasses, with its own stack
// (a recursion per node overflowed the thread's at 1,000 nodes under AddressSanitizer).
TEST(PassPlan, AVeryDeepGraphFallsBackWithoutExhaustingTheStack) {
    std::string nodes = R"({"id": "n0", "type": "constant", "settings": {"type": "float"}, "inputs": {"value": 0.5}})";
    for (int k = 1; k < 20000; ++k)
        nodes += R"(, {"id": "n)" + std::to_string(k) + R"(", "type": "sin", "inputs": {"x": {"link": "n)" +
                 std::to_string(k - 1) + R"(.value"}}})";
    nodes += R"(, {"id": "out", "type": "output", "inputs": {"color": {"link": "n19999.value"}}})";
    const codegen::PassPlanResult r = codegen::planPasses(parsed(nodes), NodeRegistry::builtin());
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.fallback.find("more than 2048 passes"), std::string::npos) << r.fallback;
}

TEST(PassPlan, AnInvalidGraphGivesValidationsErrors) {
    const Graph g = parsed(R"({"id": "a", "type": "add", "inputs": {"a": {"link": "a.value"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "a.value"}}})");
    const codegen::PassPlanResult r = codegen::planPasses(g, NodeRegistry::builtin());
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(hasErrors(r.diagnostics));
    EXPECT_TRUE(r.plan.passes.empty());
}

}  // namespace
