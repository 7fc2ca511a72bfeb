// The live evaluator (DESIGN.md, "Live preview"): a graph's picture without a program of its own.
// The preview mesh is drawn once into a G-buffer; then each pass of a codegen::PassPlan is one
// full-screen draw of a small per-node-kind program, which the renderer's program cache has
// compiled once for every graph. A topology edit changes only which passes run and what they read.
#pragma once

#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include <epoxy/gl.h>

#include "codegen/pass_plan.h"
#include "graph/preview.h"
#include "render/image.h"
#include "render/renderer.h"

namespace render {

// What the G-buffer holds per pixel (eye space): RGBA float textures.
enum class GBufferTarget { Position, Normal, Texcoord, Tangent, Bitangent };
constexpr int kGBufferTargets = 5;

// Thumbnails an evaluation draws on the way: each of `nodes` (among the plan's shown values) as
// an image of size x size, box-filtered down from the evaluation's resolution.
struct EvaluatedThumbnails {
    int size = 96;
    std::vector<std::string> nodes;
    std::vector<std::optional<Image>> images;  // per node; nothing if the plan does not show it
};

// Draws pass plans with a Renderer's program cache, texture cache and meshes. One sample per
// pixel: MSAA edges are the compiled program's. Needs the Renderer's GL context current for its
// whole life; not thread-safe.
class Evaluator {
public:
    explicit Evaluator(Renderer& renderer) : m_renderer(renderer) {}
    ~Evaluator();
    Evaluator(const Evaluator&) = delete;
    Evaluator& operator=(const Evaluator&) = delete;

    // Runs every pass of `plan` at settings' size (samples ignored) and composites the output over
    // the preview's background into resultTexture(). The G-buffer is kept while the mesh, camera,
    // model transform and size stay the same. Errors: unknown mesh, a pass program that does not
    // build (named by its node), texture errors, incomplete framebuffers.
    // With `thumbnails`, each shown node's thumbnail is drawn right after its pass, while its value
    // lives.
    bool draw(const codegen::PassPlan& plan, const graph::Preview& preview, const RenderSettings& settings,
              std::string* error, EvaluatedThumbnails* thumbnails = nullptr);
    // draw(), then the picture read back as Renderer::render gives it.
    std::optional<Image> render(const codegen::PassPlan& plan, const graph::Preview& preview,
                                const RenderSettings& settings, std::string* error);

    // The passes draw() drew with their generic program since their own was not built (each
    // kind once), for the caller to build when it has time; taken, they are forgotten.
    std::vector<codegen::Pass> takeUnbuilt() {
        m_unbuiltSources.clear();
        return std::move(m_unbuilt);
    }
    // Builds `pass`'s own program and JIT-compiles it with a draw at settings' size, its linked
    // inputs reading what its generic program draws: afterwards draw() uses it.
    bool buildOwnProgram(const codegen::Pass& pass, const graph::Preview& preview, const RenderSettings& settings,
                         std::string* error);

    GLuint resultTexture() const { return m_result; }
    // A G-buffer target of the last draw, read back (alpha 1 where the mesh covers the pixel).
    Image readGBuffer(GBufferTarget target) const;

    int passesDrawn() const { return m_passesDrawn; }  // in the last draw()
    // The most value textures (each width x height RGBA float) that held a value at once in the
    // last draw(): intermediate values go back to the pool after their last reader.
    size_t peakValueTextures() const { return m_peakValues; }
    // The GPU memory the last draw() held at its peak: the G-buffer and its depth, the result, the
    // peak of value textures and the thumbnail texture (if one was ever drawn), in bytes.
    size_t peakBytes() const;

private:
    bool ensureGBuffer(const graph::Preview& preview, const RenderSettings& settings, std::string* error);
    // Value `texture` of `type` as a thumbnail of thumbnails.size, read back; leaves the pass
    // framebuffer bound again.
    std::optional<Image> drawThumbnail(GLuint texture, graph::ValueType type, const graph::Preview& preview, int size,
                                       std::string* error);
    GLuint takeValueTexture();
    void releaseTextures();

    Renderer& m_renderer;
    int m_width = 0, m_height = 0;
    std::string m_gbufferKey;  // the scene the G-buffer holds
    GLuint m_gbufferFbo = 0, m_gbufferDepth = 0;
    GLuint m_gbuffer[kGBufferTargets] = {};
    GLuint m_passFbo = 0;
    GLuint m_emptyVao = 0;  // core profile draws need a VAO; the pass triangle has no attributes
    std::vector<GLuint> m_freeValues;  // value textures not holding a live value
    GLuint m_result = 0;
    GLuint m_unlinked = 0;  // 1x1 or 3x3, bound to the input slots of a pass that are not linked
    GLuint m_thumbnailFbo = 0, m_thumbnail = 0;
    int m_thumbnailSize = 0;
    int m_passesDrawn = 0;
    std::vector<codegen::Pass> m_unbuilt;
    std::unordered_set<size_t> m_unbuiltSources;  // hashes of their own programs' fragment sources
    size_t m_peakValues = 0;
};

}  // namespace render
