// The preview render pass: scene uniforms, MSAA float FBO, resolve, read-back.
#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "render/camera.h"
#include "render/environment_map.h"
#include "render/mesh.h"
#include "render/mesh_file.h"
#include "render/set_error.h"
#include "shaders/embedded.h"

namespace render {

namespace {

GLint location(GLuint program, const char* name) { return glGetUniformLocation(program, name); }

}  // namespace

void setSceneUniforms(GLuint program, const graph::Preview& preview, float aspect, double time) {
    const glm::mat4 view = viewMatrix(preview.camera);
    const glm::mat4 modelView = view * modelMatrix(preview.model);
    const glm::mat4 projection = projectionMatrix(preview.camera, aspect);
    const glm::mat3 normal = normalMatrix(modelView);
    glUniformMatrix4fv(location(program, "u_model_view"), 1, GL_FALSE, glm::value_ptr(modelView));
    glUniformMatrix4fv(location(program, "u_projection"), 1, GL_FALSE, glm::value_ptr(projection));
    glUniformMatrix3fv(location(program, "u_normal_matrix"), 1, GL_FALSE, glm::value_ptr(normal));
    glUniform1f(location(program, "u_time"), static_cast<float>(time));

    const EyeLights lights = eyeSpaceLights(preview.lights, view);
    glUniform1i(location(program, "u_light_count"), lights.count);
    glUniform1iv(location(program, "u_light_type"), kMaxLights, lights.type.data());
    glUniform3fv(location(program, "u_light_position"), kMaxLights, glm::value_ptr(lights.position[0]));
    glUniform3fv(location(program, "u_light_direction"), kMaxLights, glm::value_ptr(lights.direction[0]));
    glUniform3fv(location(program, "u_light_color"), kMaxLights, glm::value_ptr(lights.color[0]));
    glUniform3fv(location(program, "u_light_attenuation"), kMaxLights, glm::value_ptr(lights.attenuation[0]));
    glUniform2fv(location(program, "u_light_spot"), kMaxLights, glm::value_ptr(lights.spot[0]));

    const graph::Environment& environment = preview.environment;
    const glm::mat3 fromEye = environmentFromEye(preview.camera, environment.rotation);
    glUniformMatrix3fv(location(program, "u_environment_from_eye"), 1, GL_FALSE, glm::value_ptr(fromEye));
    glUniform1f(location(program, "u_environment_intensity"),
                environment.enabled ? static_cast<float>(environment.intensity) : 0.0f);
}

Renderer::~Renderer() {
    releaseTargets();
    if (m_emptyVao) glDeleteVertexArrays(1, &m_emptyVao);
    for (auto& [file, entry] : m_environments) glDeleteTextures(1, &entry.texture);
}

void Renderer::releaseTargets() {
    if (m_msaaFbo) glDeleteFramebuffers(1, &m_msaaFbo);
    if (m_resolveFbo) glDeleteFramebuffers(1, &m_resolveFbo);
    if (m_msaaColor) glDeleteRenderbuffers(1, &m_msaaColor);
    if (m_msaaDepth) glDeleteRenderbuffers(1, &m_msaaDepth);
    if (m_resolveColor) glDeleteTextures(1, &m_resolveColor);
    m_msaaFbo = m_resolveFbo = m_msaaColor = m_msaaDepth = m_resolveColor = 0;
    m_width = m_height = 0;
    m_samples = -1;
}

bool Renderer::ensureTargets(int width, int height, int samples, std::string* error) {
    if (width == m_width && height == m_height && samples == m_samples) return true;
    releaseTargets();

    glGenRenderbuffers(1, &m_msaaColor);
    glBindRenderbuffer(GL_RENDERBUFFER, m_msaaColor);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA32F, width, height);
    glGenRenderbuffers(1, &m_msaaDepth);
    glBindRenderbuffer(GL_RENDERBUFFER, m_msaaDepth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glGenFramebuffers(1, &m_msaaFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, m_msaaFbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_msaaColor);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_msaaDepth);
    const GLenum msaaStatus = glCheckFramebufferStatus(GL_FRAMEBUFFER);

