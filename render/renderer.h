// Offscreen preview rendering of a codegen Program in a graph::Preview scene, read back as linear floats.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <epoxy/gl.h>

#include "codegen/program.h"
#include "graph/preview.h"
#include "render/environment_map.h"
#include "render/gpu_mesh.h"
#include "render/image.h"
#include "render/program_cache.h"
#include "render/texture_cache.h"

namespace render {

// kFineResolution / kCoarseResolution / kThumbnailResolution / kMediumResolution
enum class MeshDetail { Fine, Coarse, Thumbnail, Medium };

struct RenderSettings {
    int width = 512;
    int height = 512;
    int samples = 4;  // MSAA samples; 1 (or 0) for none; clamped to what the driver offers
    MeshDetail detail = MeshDetail::Fine;  // Coarse makes per-vertex (Gouraud) shading visible
    // A program generated with codegen's Options::roots shows the root of this index, or the
    // graph's output when negative.
    int previewRoot = -1;
};

// Sets the uniforms of shaders/lib/scene.glsl in current program `program` (transforms for the
// preview's camera at `aspect`, lights in eye space, time); names it does not use are skipped.
void setSceneUniforms(GLuint program, const graph::Preview& preview, float aspect, double time);

// Owns the program and texture caches, the preview meshes and an FBO, so that a batch of
// renders (or the editor's frames) reuses all of them. Needs a current GL context (3.3 core)
// for its whole life; not thread-safe.
class Renderer {
public:
    Renderer() = default;
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Draws `program` on preview.mesh with the preview's camera, model transform and lights into
    // a multisampled float FBO cleared to the background, resolves it and leaves the result
    // in the resolve framebuffer. Errors: unknown mesh, compile/link errors (mapped to nodes),
    // texture errors, bad sizes, incomplete framebuffers.
    bool draw(const codegen::Program& program, const graph::Preview& preview, const RenderSettings& settings,
              std::string* error);

    // draw(), then reads back the resolved pixels.
    std::optional<Image> render(const codegen::Program& program, const graph::Preview& preview,
                                const RenderSettings& settings, std::string* error);

    // A program generated with several roots (codegen's Options::roots): each of `roots` (values
    // of sg_preview_root) drawn at settings' size into a tile of one atlas, in one pass and one
    // read-back; the images in the order of `roots`. What a batch of thumbnails needs: one
    // program's state, not a program (and llvmpipe JIT) per thumbnail.
    std::optional<std::vector<Image>> renderTiles(const codegen::Program& program, const graph::Preview& preview,
                                                  const RenderSettings& settings, const std::vector<int>& roots,
                                                  std::string* error);

    // The resolved colour texture of the last draw() (RGBA32F, GL's bottom-up rows), e.g. for
    // the editor to show with ImGui::Image; 0 before the first draw.
    GLuint resolvedTexture() const { return m_resolveColor; }

    // The preview mesh `name` at `detail`, uploaded on first use; null with *error if unknown.
    // A name that is not built in is a mesh file's path (graph::scenePreview resolves it): read
    // once, and again when the file changes on disk; `detail` does not apply to it.
    const GpuMesh* mesh(const std::string& name, MeshDetail detail, std::string* error);
    // What reading the mesh file `name` warned about (no texture coordinates, say); empty for
    // built-in meshes and files not read yet.
    std::vector<std::string> meshWarnings(const std::string& name) const;

    // Binds the preview's environment map (the procedural sky when `environment` names no file,
    // or is off: its light is then zero) to texture `unit`; read once per file, and again when the
    // file changes. False with *error if the file cannot be read.
    bool bindEnvironment(const graph::Environment& environment, int unit, std::string* error);
    // Binds every sampler of `program` for a draw: its textures, and the environment map; sets
    // u_environment_levels in `glProgram` (in use).
    bool bindSamplers(GLuint glProgram, const codegen::Program& program, const graph::Preview& preview, std::string* error);

    // Sets the backdrop uniforms of shaders/lib/background.glsl in `glProgram` (in use) for a view
    // of `aspect`: the flat colour, or with the environment as background its map bound to `unit`.
    // False with *error if the map cannot be read.
    bool setBackground(GLuint glProgram, const graph::Preview& preview, float aspect, int unit, std::string* error);

    // Seconds fed to u_time.
    void setTime(double seconds) { m_time = seconds; }
    double time() const { return m_time; }

    ProgramCache& programs() { return m_programs; }
    TextureCache& textures() { return m_textures; }

    // Whose fault the last failed draw() was: the graph's (its shaders do not build, a texture or
    // mesh is missing or too large, too many textures) or the system's (GL, memory).
    bool lastFailureIsTheGraphs() const { return m_graphsFault; }
    // The most MSAA samples this GL has (GL_MAX_SAMPLES); draw() clamps to it.
    static int maxSamples();

private:
    struct EnvironmentEntry {
        GLuint texture = 0;
        int levels = 1;
        std::filesystem::file_time_type modified;
        SphericalHarmonics9 diffuse{};  // diffuseCoefficients() of the map
    };
    // The preview's environment map, read and uploaded once per file (again when it changes);
    // null with *error if it cannot be read.
    const EnvironmentEntry* environmentMap(const graph::Environment& environment, std::string* error);

    // The environment behind each of `roots`' tiles, into the bound target; depth is left alone.
    bool drawBackground(const graph::Preview& preview, const RenderSettings& settings, size_t roots, int columns,
                        std::string* error);
    // draw() of each root into tiles of settings' size, `columns` a row.
    bool drawTiles(const codegen::Program& program, const graph::Preview& preview, const RenderSettings& settings,
                   const std::vector<int>& roots, int columns, std::string* error);
    bool ensureTargets(int width, int height, int samples, std::string* error);
    void releaseTargets();

    ProgramCache m_programs;
    TextureCache m_textures;
    std::map<std::pair<std::string, MeshDetail>, std::unique_ptr<GpuMesh>> m_meshes;
    struct MeshFileEntry {
        std::unique_ptr<GpuMesh> mesh;
        std::filesystem::file_time_type modified;
        std::uintmax_t bytes = 0;
        std::vector<std::string> warnings;
    };
    std::map<std::string, MeshFileEntry> m_meshFiles;

    std::map<std::string, EnvironmentEntry> m_environments;  // by file; "" the procedural sky
    int m_environmentLevels = 1;  // of the map bound last
    double m_time = 0.0;
    GLuint m_emptyVao = 0;  // for the backdrop's full-screen triangle, which reads no vertex buffer
    bool m_graphsFault = false;

    // Multisampled colour + depth, then a single-sample float colour texture to resolve into.
    GLuint m_msaaFbo = 0, m_msaaColor = 0, m_msaaDepth = 0;
    GLuint m_resolveFbo = 0, m_resolveColor = 0;
    int m_width = 0, m_height = 0, m_samples = -1;
};

}  // namespace render
