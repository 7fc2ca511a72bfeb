// The live evaluator (codegen/pass_plan.h, render/evaluator.h) against the compiled program on
// every example: two independent paths to the same pixels (tests/render/evaluator_parity.h).
#include <string>

#include <gtest/gtest.h>

#include "graph/json_io.h"
#include "tests/render/evaluator_parity.h"
#include "tests/render/gl_fixture.h"
#include "tests/support/test_paths.h"

namespace {

constexpr int kSize = 128;

// Examples whose nodes take screen-space derivatives of a value where the mesh's triangles are a
// few pixels wide (stripes' antialiasing on the torus; an anisotropic lookup's footprint): the
// compiled draw's derivative is the pixel's own triangle's gradient (its 2x2 quad extrapolates
// that triangle), the evaluator's the difference to the neighbouring pixel, which may lie on
// another triangle. Bounded by design, not equal: on average under an 8-bit step. Measured at
// 128^2: candy_stripes 976 of 5,471 pixels, by up to 0.039; filter_anisotropic_16 1 of 8,688.
bool derivativesDifferByDesign(const std::string& example) {
    return example == "candy_stripes.json" || example == "filter_anisotropic_16.json";
}
constexpr double kDerivativeMean = 1.0 / 255.0;
constexpr double kDerivativeWorst = 0.05;

class EvaluatorExample : public rendertest::GlTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(EvaluatorExample, DrawsTheCompiledProgramsPixels) {
    const graph::LoadResult loaded = graph::loadGraphFile(testing_support::examplesDir() / GetParam());
    ASSERT_TRUE(loaded.ok()) << GetParam();
    const rendertest::Parity parity = rendertest::evaluatorParity(loaded.graph, kSize);
    if (loaded.graph.shading == graph::Shading::Vertex) {
        EXPECT_FALSE(parity.fallback.empty()) << "per-vertex shading is the compiled program's";
        return;
    }
    ASSERT_TRUE(parity.fallback.empty()) << parity.fallback;
    EXPECT_GT(parity.compared, kSize * kSize / 20) << "the mesh covers some of the image";
    if (derivativesDifferByDesign(GetParam())) {
        EXPECT_LT(parity.mean, kDerivativeMean);
        EXPECT_LT(parity.worst, kDerivativeWorst);
        return;
    }
    EXPECT_EQ(parity.differing, 0) << parity.differing << " of " << parity.compared
                                   << " comparable pixels differ, by up to " << parity.worst << " (" << parity.passes
                                   << " passes)";
}

INSTANTIATE_TEST_SUITE_P(Examples, EvaluatorExample, ::testing::ValuesIn(testing_support::exampleFiles()),
                         [](const auto& info) { return testing_support::testName(info.param); });

}  // namespace
