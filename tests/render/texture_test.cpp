// Texture cache: linear-light MIP chains, texel-exact nearest magnification, sampler state, LOD per distance.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

#include <sys/resource.h>

#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "gl_fixture.h"
#include "graph_render.h"
#include "tests/support/test_paths.h"
#include "render/srgb.h"
#include "render/texture_cache.h"
#include "tests/support/lying_png.h"

namespace {

using rendertest::TempDir;

// Writes a width x height image whose pixel (x, y) (y = 0 at the top) is value(x, y).
template <typename T>
void writeImage(const std::string& path, int width, int height, int channels, OIIO::TypeDesc type,
                const std::function<std::array<T, 4>(int, int)>& value) {
    std::vector<T> pixels;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const auto v = value(x, y);
            pixels.insert(pixels.end(), v.begin(), v.begin() + channels);
        }
    }
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(width, height, channels, type);
    spec.attribute("oiio:UnassociatedAlpha", 1);  // the values are straight colour: store them as given
    ASSERT_TRUE(out->open(path, spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeDescFromC<T>::value(), pixels.data())) << out->geterror();
    ASSERT_TRUE(out->close());
}

std::array<float, 4> texel4x4(int x, int y) {
    return {0.0625f * static_cast<float>(x + 4 * y), 0.125f * static_cast<float>(x), 1.0f - 0.25f * static_cast<float>(y),
            1.0f};
}

std::array<std::uint8_t, 4> byte4x4(int x, int y) {
    return {static_cast<std::uint8_t>(16 * (x + 4 * y) + 3), static_cast<std::uint8_t>(60 * x),
            static_cast<std::uint8_t>(255 - 50 * y), 255};
}

TEST(RenderTexture, MipChainIsFilteredInLinearLight) {
    TempDir dir;
    // A one-texel sRGB checker of black and white: every coarser level is mid-grey in linear
    // light (0.5), where averaging the encoded values would give sRGB 0.5 = linear 0.21.
    const std::string path = dir.file("checker.png");
    writeImage<std::uint8_t>(path, 8, 8, 3, OIIO::TypeDesc::UINT8, [](int x, int y) {
        const std::uint8_t v = (x + y) % 2 ? 255 : 0;
        return std::array<std::uint8_t, 4>{v, v, v, 255};
    });
    std::string error;
    const auto chain = render::loadMipChain(path, "srgb", &error);
    ASSERT_TRUE(chain) << error;
    ASSERT_EQ(chain->levels.size(), 4u);
    EXPECT_TRUE(chain->srgb);
    for (std::size_t i = 1; i < chain->levels.size(); ++i) {
        const auto& level = chain->levels[i];
        EXPECT_EQ(level.width, 8 >> i);
        for (std::size_t k = 0; k < level.rgba.size(); k += 4) {
            ASSERT_NEAR(level.rgba[k], 0.5f, 0.08f) << "level " << i;
            ASSERT_NEAR(level.rgba[k + 3], 1.0f, 1e-5f);
        }
    }
    // Linear data is filtered as it is.
    const auto linear = render::loadMipChain(path, "linear", &error);
    ASSERT_TRUE(linear) << error;
    EXPECT_NEAR(linear->levels.back().rgba[0], 0.5f, 0.02f);
}

TEST(RenderTexture, MipChainFiltersWithPremultipliedAlpha) {
    TempDir dir;
    // Opaque red beside transparent green: the green has no coverage and must not tint the red.
    const std::string path = dir.file("cutout.png");
    writeImage<std::uint8_t>(path, 2, 1, 4, OIIO::TypeDesc::UINT8, [](int x, int) {
        return x == 0 ? std::array<std::uint8_t, 4>{255, 0, 0, 255} : std::array<std::uint8_t, 4>{0, 255, 0, 0};
    });
    std::string error;
    const auto chain = render::loadMipChain(path, "linear", &error);
    ASSERT_TRUE(chain) << error;
    ASSERT_EQ(chain->levels.size(), 2u);
    EXPECT_EQ(chain->levels[0].rgba[5], 1.0f) << "straight colour is read as stored";
    const std::vector<float>& top = chain->levels[1].rgba;
    EXPECT_NEAR(top[0], 1.0f, 1e-4f);
    EXPECT_NEAR(top[1], 0.0f, 1e-4f);
    EXPECT_NEAR(top[3], 0.5f, 0.02f);
}