    glGenTextures(1, &m_resolveColor);
    glBindTexture(GL_TEXTURE_2D, m_resolveColor);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &m_resolveFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, m_resolveFbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_resolveColor, 0);
    const GLenum resolveStatus = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    if (msaaStatus != GL_FRAMEBUFFER_COMPLETE || resolveStatus != GL_FRAMEBUFFER_COMPLETE) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "framebuffer %dx%d with %d samples is incomplete (status 0x%04x, 0x%04x)",
                      width, height, samples, msaaStatus, resolveStatus);
        releaseTargets();
        setError(error, buf);
        return false;
    }
    m_width = width;
    m_height = height;
    m_samples = samples;
    return true;
}

const GpuMesh* Renderer::mesh(const std::string& name, MeshDetail detail, std::string* error) {
    if (graph::isMeshFile(name) && graph::hasMeshFileExtension(name)) {
        std::error_code ec;
        const auto modified = std::filesystem::last_write_time(name, ec);
        const std::uintmax_t bytes = ec ? 0 : std::filesystem::file_size(name, ec);
        auto found = m_meshFiles.find(name);
        if (found != m_meshFiles.end() && !ec && found->second.modified == modified && found->second.bytes == bytes)
            return found->second.mesh.get();
        std::optional<MeshFile> file = loadMeshFile(name, error);
        if (!file) return nullptr;
        // The new mesh is made while the old one lives, so its address differs from the last one
        // (the evaluator's G-buffer is keyed by it).
        MeshFileEntry entry{std::make_unique<GpuMesh>(file->mesh), modified, bytes, std::move(file->warnings)};
        MeshFileEntry& kept = m_meshFiles[name];
        kept = std::move(entry);
        return kept.mesh.get();
    }
    auto key = std::make_pair(name, detail);
    auto found = m_meshes.find(key);
    if (found != m_meshes.end()) return found->second.get();
    const int resolution = detail == MeshDetail::Fine        ? kFineResolution
                           : detail == MeshDetail::Coarse    ? kCoarseResolution
                           : detail == MeshDetail::Thumbnail ? kThumbnailResolution
                                                             : kMediumResolution;
    std::optional<Mesh> cpu = makeMesh(name, resolution, error);
    if (!cpu) return nullptr;
    auto gpu = std::make_unique<GpuMesh>(*cpu);
    return m_meshes.emplace(std::move(key), std::move(gpu)).first->second.get();
}

std::vector<std::string> Renderer::meshWarnings(const std::string& name) const {
    auto found = m_meshFiles.find(name);
    return found == m_meshFiles.end() ? std::vector<std::string>{} : found->second.warnings;
}

const Renderer::EnvironmentEntry* Renderer::environmentMap(const graph::Environment& environment, std::string* error) {
    const std::string file = environment.enabled ? environment.file : "";
    std::error_code ec;
    const auto modified = file.empty() ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(file, ec);
    auto found = m_environments.find(file);
    if (found != m_environments.end() && found->second.modified == modified) return &found->second;
    std::optional<Image> image = file.empty() ? makeProceduralSky() : readEnvironmentFile(file, error);
    if (!image) return nullptr;
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (image->width > maxSize || image->height > maxSize) {
        setError(error, "environment file " + file + ": " + std::to_string(image->width) + "x" +
                            std::to_string(image->height) + " is larger than this GL's " + std::to_string(maxSize) +
                            " texels a side");
        return nullptr;
    }
    EnvironmentEntry& entry = m_environments[file];
    if (!entry.texture) glGenTextures(1, &entry.texture);
    entry.modified = modified;
    entry.diffuse = diffuseCoefficients(projectOntoSphericalHarmonics(*image));
    GLint bound = 0;  // the active unit's texture, given back: a draw may have bound it already
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    glBindTexture(GL_TEXTURE_2D, entry.texture);
    // Rows top-down as GL's t = 0 first, so t = 0 is straight up as the GLSL lookup expects.
    // 32-bit floats: a real sun is brighter than half floats' 65504, which would become Inf
    // and spread through every MIP level.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, image->width, image->height, 0, GL_RGBA, GL_FLOAT, image->pixels.data());
    // The box-filtered MIP chain of linear radiance is what `blur` picks from.
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
    entry.levels = 1 + static_cast<int>(std::floor(std::log2(static_cast<double>(std::max(image->width, image->height)))));
    return &entry;
}

