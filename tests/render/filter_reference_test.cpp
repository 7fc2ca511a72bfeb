// The six min filters and anisotropy against the lecture's ground truth (reference_filter.h) on
// the grazing floor of the filter_min_*.json examples: the reference against a closed form, then
// which filter comes closest where. Prints the table that docs/filtering.md shows.
#include <cmath>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "graph/json_io.h"
#include "graph_render.h"
#include "reference_filter.h"
#include "render/srgb.h"
#include "tests/support/test_paths.h"

namespace {

constexpr int kSize = 256;

struct Scene {
    graph::Graph graph;
    render::MipChain texture;
    rendertest::UvTransform uv;
};

Scene floorScene(const std::string& example) {
    Scene scene;
    graph::LoadResult loaded = graph::loadGraphFile(testing_support::examplesDir() / example);
    EXPECT_TRUE(loaded.ok());
    scene.graph = loaded.graph;
    const graph::Node* uv = scene.graph.find("uv");
    if (uv && uv->input("scale")) {
        const graph::Value* s = graph::asConstant(*uv->input("scale"));
        if (s) scene.uv.scale = {s->v[0], s->v[1]};
    }
    std::string error;
    auto chain = render::loadMipChain((testing_support::examplesDir() / "textures" / "checker.png").string(), "srgb", &error);
    EXPECT_TRUE(chain) << error;
    if (chain) scene.texture = std::move(*chain);
    return scene;
}

double luminance(const render::Image& image, int x, int y) {
    const auto p = image.at(x, y);
    return render::linearToSrgb(static_cast<float>(0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]));
}

// Rows of the floor fully covered in every pixel, split at a quarter of the way down: the far
// rows (near the horizon, the longest footprints) and all of them.
struct Region {
    int first = 0, farEnd = 0, last = 0;
};

Region floorRows(const std::vector<float>& coverage) {
    Region r{kSize, kSize, kSize - 1};
    for (int y = 0; y < kSize; ++y) {
        bool full = true;
        for (int x = 0; x < kSize; ++x) full = full && coverage[static_cast<size_t>(y * kSize + x)] == 1.0f;
        if (full) {
            r.first = y;
            break;
        }
    }
    r.farEnd = r.first + (kSize - r.first) / 4;
    return r;
}

struct Error {
    double rmse = 0.0;      // against the reference, sRGB-encoded luminance
    double contrast = 0.0;  // standard deviation relative to the reference's: < 1 blurred, > 1 aliased
};

Error compare(const render::Image& image, const render::Image& reference, int first, int end) {
    double sum = 0.0, n = 0.0, mean = 0.0, meanRef = 0.0;
    for (int y = first; y < end; ++y)
        for (int x = 0; x < kSize; ++x) {
            mean += luminance(image, x, y);
            meanRef += luminance(reference, x, y);
            n += 1.0;
        }
    mean /= n;
    meanRef /= n;
    double var = 0.0, varRef = 0.0;
    for (int y = first; y < end; ++y)
        for (int x = 0; x < kSize; ++x) {
            const double a = luminance(image, x, y), b = luminance(reference, x, y);
            sum += (a - b) * (a - b);
            var += (a - mean) * (a - mean);
            varRef += (b - meanRef) * (b - meanRef);
        }
    return {std::sqrt(sum / n), std::sqrt(var / varRef)};
}

class FilterReference : public rendertest::GlTest {};

