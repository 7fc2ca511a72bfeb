// Image output: sRGB-encoded PNG/JPEG, linear unclamped EXR, and no partial or temporary files on failure.
#include <filesystem>

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include "gl_fixture.h"
#include "render/image_output.h"

namespace {

using rendertest::TempDir;

render::Image twoPixels(float a, float b) {
    render::Image image;
    image.width = 2;
    image.height = 1;
    image.pixels = {a, a, a, 1.0f, b, b, b, 0.5f};
    return image;
}

std::vector<float> readBack(const std::string& path, int* channels) {
    // Straight alpha as written, not premultiplied on the way in.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    EXPECT_TRUE(in) << OIIO::geterror();
    if (!in) return {};
    const OIIO::ImageSpec& spec = in->spec();
    *channels = spec.nchannels;
    std::vector<float> pixels(static_cast<std::size_t>(spec.width * spec.height * spec.nchannels));
    EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
    return pixels;
}

std::vector<std::string> entries(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
    return names;
}

TEST(RenderImageOutput, PngIsSrgbEncodedAndClamped) {
    TempDir dir;
    std::string error;
    ASSERT_TRUE(render::writeImage(dir.file("out.png"), twoPixels(0.5f, 3.0f), &error)) << error;
    int channels = 0;
    const std::vector<float> px = readBack(dir.file("out.png"), &channels);
    ASSERT_EQ(channels, 4);
    EXPECT_NEAR(px[0] * 255.0f, 188.0f, 0.01f);  // linear 0.5 is sRGB 0.7354
    EXPECT_EQ(px[3], 1.0f);
    EXPECT_EQ(px[4], 1.0f);                     // 3.0 clamps to white
    EXPECT_NEAR(px[7] * 255.0f, 128.0f, 0.01f);  // alpha is not sRGB-encoded
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"out.png"}) << "a temporary file was left behind";
}

TEST(RenderImageOutput, JpegIsWrittenAsRgb) {
    TempDir dir;
    std::string error;
    ASSERT_TRUE(render::writeImage(dir.file("out.JPEG"), twoPixels(0.5f, 0.5f), &error)) << error;
    int channels = 0;
    const std::vector<float> px = readBack(dir.file("out.JPEG"), &channels);
    ASSERT_EQ(channels, 3);
    EXPECT_NEAR(px[0] * 255.0f, 188.0f, 2.0f);
}

TEST(RenderImageOutput, ExrKeepsLinearUnclampedValues) {
    TempDir dir;
    std::string error;
    ASSERT_TRUE(render::writeImage(dir.file("out.exr"), twoPixels(-0.25f, 6.5f), &error)) << error;
    int channels = 0;
    const std::vector<float> px = readBack(dir.file("out.exr"), &channels);
    ASSERT_EQ(channels, 4);
    EXPECT_EQ(px[0], -0.25f);
    EXPECT_EQ(px[4], 6.5f);
    EXPECT_EQ(px[7], 0.5f);
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"out.exr"});
}

TEST(RenderImageOutput, MissingFolderFailsAndCreatesNothing) {
    TempDir dir;
    std::string error;
    const std::string path = dir.file("no/such/folder/out.png");
    EXPECT_FALSE(render::writeImage(path, twoPixels(0.5f, 0.5f), &error));
    EXPECT_NE(error.find(path), std::string::npos) << error;
    EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(RenderImageOutput, FailedCommitRemovesTheTemporaryAndKeepsTheTarget) {
    // The target is a folder: writing the temporary succeeds, the rename over it fails.
    TempDir dir;
    std::filesystem::create_directory(dir.path() / "taken.exr");
    std::string error;
    EXPECT_FALSE(render::writeImage(dir.file("taken.exr"), twoPixels(0.5f, 0.5f), &error));
    EXPECT_NE(error.find("taken.exr"), std::string::npos) << error;
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"taken.exr"});
    EXPECT_TRUE(std::filesystem::is_directory(dir.path() / "taken.exr"));
}

TEST(RenderImageOutput, UnknownExtensionOrEmptyImageIsAnError) {
    TempDir dir;
    std::string error;
    EXPECT_FALSE(render::writeImage(dir.file("out.bmpx"), twoPixels(0.5f, 0.5f), &error));
    EXPECT_NE(error.find(".png, .jpg, .jpeg, .exr"), std::string::npos) << error;
    EXPECT_FALSE(render::writeImage(dir.file("out.png"), render::Image{}, &error));
    EXPECT_TRUE(entries(dir.path()).empty());
}

}  // namespace
