// The inspector's texture preview: read as the renderer reads it, reduced to fit, encoded for
// display, off the UI thread.
#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <OpenImageIO/imagebuf.h>

#include "editor/texture_preview.h"

namespace {

namespace fs = std::filesystem;

std::string texture(const std::string& name) { return (fs::path(SHADEGRAPH_SOURCE_DIR) / "examples" / "textures" / name).string(); }

TEST(TexturePreview, ASmallSrgbImageComesBackAsItsOwnBytes) {
    const editor::TexturePreview p = editor::loadTexturePreview(texture("texels4.png"), "srgb");
    ASSERT_EQ(p.error, "");
    OIIO::ImageBuf file(texture("texels4.png"));
    ASSERT_TRUE(file.read(0, 0, true, OIIO::TypeDesc::UINT8));
    const OIIO::ImageSpec& spec = file.spec();
    EXPECT_EQ(p.width, spec.width);
    EXPECT_EQ(p.height, spec.height);
    ASSERT_EQ(p.previewWidth, spec.width);
    ASSERT_EQ(p.previewHeight, spec.height);
    // The preview's rows are bottom-up; the file's top row is the preview's last.
    for (int y = 0; y < spec.height; ++y)
        for (int x = 0; x < spec.width; ++x)
            for (int c = 0; c < std::min(3, spec.nchannels); ++c) {
                const int expected = static_cast<int>(file.getchannel(x, y, 0, c) * 255.0f + 0.5f);
                const int got = p.rgba[(static_cast<size_t>(spec.height - 1 - y) * static_cast<size_t>(spec.width) + static_cast<size_t>(x)) * 4 + c];
                EXPECT_NEAR(got, expected, 1) << "texel " << x << "," << y << " channel " << c;
            }
}

TEST(TexturePreview, ALargeImageIsReducedToAMipLevelThatFits) {
    const editor::TexturePreview p = editor::loadTexturePreview(texture("brick_height.png"), "linear");
    ASSERT_EQ(p.error, "");
    ASSERT_GT(p.width, editor::TexturePreview::kSize);
    EXPECT_LE(p.previewWidth, editor::TexturePreview::kSize);
    EXPECT_LE(p.previewHeight, editor::TexturePreview::kSize);
    EXPECT_GT(p.previewWidth, editor::TexturePreview::kSize / 2) << "the largest level that fits";
    int levels = 1;
    for (int w = std::max(p.width, p.height); w > 1; w /= 2) ++levels;
    EXPECT_EQ(p.levels, levels);
    EXPECT_EQ(p.rgba.size(), static_cast<size_t>(p.previewWidth) * static_cast<size_t>(p.previewHeight) * 4);
}

TEST(TexturePreview, AMissingFileIsAnErrorNamingIt) {
    const editor::TexturePreview p = editor::loadTexturePreview("/nonexistent/wall.png", "srgb");
    EXPECT_NE(p.error.find("wall.png"), std::string::npos) << p.error;
    EXPECT_TRUE(p.rgba.empty());
}

TEST(TexturePreview, PreviewsArriveFromTheirThreadAndAreKept) {
    editor::TexturePreviews previews;
    const editor::TexturePreview* p = nullptr;
    for (int i = 0; i < 500 && !p; ++i) {
        p = previews.get(texture("checker.png"), "srgb");
        if (!p) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_NE(p, nullptr) << "no preview after 5 s";
    EXPECT_EQ(p->error, "");
    EXPECT_EQ(previews.get(texture("checker.png"), "srgb"), p) << "asked again, the same preview";
}

}  // namespace