TEST(RenderTexture, MipChainOfNonPowerOfTwoHalvesDownToOne) {
    TempDir dir;
    const std::string path = dir.file("odd.exr");
    writeImage<float>(path, 5, 3, 1, OIIO::TypeDesc::HALF, [](int, int) { return std::array<float, 4>{2.0f}; });
    std::string error;
    const auto chain = render::loadMipChain(path, "linear", &error);
    ASSERT_TRUE(chain) << error;
    ASSERT_EQ(chain->levels.size(), 3u);
    EXPECT_EQ(chain->levels[1].width, 2);
    EXPECT_EQ(chain->levels[1].height, 1);
    EXPECT_EQ(chain->levels[2].width, 1);
    EXPECT_FALSE(chain->floatSource);  // half: RGBA16F is enough
    EXPECT_NEAR(chain->levels[2].rgba[0], 2.0f, 1e-3f);  // grey becomes RGB, HDR values survive
    EXPECT_NEAR(chain->levels[2].rgba[2], 2.0f, 1e-3f);
    EXPECT_NEAR(chain->levels[2].rgba[3], 1.0f, 1e-5f);
}

// The levels made whole, the way OpenImageIO makes them: premultiply, resize the whole level with
// Blackman-Harris, divide back, clamp. What the band-by-band loader must equal.
std::vector<std::vector<float>> wholeLevelChain(std::vector<float> level, int width, int height) {
    std::vector<std::vector<float>> chain{level};
    while (width > 1 || height > 1) {
        const OIIO::ImageBuf source(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::FLOAT), chain.back().data());
        width = std::max(1, width / 2);
        height = std::max(1, height / 2);
        OIIO::ImageBuf smaller = OIIO::ImageBufAlgo::unpremult(OIIO::ImageBufAlgo::resize(
            OIIO::ImageBufAlgo::premult(source), "blackman-harris", 0.0f, OIIO::ROI(0, width, 0, height, 0, 1, 0, 4)));
        std::vector<float> next(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
        smaller.get_pixels(smaller.roi(), OIIO::TypeDesc::FLOAT, next.data());
        for (float& v : next) v = std::max(v, 0.0f);
        chain.push_back(std::move(next));
    }
    return chain;
}

// Levels are filtered a band of rows at a time so that no level is whole in memory; each band
// reads its kernel's rows and a margin. The bands must join without a seam: every level equals
// the one made from the whole level before it.
TEST(RenderTexture, BandByBandLevelsEqualWholeLevelFiltering) {
    TempDir dir;
    const int width = 301, height = 300;  // odd and even, several bands on the first levels
    const std::string path = dir.file("bands.tif");  // TIFF keeps straight colour under zero alpha
    const auto value = [](int x, int y) {
        const float a = (x * 7 + y * 3) % 11 == 0 ? 0.0f : 0.25f + 0.75f * static_cast<float>((x + y) % 5) / 4.0f;
        return std::array<float, 4>{static_cast<float>((x * 13) % 17) / 16.0f, static_cast<float>((y * 5) % 23) / 11.0f,
                                    static_cast<float>(x ^ y) / 512.0f, a};
    };
    writeImage<float>(path, width, height, 4, OIIO::TypeDesc::FLOAT, value);
    std::vector<float> level0;
    for (int row = height - 1; row >= 0; --row)  // bottom-up, as the loader gives them
        for (int x = 0; x < width; ++x) {
            const auto v = value(x, row);
            level0.insert(level0.end(), v.begin(), v.end());
        }
    const auto expected = wholeLevelChain(level0, width, height);
    std::string error;
    const auto chain = render::loadMipChain(path, "linear", &error);
    ASSERT_TRUE(chain) << error;
    ASSERT_EQ(chain->levels.size(), expected.size());
    for (std::size_t level = 0; level < expected.size(); ++level) {
        const std::vector<float>& got = chain->levels[level].rgba;
        ASSERT_EQ(got.size(), expected[level].size()) << "level " << level;
        std::size_t worst = 0;
        for (std::size_t i = 0; i < got.size(); ++i)
            if (std::abs(got[i] - expected[level][i]) > std::abs(got[worst] - expected[level][worst])) worst = i;
        EXPECT_NEAR(got[worst], expected[level][worst], 1e-6f)
            << "level " << level << ", row " << worst / 4 / static_cast<std::size_t>(chain->levels[level].width);
    }
}

