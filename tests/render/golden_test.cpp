// A golden image per example (tests/golden/<example>.png, 128x128, 4x MSAA, sRGB PNG).
// Tolerance: a pixel fails when a channel differs by more than 2/255; at most 0.2% of pixels may
// fail (llvmpipe is bit-exact for one Mesa/LLVM version; the slack absorbs rounding of another).
// Re-bless after an intended change, then review the images like code:
//     SHADEGRAPH_BLESS=1 ctest --test-dir build -L golden
#include <cstdlib>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include "render/image_output.h"
#include "tests/render/gl_fixture.h"
#include "tests/render/graph_render.h"
#include "tests/support/test_paths.h"

namespace {

namespace fs = std::filesystem;

constexpr int kSize = 128;
constexpr float kChannelTolerance = 2.0f / 255.0f;
constexpr double kFailingFraction = 0.002;

class Golden : public rendertest::GlTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(Golden, MatchesItsGoldenImage) {
    const fs::path example = testing_support::examplesDir() / GetParam();
    const std::string name = example.stem().string();
    auto image = rendertest::renderGraphFile(example.string(), kSize);
    ASSERT_TRUE(image);
    const fs::path actualDir = fs::path(SHADEGRAPH_TEST_OUTPUT_DIR) / "golden_actual";
    fs::create_directories(actualDir);
    const fs::path actual = actualDir / (name + ".png");
    std::string error;
    ASSERT_TRUE(render::writeImage(actual.string(), *image, &error)) << error;
    const fs::path golden = testing_support::sourceDir() / "tests/golden" / (name + ".png");

    const char* bless = std::getenv("SHADEGRAPH_BLESS");
    if (bless && std::string(bless) == "1") {
        fs::copy_file(actual, golden, fs::copy_options::overwrite_existing);
        std::printf("blessed %s\n", golden.string().c_str());
        return;
    }
    ASSERT_TRUE(fs::exists(golden)) << "no golden image for " << GetParam() << "; look at " << actual.string()
                                    << " and bless it: SHADEGRAPH_BLESS=1 ctest --test-dir build -L golden";
    OIIO::ImageBuf want(golden.string()), got(actual.string());
    const auto result = OIIO::ImageBufAlgo::compare(got, want, kChannelTolerance, kChannelTolerance);
    ASSERT_FALSE(result.error) << "cannot compare with " << golden.string();
    const double failing = static_cast<double>(result.nfail) / (kSize * kSize);
    if (failing > kFailingFraction) {
        OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(got, want);
        diff = OIIO::ImageBufAlgo::mul(diff, 8.0f);
        diff.write((actualDir / (name + ".diff.png")).string());
    }
    EXPECT_LE(failing, kFailingFraction) << result.nfail << " pixels differ by more than 2/255 (max " << result.maxerror
                                         << " at " << result.maxx << "," << result.maxy << "); see " << actual.string()
                                         << " and its .diff.png";
}

INSTANTIATE_TEST_SUITE_P(Examples, Golden, ::testing::ValuesIn(testing_support::exampleFiles()),
                         [](const auto& info) { return testing_support::testName(info.param); });

}  // namespace
