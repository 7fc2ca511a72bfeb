// Mesa compiles and links every random valid graph of property_test.cpp (same seeds) and draws it:
// a 16x16 image through the whole pipeline, as `shadegraph render` does.
#include <gtest/gtest.h>

#include "tests/property/property_support.h"
#include "tests/property/random_graph.h"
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

}  // namespace
