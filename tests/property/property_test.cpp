// Properties of random valid graphs: validation passes, codegen succeeds (also cut at a node, as
// the editor's thumbnails are), glslang accepts, and load-save-load is byte-identical.
#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "codegen/glsl_check.h"
#include "graph/json_io.h"
#include "graph/node_registry.h"
#include "graph/validate.h"
#include "tests/property/property_support.h"
#include "tests/property/random_graph.h"

namespace {

using namespace graph;

std::string messages(const std::vector<Diagnostic>& diagnostics) {
    std::string out;
    for (const auto& d : diagnostics) out += d.format() + "\n";
    return out;
}

TEST(Property, RandomGraphsValidateGenerateCompileAndRoundTrip) {
    const NodeRegistry& registry = NodeRegistry::builtin();
    const int count = proptest::propertyCount();
    size_t nodes = 0, lines = 0;
    for (int k = 0; k < count; ++k) {
        const uint64_t seed = proptest::firstSeed() + static_cast<uint64_t>(k);
        const Graph g = proptest::randomGraph(seed);
        const proptest::KeepOnFailure keep("property", seed, g);
        SCOPED_TRACE(proptest::rerunHint(seed));
        nodes += g.nodes.size();

        const auto problems = validateGraph(g, registry);
        ASSERT_TRUE(problems.empty()) << messages(problems);

        const codegen::Result r = codegen::generate(g, registry);
        ASSERT_TRUE(r.ok()) << messages(r.diagnostics);
        lines +=
            static_cast<size_t>(std::count(r.program.fragmentSource.begin(), r.program.fragmentSource.end(), '\n'));
        const auto rejected = codegen::checkWithGlslang(r.program, g);
        ASSERT_TRUE(rejected.empty()) << messages(rejected) << r.program.fragmentSource << r.program.vertexSource;

        const std::string saved = serializeGraph(g);
        const LoadResult loaded = parseGraph(saved, "saved.json", g.baseDir);
        ASSERT_TRUE(loaded.ok()) << messages(loaded.diagnostics);
        EXPECT_EQ(serializeGraph(loaded.graph), saved);
        const codegen::Result again = codegen::generate(loaded.graph, registry);
        EXPECT_EQ(again.program.fragmentSource, r.program.fragmentSource) << "the loaded graph compiles differently";
        EXPECT_EQ(again.program.vertexSource, r.program.vertexSource);

        // Two nodes' previews, as the editor's thumbnails compile them.
        proptest::Rng rng(seed);
        for (int p = 0; p < 2; ++p) {
            const Node& n = g.nodes[rng.below(g.nodes.size())];
            const NodeDefinition* def = registry.resolve(n);
            if (def->outputs.empty()) continue;
            codegen::Options options;
            options.root = Link{n.id, def->outputs[rng.below(def->outputs.size())].name};
            options.initializeUniforms = false;
            const codegen::Result preview = codegen::generate(g, registry, options);
            ASSERT_TRUE(preview.ok()) << "preview of " << n.id << ": " << messages(preview.diagnostics);
            const auto previewRejected = codegen::checkWithGlslang(preview.program, g);
            ASSERT_TRUE(previewRejected.empty()) << "preview of " << n.id << ": " << messages(previewRejected);
        }
        if (HasFatalFailure()) return;
    }
    std::cout << count << " graphs from seed " << proptest::firstSeed() << ", " << nodes << " nodes, " << lines
              << " fragment shader lines\n";
}

TEST(Property, GeneratorIsReproducible) {
    for (uint64_t seed : {1ull, 42ull, 1234567ull})
        EXPECT_EQ(serializeGraph(proptest::randomGraph(seed)), serializeGraph(proptest::randomGraph(seed)));
    EXPECT_NE(serializeGraph(proptest::randomGraph(1)), serializeGraph(proptest::randomGraph(2)));
}

}  // namespace