bool Renderer::bindEnvironment(const graph::Environment& environment, int unit, std::string* error) {
    const EnvironmentEntry* entry = environmentMap(environment, error);
    if (!entry) return false;
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_2D, entry->texture);
    glBindSampler(static_cast<GLuint>(unit), 0);
    glActiveTexture(GL_TEXTURE0);  // as TextureCache::bind leaves it
    m_environmentLevels = entry->levels;
    return true;
}

bool Renderer::bindSamplers(GLuint glProgram, const codegen::Program& program, const graph::Preview& preview,
                            std::string* error) {
    for (const codegen::SamplerInfo& sampler : program.samplers) {
        const bool bound = sampler.environment ? bindEnvironment(preview.environment, sampler.unit, error)
                                               : m_textures.bind(sampler, error);
        if (!bound) return false;
    }
    glUniform1f(glGetUniformLocation(glProgram, "u_environment_levels"), static_cast<float>(m_environmentLevels));
    // The shading nodes' diffuse environment light needs the map's harmonics, not the map; with
    // the environment off it is zero (u_environment_intensity), so nothing is read for it.
    const GLint harmonics = glGetUniformLocation(glProgram, "u_environment_sh");
    if (harmonics >= 0 && preview.environment.enabled) {
        const EnvironmentEntry* entry = environmentMap(preview.environment, error);
        if (!entry) return false;
        glUniform3fv(harmonics, 9, glm::value_ptr(entry->diffuse[0]));
    }
    return true;
}

bool Renderer::setBackground(GLuint glProgram, const graph::Preview& preview, float aspect, int unit,
                             std::string* error) {
    const graph::Vec3d& bg = preview.background;
    glUniform3f(location(glProgram, "u_background"), static_cast<float>(bg[0]), static_cast<float>(bg[1]),
                static_cast<float>(bg[2]));
    const bool environment = preview.environment.enabled && preview.environment.background;
    glUniform1i(location(glProgram, "u_background_environment"), environment ? 1 : 0);
    if (!environment) return true;
    setSceneUniforms(glProgram, preview, aspect, m_time);
    const glm::mat4 eyeFromClip = glm::inverse(projectionMatrix(preview.camera, aspect));
    glUniformMatrix4fv(location(glProgram, "u_eye_from_clip"), 1, GL_FALSE, glm::value_ptr(eyeFromClip));
    glUniform1i(location(glProgram, "sg_background_map"), unit);
    return bindEnvironment(preview.environment, unit, error);
}