// Writes a tiled OpenEXR whose level i is the solid colour colours[i] at size sides[i] (OpenEXR's
// rule: each level half the last, rounded down, or up when roundUp).
void writeMipmappedExr(const std::string& path, const std::vector<std::pair<int, int>>& sides,
                       const std::vector<std::array<float, 4>>& colours, bool roundUp = false) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out && out->supports("mipmap"));
    for (std::size_t i = 0; i < sides.size(); ++i) {
        OIIO::ImageSpec spec(sides[i].first, sides[i].second, 4, OIIO::TypeDesc::FLOAT);
        spec.tile_width = spec.tile_height = 16;
        spec.attribute("textureformat", "Plain Texture");  // what tells OpenEXR to keep MIP levels
        spec.attribute("openexr:roundingmode", roundUp ? 1 : 0);
        ASSERT_TRUE(out->open(path, spec, i == 0 ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendMIPLevel))
            << out->geterror();
        std::vector<float> pixels;
        for (int p = 0; p < spec.width * spec.height; ++p) pixels.insert(pixels.end(), colours[i].begin(), colours[i].end());
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
    }
    ASSERT_TRUE(out->close());
}

// A file made with its own MIP levels (maketx, a baker) is used level for level, as far as the
// levels have GL's sizes; the rest are filtered from the last one.
TEST(RenderTexture, AFileWithMipLevelsGivesItsOwnLevels) {
    TempDir dir;
    const std::string path = dir.file("mipmapped.exr");
    const std::vector<std::array<float, 4>> colours{
        {1, 1, 1, 1}, {0.25f, 0.5f, 0.75f, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 0.5f, 1}};
    writeMipmappedExr(path, {{16, 8}, {8, 4}, {4, 2}, {2, 1}, {1, 1}}, colours);
    int levels = 0, fileLevels = 0;
    std::vector<std::array<float, 4>> firstTexel(5);
    render::MipSink sink;
    sink.begin = [&](const render::MipFormat& format, std::string*) {
        levels = format.levels;
        fileLevels = format.fileLevels;
        return true;
    };
    sink.rows = [&](int level, int first, int, const float* rgba, std::string*) {
        if (first == 0) std::copy_n(rgba, 4, firstTexel[static_cast<std::size_t>(level)].begin());
        return true;
    };
    std::string error;
    ASSERT_TRUE(render::streamMipLevels(path, "linear", sink, &error)) << error;
    EXPECT_EQ(levels, 5);
    EXPECT_EQ(fileLevels, 5);
    EXPECT_EQ(firstTexel, colours) << "each level is the file's, not white filtered from level 0";

    // Levels of other sizes than GL's (a tool that rounds up: 5, 3, 2, 1) are not used.
    const std::string roundedUp = dir.file("rounded_up.exr");
    writeMipmappedExr(roundedUp, {{5, 5}, {3, 3}, {2, 2}, {1, 1}}, {colours[0], colours[1], colours[2], colours[3]}, true);
    ASSERT_TRUE(render::streamMipLevels(roundedUp, "linear", sink, &error)) << error;
    EXPECT_EQ(levels, 3);
    EXPECT_EQ(fileLevels, 1);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(firstTexel[1][static_cast<std::size_t>(c)], 1.0f, 1e-5f) << "level 1 is white filtered";
}

long peakMegabytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024;
}