// Far away, a footprint covers many squares of the checker: its average tends to the texture's
// mean, whatever the phase. The reference must show that (a closed form it cannot fake).
TEST_F(FilterReference, FarAwayTheFootprintAverageIsTheTexturesMean) {
    Scene scene = floorScene("filter_min_linear_mipmap_linear.json");
    std::vector<float> coverage;
    rendertest::ReferenceOptions coarse;
    coarse.samplesX = coarse.samplesY = 2;  // enough to find where the floor is
    rendertest::referenceFilteredPlane(scene.texture, scene.graph.preview, scene.uv, kSize, coarse, &coverage);
    const Region rows = floorRows(coverage);
    ASSERT_LT(rows.first, kSize / 2) << "the floor should reach the upper half";
    // The farthest full rows, with samples enough down each pixel for footprints dozens of squares long.
    rendertest::ReferenceOptions fine;
    fine.samplesX = 8;
    fine.samplesY = 1024;
    fine.firstRow = rows.first;
    fine.endRow = rows.first + 2;
    const render::Image reference = rendertest::referenceFilteredPlane(scene.texture, scene.graph.preview, scene.uv, kSize, fine);
    glm::dvec3 mean(0.0);
    const auto& level = scene.texture.levels[0];
    for (size_t i = 0; i < level.rgba.size(); i += 4) mean += glm::dvec3(level.rgba[i], level.rgba[i + 1], level.rgba[i + 2]);
    mean /= static_cast<double>(level.rgba.size() / 4);
    // Down the screen a far pixel's footprint spans dozens of squares; across it, under one, so a
    // pixel keeps the phase of the columns (and their red lines) it sits on, and the row, which
    // spans many columns, has the mean.
    glm::dvec3 row(0.0);
    for (int x = 0; x < kSize; ++x) {
        const auto p = reference.at(x, rows.first);
        row += glm::dvec3(p[0], p[1], p[2]);
    }
    row /= static_cast<double>(kSize);
    EXPECT_NEAR(row.x, mean.x, 0.01);
    EXPECT_NEAR(row.y, mean.y, 0.01);
    EXPECT_NEAR(row.z, mean.z, 0.01);
    // Near the camera a footprint is under a texel: the reference shows the checker's full contrast.
    rendertest::ReferenceOptions near;
    near.firstRow = kSize - 2;
    const render::Image close = rendertest::referenceFilteredPlane(scene.texture, scene.graph.preview, scene.uv, kSize, near);
    double lo = 1e9, hi = -1e9;
    for (int x = 0; x < kSize; ++x) {
        lo = std::min(lo, luminance(close, x, kSize - 2));
        hi = std::max(hi, luminance(close, x, kSize - 2));
    }
    EXPECT_GT(hi - lo, 0.6);
}

TEST_F(FilterReference, MipMappingAndAnisotropyComeClosestWhereFootprintsAreLong) {
    Scene scene = floorScene("filter_min_linear_mipmap_linear.json");
    std::vector<float> coverage;
    const render::Image reference = rendertest::referenceFilteredPlane(scene.texture, scene.graph.preview, scene.uv, kSize, {}, &coverage);
    const Region rows = floorRows(coverage);
    auto errorOf = [&](const std::string& minFilter, const std::string& anisotropy) {
        graph::Graph g = scene.graph;
        graph::Node* tex = g.find("tex");
        for (auto& [name, value] : tex->settings) {
            if (name == "min_filter") value = minFilter;
        }
        tex->settings.emplace_back("anisotropy", anisotropy);
        std::optional<render::Image> image = rendertest::renderGraph(g, kSize, 1);
        EXPECT_TRUE(image);
        return std::make_pair(compare(*image, reference, rows.first, rows.farEnd), compare(*image, reference, rows.first, kSize));
    };
    std::printf("| min_filter | anisotropy | RMSE far rows | RMSE whole floor | contrast kept, far rows |\n");
    std::printf("|---|---|---|---|---|\n");
    std::map<std::string, Error> far;
    for (const char* filter : {"nearest", "linear", "nearest_mipmap_nearest", "linear_mipmap_nearest", "nearest_mipmap_linear",
                               "linear_mipmap_linear"}) {
        for (const char* anisotropy : {"1", "2", "4", "8", "16"}) {
            const bool mipmapped = std::string(filter).find("mipmap") != std::string::npos;
            if (std::string(anisotropy) != "1" && (!mipmapped || std::string(filter) != "linear_mipmap_linear")) continue;
            const auto [f, whole] = errorOf(filter, anisotropy);
            far[std::string(filter) + "/" + anisotropy] = f;
            std::printf("| %s | %s | %.4f | %.4f | %.2f |\n", filter, anisotropy, f.rmse, whole.rmse, f.contrast);
        }
    }
    EXPECT_LT(far["linear_mipmap_linear/1"].rmse, far["nearest/1"].rmse);
    EXPECT_LT(far["linear_mipmap_linear/1"].rmse, far["linear/1"].rmse);
    EXPECT_LT(far["linear_mipmap_linear/16"].rmse, far["linear_mipmap_linear/1"].rmse) << "anisotropy pays where footprints are long";
    EXPECT_GT(far["nearest/1"].contrast, 1.5) << "no MIP levels: aliasing, more contrast than the footprint has";
    EXPECT_LT(far["linear_mipmap_linear/1"].contrast, 1.0) << "trilinear blurs: less contrast than the footprint has";
}

}  // namespace