bool Renderer::drawBackground(const graph::Preview& preview, const RenderSettings& settings, size_t roots, int columns,
                              std::string* error) {
    auto text = [](const char* path) { return std::string(*shaders::findEmbedded(path)); };
    codegen::Program background;
    background.vertexSource = "#version 330 core\n" + text("stages/pass.vert");
    background.fragmentSource = "#version 330 core\n" + text("lib/environment.glsl") + text("lib/background.glsl") +
                                text("stages/background.frag");
    ProgramError programError;
    const GLuint glProgram = m_programs.get(background, &programError);
    if (!glProgram) {
        setError(error, "the environment background's program: " + programError.summary());
        return false;
    }
    glUseProgram(glProgram);
    if (!setBackground(glProgram, preview, static_cast<float>(settings.width) / static_cast<float>(settings.height), 0,
                       error))
        return false;
    if (!m_emptyVao) glGenVertexArrays(1, &m_emptyVao);
    glBindVertexArray(m_emptyVao);
    glDisable(GL_DEPTH_TEST);
    for (size_t k = 0; k < roots; ++k) {
        const int x = static_cast<int>(k) % columns * settings.width, y = static_cast<int>(k) / columns * settings.height;
        glViewport(x, y, settings.width, settings.height);
        glUniform4f(location(glProgram, "u_viewport"), static_cast<float>(x), static_cast<float>(y),
                    static_cast<float>(settings.width), static_cast<float>(settings.height));
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glBindVertexArray(0);
    glEnable(GL_DEPTH_TEST);
    return true;
}

int Renderer::maxSamples() {
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    return maxSamples;
}

bool Renderer::draw(const codegen::Program& program, const graph::Preview& preview, const RenderSettings& settings,
                    std::string* error) {
    return drawTiles(program, preview, settings, {settings.previewRoot}, 1, error);
}

bool Renderer::drawTiles(const codegen::Program& program, const graph::Preview& preview, const RenderSettings& settings,
                         const std::vector<int>& roots, int columns, std::string* error) {
    const int rows = (static_cast<int>(roots.size()) + columns - 1) / columns;
    const int width = settings.width * columns, height = settings.height * rows;
    // Errors left by earlier code must not be blamed on this draw.
    while (glGetError() != GL_NO_ERROR) {
    }
    m_graphsFault = true;  // until the checks of what the graph asks for are passed
    GLint maxSize = 0, maxSamples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (settings.width <= 0 || settings.height <= 0 || width > maxSize || height > maxSize) {
        setError(error, "render size " + std::to_string(width) + "x" + std::to_string(height) +
                            " is outside 1.." + std::to_string(maxSize));
        return false;
    }
    // 0 and 1 both mean a single sample; a multisampled renderbuffer of 1 sample would still be MSAA.
    const int samples = settings.samples <= 1 ? 0 : std::min(settings.samples, static_cast<int>(maxSamples));

    const GpuMesh* gpuMesh = mesh(preview.mesh, settings.detail, error);
    if (!gpuMesh) return false;
    ProgramError programError;
    const GLuint glProgram = m_programs.get(program, &programError);
    if (!glProgram) {
        setError(error, programError.summary());
        return false;
    }
    GLint textureUnits = 0;
    glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &textureUnits);
    if (program.samplers.size() > static_cast<size_t>(textureUnits)) {
        setError(error, "the graph samples " + std::to_string(program.samplers.size()) + " textures, more than this GL's " +
                            std::to_string(textureUnits) + " texture units (texture nodes: " +
                            codegen::quotedSamplerNodes(program.samplers) + ")");
        return false;
    }
    // Targets first: creating them binds a texture, which would unbind a sampler's.
    m_graphsFault = false;
    if (!ensureTargets(width, height, samples, error)) return false;
    m_textures.beginDraw();

    glBindFramebuffer(GL_FRAMEBUFFER, m_msaaFbo);
    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    // Off so that a plane seen from behind (and open meshes) still draw; the shading context
    // flips the normal of back faces with gl_FrontFacing.
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    const graph::Vec3d& bg = preview.background;
    glClearColor(static_cast<float>(bg[0]), static_cast<float>(bg[1]), static_cast<float>(bg[2]), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // The backdrop before the graph's samplers are bound: its map takes a unit of theirs.
    if (preview.environment.enabled && preview.environment.background &&
        !drawBackground(preview, settings, roots.size(), columns, error)) {
        m_graphsFault = true;
        return false;
    }

    glUseProgram(glProgram);
    if (!bindSamplers(glProgram, program, preview, error)) {
        m_graphsFault = true;
        return false;
    }

    setUniforms(glProgram, program);
    setSceneUniforms(glProgram, preview, static_cast<float>(settings.width) / static_cast<float>(settings.height),
                     m_time);
    // Each root in a tile of its own, left to right and bottom-up in GL's rows; the scissor keeps
    // a tile's pixels (and its MSAA edge samples) inside it.
    if (roots.size() > 1) glEnable(GL_SCISSOR_TEST);
    for (size_t k = 0; k < roots.size(); ++k) {
        const int x = static_cast<int>(k) % columns * settings.width, y = static_cast<int>(k) / columns * settings.height;
        glViewport(x, y, settings.width, settings.height);
        glScissor(x, y, settings.width, settings.height);
        if (!program.previewRoots.empty()) glUniform1i(location(glProgram, "sg_preview_root"), roots[k]);
        gpuMesh->draw();
    }
    glDisable(GL_SCISSOR_TEST);
    glUseProgram(0);

    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_msaaFbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_resolveFbo);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    if (const GLenum glError = glGetError(); glError != GL_NO_ERROR) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "OpenGL error 0x%04x while rendering", glError);
        setError(error, buf);
        return false;
    }
    return true;
}

