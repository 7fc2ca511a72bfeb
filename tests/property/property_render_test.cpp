// Mesa compiles and links every random valid graph of property_test.cpp (same seeds) and draws it:
// a 16x16 image through the whole pipeline, as `shadegraph render` does.
#include <gtest/gtest.h>

#include "tests/property/property_support.h"
#include "tests/property/random_graph.h"
#include "tests/render/evaluator_parity.h"
#include "tests/render/gl_fixture.h"
#include "tests/render/graph_render.h"

namespace {

class PropertyRender : public rendertest::GlTest {};

TEST_F(PropertyRender, MesaCompilesLinksAndDrawsRandomGraphs) {
    const int count = proptest::propertyCount();
    for (int k = 0; k < count; ++k) {
        const uint64_t seed = proptest::firstSeed() + static_cast<uint64_t>(k);
        const graph::Graph g = proptest::randomGraph(seed);
        const proptest::KeepOnFailure keep("property_render", seed, g);
        SCOPED_TRACE(proptest::rerunHint(seed));
        const auto image = rendertest::renderGraph(g, 16, 1);
        ASSERT_TRUE(image.has_value());
        EXPECT_EQ(image->width, 16);
        EXPECT_EQ(image->height, 16);
    }
}

// The live evaluator draws what the compiled program draws, on random graphs without the nodes
// that take screen-space derivatives (checker, stripes, texture: there the two differ by design
// where triangles are a few pixels wide; evaluator_test.cpp bounds that on the examples), half of
// them with some nodes muted.
TEST_F(PropertyRender, TheEvaluatorDrawsTheCompiledProgramsPixelsOnRandomGraphs) {
    const int count = proptest::propertyCount();
    proptest::GeneratorOptions options;
    options.excludedTypes = {"checker", "stripes", "texture"};
    int compared = 0;
    for (int k = 0; k < count; ++k) {
        const uint64_t seed = proptest::firstSeed() + static_cast<uint64_t>(k);
        // Odd seeds with some nodes muted (a muted node passes its value on without a pass of its
        // own); even seeds' graphs as before mutes were drawn.
        options.muteChance = seed % 2 ? 0.15 : 0.0;
        const graph::Graph g = proptest::randomGraph(seed, options);
        const proptest::KeepOnFailure keep("evaluator_parity", seed, g);
        SCOPED_TRACE(proptest::rerunHint(seed));
        // Every pass's own program too for a quarter of the graphs: each builds a program per kind.
        const rendertest::Parity parity = rendertest::evaluatorParity(g, 48, seed % 4 == 0);
        if (g.shading == graph::Shading::Vertex) {
            EXPECT_FALSE(parity.fallback.empty());
            continue;
        }
        ASSERT_TRUE(parity.fallback.empty()) << parity.fallback;
        ASSERT_FALSE(rendertest::takesDerivatives(g));
        ++compared;
        EXPECT_EQ(parity.differing, 0) << parity.differing << " of " << parity.compared << " pixels differ, by up to "
                                       << parity.worst;
    }
    EXPECT_GT(compared, 0) << "some random graphs are compared pixel for pixel";
}

}  // namespace