// A 1 KB PNG claiming 100000x100000 threw an uncaught std::bad_alloc (render aborted, the rest of
// the batch never rendered); one claiming 30000x30000 took 3.7 GB before failing. The header is
// now checked against the pixel budget before anything is allocated.
TEST(RenderTexture, AHeaderClaimingAHugeSizeIsAnErrorBeforeAnyAllocation) {
    TempDir dir;
    const long before = peakMegabytes();
    for (const auto& [width, height] : {std::pair<uint32_t, uint32_t>{100000, 100000}, {30000, 30000}, {16385, 4}, {9000, 8000}}) {
        const std::string path = dir.file("claims_" + std::to_string(width) + ".png");
        std::ofstream(path, std::ios::binary) << testing_support::pngClaiming(width, height);
        std::string error;
        EXPECT_FALSE(render::loadMipChain(path, "srgb", &error)) << path;
        EXPECT_NE(error.find(std::to_string(width) + "x" + std::to_string(height)), std::string::npos) << error;
        EXPECT_NE(error.find("over the limit"), std::string::npos) << error;
        EXPECT_NE(error.find(path), std::string::npos) << error;
    }
    EXPECT_LT(peakMegabytes() - before, 64) << "the claims were believed and memory allocated";
    // Within the budget, a header whose data is missing is a read error, not a crash.
    const std::string truncated = dir.file("truncated.png");
    std::ofstream(truncated, std::ios::binary) << testing_support::pngClaiming(2048, 2048);
    std::string error;
    EXPECT_FALSE(render::loadMipChain(truncated, "srgb", &error));
    EXPECT_NE(error.find("cannot read texture"), std::string::npos) << error;
    EXPECT_EQ(render::checkTextureSize("a.png", 8192, 8192), "");
    EXPECT_NE(render::checkTextureSize("a.png", 16384, 16384), "");
}

TEST(RenderTexture, MissingFileAndBadSettingsAreErrors) {
    std::string error;
    EXPECT_FALSE(render::loadMipChain("/nonexistent/brick.png", "srgb", &error));
    EXPECT_NE(error.find("\"/nonexistent/brick.png\""), std::string::npos) << error;

    codegen::SamplerInfo info;
    info.node = "tex";
    info.minFilter = "linera";
    EXPECT_FALSE(render::parseSamplerState(info, &error));
    EXPECT_NE(error.find("node \"tex\": unknown min_filter \"linera\" (expected one of: nearest, linear, "),
              std::string::npos)
        << error;
    info.minFilter = "nearest_mipmap_linear";
    info.magFilter = "nearest";
    info.wrapS = "mirrored_repeat";
    info.wrapT = "clamp_to_edge";
    const auto state = render::parseSamplerState(info, &error);
    ASSERT_TRUE(state) << error;
    EXPECT_EQ(state->minFilter, static_cast<GLenum>(GL_NEAREST_MIPMAP_LINEAR));
    EXPECT_EQ(state->magFilter, static_cast<GLenum>(GL_NEAREST));
    EXPECT_EQ(state->wrapS, static_cast<GLenum>(GL_MIRRORED_REPEAT));
    EXPECT_EQ(state->wrapT, static_cast<GLenum>(GL_CLAMP_TO_EDGE));
}

class RenderTextureGl : public rendertest::GlTest {};

// A plane seen with a 90 degree field of view from distance 1 exactly fills the view.
graph::Preview fillingPlane() {
    graph::Preview preview;
    preview.mesh = "plane";
    preview.camera.distance = 1.0;
    preview.camera.fov = 90.0;
    return preview;
}

codegen::SamplerInfo sampler(const std::string& file, const std::string& colorspace) {
    codegen::SamplerInfo info;
    info.name = "u_tex";
    info.node = "tex";
    info.file = info.resolvedFile = file;
    info.colorspace = colorspace;
    info.magFilter = "nearest";
    info.minFilter = "linear_mipmap_linear";
    return info;
}