std::optional<Image> Renderer::render(const codegen::Program& program, const graph::Preview& preview,
                                      const RenderSettings& settings, std::string* error) {
    if (!draw(program, preview, settings, error)) return std::nullopt;
    Image image;
    image.width = settings.width;
    image.height = settings.height;
    const std::size_t rowFloats = static_cast<std::size_t>(image.width) * 4;
    std::vector<float> bottomUp(rowFloats * static_cast<std::size_t>(image.height));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_resolveFbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_FLOAT, bottomUp.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    // GL's row 0 is the bottom; an image's is the top.
    image.pixels.resize(bottomUp.size());
    for (int y = 0; y < image.height; ++y) {
        std::memcpy(image.pixels.data() + static_cast<std::size_t>(y) * rowFloats,
                    bottomUp.data() + static_cast<std::size_t>(image.height - 1 - y) * rowFloats,
                    rowFloats * sizeof(float));
    }
    return image;
}

std::optional<std::vector<Image>> Renderer::renderTiles(const codegen::Program& program, const graph::Preview& preview,
                                                         const RenderSettings& settings, const std::vector<int>& roots,
                                                         std::string* error) {
    if (roots.empty()) return std::vector<Image>();
    const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(roots.size()))));
    if (!drawTiles(program, preview, settings, roots, columns, error)) return std::nullopt;
    const int rows = (static_cast<int>(roots.size()) + columns - 1) / columns;
    const size_t atlasRow = static_cast<size_t>(settings.width) * static_cast<size_t>(columns) * 4;
    std::vector<float> atlas(atlasRow * static_cast<size_t>(settings.height) * static_cast<size_t>(rows));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_resolveFbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, settings.width * columns, settings.height * rows, GL_RGBA, GL_FLOAT, atlas.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    std::vector<Image> images(roots.size());
    const size_t tileRow = static_cast<size_t>(settings.width) * 4;
    for (size_t k = 0; k < roots.size(); ++k) {
        Image& image = images[k];
        image.width = settings.width;
        image.height = settings.height;
        image.pixels.resize(tileRow * static_cast<size_t>(settings.height));
        const size_t x = k % static_cast<size_t>(columns) * tileRow;
        const size_t y0 = k / static_cast<size_t>(columns) * static_cast<size_t>(settings.height);
        for (int y = 0; y < settings.height; ++y)  // top-down, as render() gives
            std::memcpy(image.pixels.data() + static_cast<size_t>(y) * tileRow,
                        atlas.data() + (y0 + static_cast<size_t>(settings.height - 1 - y)) * atlasRow + x,
                        tileRow * sizeof(float));
    }
    return images;
}

}  // namespace render
