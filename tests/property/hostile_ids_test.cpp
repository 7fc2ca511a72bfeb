// Node ids (and graph names) cannot inject GLSL: random valid graphs whose ids are made of newlines,
// comment and preprocessor markers, quotes, unicode, GLSL-reserved names and very long runs still
// pass glslang, and outside // comments their GLSL is what the same graph with plain ids gives.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "codegen/codegen.h"
#include "codegen/glsl_check.h"
#include "graph/node_registry.h"
#include "graph/validate.h"
#include "tests/property/property_support.h"
#include "tests/property/random_graph.h"

namespace {

using namespace graph;

// The same graph with ids n0, n1, ... and a plain name.
Graph withPlainIds(const Graph& g) {
    Graph p = g;
    p.name = "plain";
    std::unordered_map<std::string, std::string> renamed;
    for (size_t i = 0; i < p.nodes.size(); ++i) {
        renamed[p.nodes[i].id] = "n" + std::to_string(i);
        p.nodes[i].id = "n" + std::to_string(i);
    }
    for (auto& n : p.nodes)
        for (auto& [name, value] : n.inputs)
            if (auto* link = std::get_if<Link>(&value)) link->node = renamed.at(link->node);
    return p;
}

struct Shape {
    size_t lines = 0;
    size_t directives = 0;                 // lines starting with '#'
    std::set<std::string> reserved;        // identifiers starting with gl_ or holding __
    std::set<unsigned char> unusualBytes;  // outside printable ASCII (tab and newline aside)
    std::set<std::string> markers;         // comment openers and quotes outside // comments
};

Shape shapeOf(const std::string& source) {
    Shape s;
    const std::string code = proptest::withoutLineComments(source);
    s.lines = static_cast<size_t>(std::count(source.begin(), source.end(), '\n'));
    size_t start = 0;
    while (start < code.size()) {
        const size_t first = code.find_first_not_of(" \t", start);
        if (first != std::string::npos && code[first] == '#') ++s.directives;
        start = code.find('\n', start) + 1;
    }
    static const std::regex identifier("[A-Za-z_][A-Za-z0-9_]*");
    for (std::sregex_iterator it(code.begin(), code.end(), identifier), end; it != end; ++it) {
        const std::string t = it->str();
        if (t.rfind("gl_", 0) == 0 || t.find("__") != std::string::npos) s.reserved.insert(t);
    }
    for (unsigned char c : code)
        if ((c < 0x20 && c != '\n' && c != '\t') || c >= 0x7f) s.unusualBytes.insert(c);
    for (const char* m : {"/*", "*/", "\"", "'", "\\"})
        if (code.find(m) != std::string::npos) s.markers.insert(m);
    return s;
}

void expectSameShape(const std::string& hostile, const std::string& plain, const Graph& g, const char* stage) {
    SCOPED_TRACE(stage);
    const Shape h = shapeOf(hostile), p = shapeOf(plain);
    EXPECT_EQ(h.lines, p.lines) << "an id added or removed lines";
    EXPECT_EQ(h.directives, p.directives) << "an id added a preprocessor line";
    EXPECT_EQ(h.reserved, p.reserved) << "an id made a reserved identifier (gl_ prefix or __)";
    EXPECT_EQ(h.unusualBytes, p.unusualBytes) << "an id put control or non-ASCII bytes in the code";
    EXPECT_EQ(h.markers, p.markers) << "an id put a comment marker or a quote in the code";
    // An id that could end a comment, start a directive or a string, or bring bytes GLSL does not
    // have must not appear in the code, unless the same graph with plain ids has that text too
    // (an id "\n" or "*/" is everywhere; ids of plain punctuation like "(" or "=" are not checked).
    const std::string code = proptest::withoutLineComments(hostile);
    const std::string plainCode = proptest::withoutLineComments(plain);
    auto dangerous = [](const std::string& id) {
        for (const char* m : {"\n", "\r", "\"", "'", "\\", "/*", "*/", "//"})
            if (id.find(m) != std::string::npos) return true;
        return std::any_of(id.begin(), id.end(), [](char c) {
            const auto u = static_cast<unsigned char>(c);
            return u < 0x20 || u >= 0x7f;
        });
    };
    for (const auto& n : g.nodes) {
        if (dangerous(n.id) && plainCode.find(n.id) == std::string::npos) {
            EXPECT_EQ(code.find(n.id), std::string::npos) << "id " << Json(n.id).dump() << " appears verbatim in code";
        }
    }
}

TEST(HostileIds, NeverReachGlslOutsideComments) {
    const NodeRegistry& registry = NodeRegistry::builtin();
    proptest::GeneratorOptions options;
    options.hostileIds = true;
    options.maxNodes = 40;
    const int count = proptest::propertyCount();
    for (int k = 0; k < count; ++k) {
        const uint64_t seed = proptest::firstSeed() + static_cast<uint64_t>(k);
        const Graph g = proptest::randomGraph(seed, options);
        const proptest::KeepOnFailure keep("hostile_ids", seed, g);
        SCOPED_TRACE(proptest::rerunHint(seed));
        const auto problems = validateGraph(g, registry);
        ASSERT_TRUE(problems.empty()) << problems[0].format();
        const codegen::Result r = codegen::generate(g, registry);
        ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
        const auto rejected = codegen::checkWithGlslang(r.program, g);
        ASSERT_TRUE(rejected.empty()) << rejected[0].message << "\n"
                                      << r.program.fragmentSource << r.program.vertexSource;

        const codegen::Result plain = codegen::generate(withPlainIds(g), registry);
        ASSERT_TRUE(plain.ok());
        expectSameShape(r.program.fragmentSource, plain.program.fragmentSource, g, "fragment");
        expectSameShape(r.program.vertexSource, plain.program.vertexSource, g, "vertex");
        static const std::regex glslName("[A-Za-z][A-Za-z0-9_]{0,254}");
        for (const auto& u : r.program.uniforms) EXPECT_TRUE(std::regex_match(u.name, glslName)) << u.name;
        for (const auto& s : r.program.samplers) EXPECT_TRUE(std::regex_match(s.name, glslName)) << s.name;
        if (HasFatalFailure()) return;
    }
}

TEST(HostileIds, EachPieceAloneAsAnId) {
    // One node per hostile piece, all into one add chain: every piece at least once.
    proptest::Rng rng(7);
    Graph g;
    std::string previous;
    for (int k = 0; k < 200; ++k) {
        Node n;
        do n.id = proptest::hostileId(rng);
        while (n.id.empty() || g.find(n.id));
        n.type = "add";
        if (!previous.empty()) n.setInput("a", Link{previous, "value"});
        previous = n.id;
        g.nodes.push_back(n);
    }
    Node out;
    out.id = "out";
    out.type = "output";
    out.setInput("color", Link{previous, "value"});
    g.nodes.push_back(out);
    const codegen::Result r = codegen::generate(g, NodeRegistry::builtin());
    ASSERT_TRUE(r.ok()) << r.diagnostics[0].format();
    const auto rejected = codegen::checkWithGlslang(r.program, g);
    EXPECT_TRUE(rejected.empty()) << rejected[0].message;
    expectSameShape(r.program.fragmentSource,
                    codegen::generate(withPlainIds(g), NodeRegistry::builtin()).program.fragmentSource, g, "fragment");
}

}  // namespace