TEST_F(RenderTextureGl, NearestMagnificationReturnsExactTexels) {
    TempDir dir;
    writeImage<float>(dir.file("float.exr"), 4, 4, 4, OIIO::TypeDesc::FLOAT, texel4x4);
    writeImage<std::uint8_t>(dir.file("bytes.png"), 4, 4, 4, OIIO::TypeDesc::UINT8, byte4x4);

    codegen::Program program =
        rendertest::makeProgram("uniform sampler2D u_tex;\nvoid main() { frag_color = texture(u_tex, v_texcoord); }\n");
    program.samplers.push_back(sampler(dir.file("float.exr"), "linear"));
    render::Renderer renderer;
    render::RenderSettings settings;
    settings.width = settings.height = 64;
    settings.samples = 1;
    const graph::Preview preview = fillingPlane();
    std::string error;
    auto linear = renderer.render(program, preview, settings, &error);
    ASSERT_TRUE(linear) << error;

    program.samplers[0] = sampler(dir.file("bytes.png"), "srgb");
    auto srgb = renderer.render(program, preview, settings, &error);
    ASSERT_TRUE(srgb) << error;

    // Each texel covers 16x16 pixels; the image's top row is the top of the plane (t = 1).
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            SCOPED_TRACE(testing::Message() << "texel " << x << "," << y);
            const auto expected = texel4x4(x, y);
            const auto actual = linear->at(16 * x + 8, 16 * y + 8);
            for (int c = 0; c < 4; ++c) EXPECT_EQ(actual[c], expected[c]);
            const auto bytes = byte4x4(x, y);
            const auto decoded = srgb->at(16 * x + 8, 16 * y + 8);
            // llvmpipe decodes sRGB approximately (up to ~0.35 of a byte step): it must round back
            // to the texel's byte, where a neighbour or a filtered mix would be 16+ steps away.
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(render::linearToSrgb(decoded[c]) * 255.0f, bytes[c], 0.5f);
            EXPECT_EQ(decoded[3], 1.0f);
        }
    }
    const render::Texture* texture = renderer.textures().texture(dir.file("bytes.png"), "srgb", &error);
    ASSERT_NE(texture, nullptr) << error;
    EXPECT_EQ(texture->levels, 3);
    EXPECT_EQ(texture->internalFormat, static_cast<GLenum>(GL_SRGB8_ALPHA8));
    EXPECT_EQ(renderer.textures().texture(dir.file("float.exr"), "linear", &error)->internalFormat,
              static_cast<GLenum>(GL_RGBA32F));
}

TEST_F(RenderTextureGl, SamplerObjectsCarryTheStateAndAnisotropy) {
    render::TextureCache cache;
    EXPECT_EQ(cache.maxAnisotropy(), 16.0f) << "llvmpipe offers 16x anisotropic filtering";
    render::SamplerState trilinear;
    trilinear.wrapS = GL_MIRRORED_REPEAT;
    trilinear.wrapT = GL_CLAMP_TO_EDGE;
    render::SamplerState nearestMip = trilinear;
    nearestMip.minFilter = GL_LINEAR_MIPMAP_NEAREST;
    nearestMip.magFilter = GL_NEAREST;
    const GLuint a = cache.sampler(trilinear), b = cache.sampler(nearestMip);
    EXPECT_NE(a, b);
    EXPECT_EQ(cache.sampler(trilinear), a);
    auto parameter = [](GLuint sampler, GLenum name) {
        GLint value = 0;
        glGetSamplerParameteriv(sampler, name, &value);
        return value;
    };
    EXPECT_EQ(parameter(a, GL_TEXTURE_MIN_FILTER), GL_LINEAR_MIPMAP_LINEAR);
    EXPECT_EQ(parameter(a, GL_TEXTURE_MAG_FILTER), GL_LINEAR);
    EXPECT_EQ(parameter(a, GL_TEXTURE_WRAP_S), GL_MIRRORED_REPEAT);
    EXPECT_EQ(parameter(a, GL_TEXTURE_WRAP_T), GL_CLAMP_TO_EDGE);
    EXPECT_EQ(parameter(b, GL_TEXTURE_MIN_FILTER), GL_LINEAR_MIPMAP_NEAREST);
    EXPECT_EQ(parameter(b, GL_TEXTURE_MAG_FILTER), GL_NEAREST);
    auto anisotropyOf = [](GLuint sampler) {
        GLfloat anisotropy = 0;
        glGetSamplerParameterfv(sampler, GL_TEXTURE_MAX_ANISOTROPY_EXT, &anisotropy);
        return anisotropy;
    };
    EXPECT_EQ(anisotropyOf(a), 1.0f) << "never switched on behind the user's back";
    EXPECT_EQ(anisotropyOf(b), 1.0f);
    // Asked for, it applies with any mipmapped min filter, and only there.
    render::SamplerState asked = trilinear;
    asked.anisotropy = 8;
    EXPECT_EQ(anisotropyOf(cache.sampler(asked)), 8.0f);
    asked.minFilter = GL_NEAREST_MIPMAP_NEAREST;
    EXPECT_EQ(anisotropyOf(cache.sampler(asked)), 8.0f);
    asked.minFilter = GL_LINEAR;
    EXPECT_EQ(anisotropyOf(cache.sampler(asked)), 1.0f) << "no MIP levels, nothing to be anisotropic about";
    EXPECT_EQ(cache.anisotropyNote("tex", 16), "") << "llvmpipe has all of 16x";
    // A driver with less: the sampler gets its maximum, and the user is told.
    render::TextureCache lesser;
    lesser.limitAnisotropy(8.0f);
    render::SamplerState sixteen = trilinear;
    sixteen.anisotropy = 16;
    EXPECT_EQ(anisotropyOf(lesser.sampler(sixteen)), 8.0f);
    EXPECT_EQ(lesser.anisotropyNote("tex", 16), "node \"tex\": anisotropy 16 is clamped to 8, this driver's maximum");
    EXPECT_EQ(lesser.anisotropyNote("tex", 4), "");
    lesser.limitAnisotropy(1.0f);
    EXPECT_EQ(lesser.anisotropyNote("tex", 2), "node \"tex\": anisotropy 2 is clamped to 1 (this driver has no anisotropic filtering)");
    codegen::SamplerInfo info;
    info.node = "tex";
    info.anisotropy = "3";
    std::string error;
    EXPECT_FALSE(render::parseSamplerState(info, &error));
    EXPECT_NE(error.find("unknown anisotropy \"3\" (expected one of: 1, 2, 4, 8, 16)"), std::string::npos) << error;
    info.anisotropy = "16";
    EXPECT_EQ(render::parseSamplerState(info, &error)->anisotropy, 16);
}

TEST_F(RenderTextureGl, LodRisesByOnePerDoublingOfDistance) {
    TempDir dir;
    writeImage<std::uint8_t>(dir.file("grid.png"), 256, 256, 3, OIIO::TypeDesc::UINT8, [](int x, int y) {
        const std::uint8_t v = ((x / 8 + y / 8) % 2) ? 200 : 40;
        return std::array<std::uint8_t, 4>{v, v, v, 255};
    });
    codegen::Program program = rendertest::makeProgram(
        "uniform sampler2D u_tex;\n"
        "void main() { frag_color = vec4(textureQueryLod(u_tex, v_texcoord).y, 0.0, 0.0, 1.0); }\n",
        400);
    program.glslVersion = 400;
    program.samplers.push_back(sampler(dir.file("grid.png"), "srgb"));
    graph::Preview preview;
    preview.mesh = "plane";
    render::Renderer renderer;
    render::RenderSettings settings;
    settings.width = settings.height = 64;
    settings.samples = 1;
    std::vector<float> lods;
    for (double distance : {1.5, 3.0, 6.0}) {
        preview.camera.distance = distance;
        std::string error;
        auto image = renderer.render(program, preview, settings, &error);
        ASSERT_TRUE(image) << error;
        lods.push_back(image->at(32, 32)[0]);
    }
    // 256 texels over a plane 64 / (2 d tan 22.5 deg) pixels tall: lambda = log2(1.657 d).
    EXPECT_NEAR(lods[0], std::log2(1.657f * 1.5f), 0.1f);
    EXPECT_NEAR(lods[1] - lods[0], 1.0f, 0.05f);
    EXPECT_NEAR(lods[2] - lods[1], 1.0f, 0.05f);
}

TEST_F(RenderTextureGl, MissingTextureNamesNodeAndFile) {
    codegen::Program program =
        rendertest::makeProgram("uniform sampler2D u_tex;\nvoid main() { frag_color = texture(u_tex, v_texcoord); }\n");
    program.samplers.push_back(sampler("/nonexistent/wood.jpg", "srgb"));
    render::Renderer renderer;
    std::string error;
    EXPECT_FALSE(renderer.render(program, graph::Preview{}, render::RenderSettings{}, &error));
    EXPECT_NE(error.find("node \"tex\""), std::string::npos) << error;
    EXPECT_NE(error.find("/nonexistent/wood.jpg"), std::string::npos) << error;
}

}  // namespace

namespace {

// Every file type the texture node documents loads into a full MIP chain in its colour space.
TEST(RenderTexture, EveryDocumentedFormatLoads) {
    rendertest::TempDir dir;
    struct Case {
        const char* file;
        const char* colorspace;
        bool floating;
    };
    for (const Case c : {Case{"t.png", "srgb", false}, Case{"t.jpg", "srgb", false}, Case{"t.tif", "linear", false},
                         Case{"t.exr", "linear", true}, Case{"t.hdr", "linear", true}}) {
        const std::string path = dir.file(c.file);
        if (c.floating)
            writeImage<float>(path, 16, 8, 3, OIIO::TypeDesc::FLOAT, [](int x, int y) {
                return std::array<float, 4>{0.25f * static_cast<float>(x % 4), 2.0f, 0.5f * static_cast<float>(y % 2), 1.0f};
            });
        else
            writeImage<std::uint8_t>(path, 16, 8, 3, OIIO::TypeDesc::UINT8, [](int x, int y) {
                return std::array<std::uint8_t, 4>{static_cast<std::uint8_t>(16 * x), 128, static_cast<std::uint8_t>(30 * y), 255};
            });
        std::string error;
        const auto chain = render::loadMipChain(path, c.colorspace, &error);
        ASSERT_TRUE(chain) << c.file << ": " << error;
        EXPECT_EQ(chain->levels.size(), 5u) << c.file << ": 16x8 halves to 1x1 in 5 levels";
        EXPECT_EQ(chain->levels[0].width, 16);
        EXPECT_EQ(chain->srgb, std::string(c.colorspace) == "srgb") << c.file;
    }
}

}  // namespace

namespace {

// Pixels of `image` (sRGB-encoded luminance) outside the range of their 8 neighbours by more
// than `tolerance`: an isolated speck, which no filter that averages a footprint can make.
std::vector<std::pair<int, int>> specks(const render::Image& image, float tolerance) {
    auto luminance = [&](int x, int y) {
        const std::array<float, 4> p = image.at(x, y);
        return render::linearToSrgb(0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]);
    };
    std::vector<std::pair<int, int>> out;
    for (int y = 1; y + 1 < image.height; ++y) {
        for (int x = 1; x + 1 < image.width; ++x) {
            float lo = 1e9f, hi = -1e9f;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    if (dx || dy) {
                        lo = std::min(lo, luminance(x + dx, y + dy));
                        hi = std::max(hi, luminance(x + dx, y + dy));
                    }
            const float v = luminance(x, y);
            if (v > hi + tolerance || v < lo - tolerance) out.emplace_back(x, y);
        }
    }
    return out;
}

graph::Graph grazingChecker(const std::string& minFilter, const std::string& extraSettings = "") {
    const std::string file = (testing_support::examplesDir() / "textures" / "checker.png").string();
    return rendertest::graphFrom(
        R"({"id": "uv", "type": "uv_transform", "inputs": {"scale": [16, 16]}},
           {"id": "tex", "type": "texture", "inputs": {"uv": {"link": "uv.uv"}},
            "settings": {"file": ")" + file + R"(", "min_filter": ")" + minFilter + "\"" + extraSettings + R"(}},
           {"id": "out", "type": "output", "inputs": {"color": {"link": "tex.color"}}})",
        R"({"mesh": "plane", "camera": {"yaw": 0, "pitch": -76, "distance": 2.2, "fov": 50},
                       "lights": [{"type": "directional", "direction": [0, 0, -1], "color": [1, 1, 1], "intensity": 1}]})");
}

}  // namespace

// Along the far rows of a checker at a grazing angle, linear_mipmap_linear showed isolated pixels
// much darker or brighter than all their neighbours (at 1 and 4 samples; linear and
// nearest_mipmap_nearest did not). They were llvmpipe's anisotropic filter, which the sampler
// switched on at 16x for that filter: 24 specks, the same pixels and values at any maximum from
// 2 to 16, where the footprint's ratio is about 5, and none with anisotropy off. Anisotropy is now
// the user's setting, off by default.
TEST_F(RenderTextureGl, TrilinearAtAGrazingAngleHasNoSpecks) {
    for (int samples : {1, 4}) {
        std::optional<render::Image> image = rendertest::renderGraph(grazingChecker("linear_mipmap_linear"), 512, samples);
        ASSERT_TRUE(image);
        const auto found = specks(*image, 0.08f);
        EXPECT_TRUE(found.empty()) << found.size() << " specks at " << samples << " samples, the first at ("
                                   << (found.empty() ? 0 : found[0].first) << ", " << (found.empty() ? 0 : found[0].second) << ")";
    }
}


// Each graph's own texture stayed in the cache for good: 1.3 GB after a batch of 200 graphs.
TEST_F(RenderTextureGl, TheCacheFreesTheLeastRecentlyUsedTexturesPastItsBudget) {
    TempDir dir;
    std::vector<std::string> files;
    for (int i = 0; i < 3; ++i) {
        files.push_back(dir.file("t" + std::to_string(i) + ".png"));
        writeImage<std::uint8_t>(files.back(), 64, 64, 3, OIIO::TypeDesc::UINT8, [i](int x, int) {
            return std::array<std::uint8_t, 4>{static_cast<std::uint8_t>(x * 4), static_cast<std::uint8_t>(i * 80), 0, 255};
        });
    }
    render::TextureCache cache;
    std::string error;
    cache.beginDraw();
    ASSERT_TRUE(cache.texture(files[0], "srgb", &error)) << error;
    const std::size_t one = cache.bytes();
    EXPECT_EQ(one, 4u * (64 * 64 + 32 * 32 + 16 * 16 + 8 * 8 + 4 * 4 + 2 * 2 + 1)) << "RGBA8 levels down to 1x1";
    cache.setBudget(one * 2 + one / 2);
    cache.beginDraw();
    ASSERT_TRUE(cache.texture(files[1], "srgb", &error)) << error;
    cache.beginDraw();
    ASSERT_TRUE(cache.texture(files[2], "srgb", &error)) << error;
    EXPECT_EQ(cache.count(), 2u) << "the least recently used went";
    EXPECT_LE(cache.bytes(), one * 2 + one / 2);
    cache.beginDraw();
    ASSERT_TRUE(cache.texture(files[0], "srgb", &error)) << error << ": an evicted texture loads again when used";
    cache.beginDraw();
    ASSERT_TRUE(cache.texture(files[2], "srgb", &error)) << error;  // t2 is the most recent now, t1 the oldest
    ASSERT_TRUE(cache.texture(files[1], "srgb", &error)) << error;
    ASSERT_TRUE(cache.texture(files[0], "srgb", &error)) << error;
    EXPECT_EQ(cache.count(), 3u) << "what one draw uses stays, even past the budget";
    cache.beginDraw();
    cache.setBudget(one);
    EXPECT_EQ(cache.count(), 1u);
    EXPECT_EQ(cache.bytes(), one);
}

// The process's peak resident memory (VmHWM) in bytes; resetPeakMemory() starts it again from now.
std::size_t peakMemory() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0) return static_cast<std::size_t>(std::stoull(line.substr(6))) * 1024;
    return 0;
}

bool resetPeakMemory() {
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5";
    return static_cast<bool>(clear.flush());
}

// A 16k x 16k texture took 8.2 GB: level 0 and the whole chain as floats, a premultiplied copy of
// each level, then the driver's copy. Levels are now made in strips from OpenImageIO's ImageCache,
// so only the next level (a quarter of the pixels) and the driver's copy are whole.
TEST_F(RenderTextureGl, LoadingALargeTextureTakesAFewBytesAPixel) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer keeps freed memory in quarantine: peak memory means nothing here";
#endif
    TempDir dir;
    const int side = 4096;
    const std::string path = dir.file("large.tif");
    {
        std::vector<std::uint8_t> pixels(static_cast<std::size_t>(side) * side * 4);
        for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>((i * 7) ^ (i >> 13));
        auto out = OIIO::ImageOutput::create(path);
        OIIO::ImageSpec spec(side, side, 4, OIIO::TypeDesc::UINT8);
        spec.attribute("compression", "none");
        spec.attribute("oiio:UnassociatedAlpha", 1);
        ASSERT_TRUE(out->open(path, spec)) << out->geterror();
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data())) << out->geterror();
        ASSERT_TRUE(out->close());
    }
    render::TextureCache cache;
    if (!resetPeakMemory()) GTEST_SKIP() << "/proc/self/clear_refs is not writable here";
    const std::size_t before = peakMemory();
    std::string error;
    cache.beginDraw();
    ASSERT_TRUE(cache.texture(path, "srgb", &error)) << error;
    const double bytesPerPixel = static_cast<double>(peakMemory() - before) / (double(side) * side);
    std::cout << "peak memory while loading a " << side << "^2 RGBA8 texture: " << bytesPerPixel << " bytes a pixel\n";
    // The driver's RGBA8 levels (llvmpipe keeps them in this process) are 5.3 bytes a pixel and
    // the next level as floats 4; the file's strips and the cache's tiles are bounded.
    EXPECT_LT(bytesPerPixel, 14.0);
}
