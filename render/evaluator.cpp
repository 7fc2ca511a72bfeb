// G-buffer, value textures recycled after their last reader, one full-screen triangle per pass.
#include "render/evaluator.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "render/set_error.h"
#include "shaders/embedded.h"

namespace render {

namespace {

// Texture units of a pass: the node's own samplers take units from 0 (codegen numbers them), the
// evaluator's the top of the 32 a fragment stage has.
constexpr GLint kBackgroundUnit = 10;  // the environment map behind the mesh
constexpr GLint kTexcoordUnit = 11;
constexpr GLint kGBufferUnit = 12;  // 12..15: position, normal, tangent, bitangent
constexpr GLint kInputUnit = 16;    // 16..31: sg_pass_in0..15
constexpr size_t kKeptValues = 16;  // free value textures kept for the next draw

std::string embedded(const char* path) { return std::string(*shaders::findEmbedded(path)); }

// A program from hand-written stages (the G-buffer's and the composite's), through the cache.
codegen::Program fixedProgram(const std::string& vertexBody, const char* fragment) {
    codegen::Program p;
    p.vertexSource = "#version 330 core\n" + embedded("lib/scene.glsl") + vertexBody;
    // The evaluator's own stages show the backdrop (lib/background.glsl) where the mesh is not.
    p.fragmentSource = "#version 330 core\n" + embedded("lib/environment.glsl") + embedded("lib/background.glsl") + embedded(fragment);
    return p;
}

GLuint makeFloatTexture(int width, int height) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

void bindUnit(GLuint program, const char* name, GLint unit, GLuint texture) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_2D, texture);
    glBindSampler(static_cast<GLuint>(unit), 0);
    const GLint location = glGetUniformLocation(program, name);
    if (location >= 0) glUniform1i(location, unit);
}

// The scene the G-buffer depends on: everything but lights, time and background.
std::string sceneKey(const graph::Preview& p, const RenderSettings& s) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "%s|%d|%.17g,%.17g,%.17g,%.17g|%.17g,%.17g,%.17g|%.17g,%.17g,%.17g|%dx%d",
                  p.mesh.c_str(), static_cast<int>(s.detail), p.camera.yaw, p.camera.pitch, p.camera.distance,
                  p.camera.fov, p.model.scale[0], p.model.scale[1], p.model.scale[2], p.model.rotation[0],
                  p.model.rotation[1], p.model.rotation[2], s.width, s.height);
    return buf;
}

Image readTexture(GLuint fbo, GLuint texture, int width, int height) {
    Image image;
    image.width = width;
    image.height = height;
    const size_t row = static_cast<size_t>(width) * 4;
    std::vector<float> bottomUp(row * static_cast<size_t>(height));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, bottomUp.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    image.pixels.resize(bottomUp.size());
    for (int y = 0; y < height; ++y)  // GL's row 0 is the bottom
        std::memcpy(image.pixels.data() + static_cast<size_t>(y) * row,
                    bottomUp.data() + static_cast<size_t>(height - 1 - y) * row, row * sizeof(float));
    return image;
}

}  // namespace

Evaluator::~Evaluator() {
    releaseTextures();
    if (m_emptyVao) glDeleteVertexArrays(1, &m_emptyVao);
    if (m_thumbnailFbo) glDeleteFramebuffers(1, &m_thumbnailFbo);
    if (m_thumbnail) glDeleteTextures(1, &m_thumbnail);
}

std::optional<Image> Evaluator::drawThumbnail(GLuint texture, graph::ValueType type, const graph::Preview& preview,
                                              int size, std::string* error) {
    ProgramError programError;
    const GLuint program =
        m_renderer.programs().get(fixedProgram(embedded("stages/pass.vert"), "stages/thumbnail.frag"), &programError);
    if (!program) {
        setError(error, "the evaluator's thumbnail program: " + programError.summary());
        return std::nullopt;
    }
    if (size != m_thumbnailSize) {
        if (m_thumbnailFbo) glDeleteFramebuffers(1, &m_thumbnailFbo);
        if (m_thumbnail) glDeleteTextures(1, &m_thumbnail);
        m_thumbnail = makeFloatTexture(size, size);
        glGenFramebuffers(1, &m_thumbnailFbo);
        glBindFramebuffer(GL_FRAMEBUFFER, m_thumbnailFbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_thumbnail, 0);
        m_thumbnailSize = size;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, m_thumbnailFbo);
    glViewport(0, 0, size, size);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(program);
    bindUnit(program, "sg_value", kInputUnit, texture);
    bindUnit(program, "sg_coverage", kGBufferUnit, m_gbuffer[static_cast<int>(GBufferTarget::Position)]);
    if (!m_renderer.setBackground(program, preview, static_cast<float>(m_width) / static_cast<float>(m_height),
                                  kBackgroundUnit, error))
        return std::nullopt;
    glUniform1i(glGetUniformLocation(program, "u_components"), graph::componentCount(type));
    glUniform2f(glGetUniformLocation(program, "u_scale"), static_cast<float>(m_width) / static_cast<float>(size),
                static_cast<float>(m_height) / static_cast<float>(size));
    glDrawArrays(GL_TRIANGLES, 0, 3);
    Image image = readTexture(m_thumbnailFbo, m_thumbnail, size, size);
    glBindFramebuffer(GL_FRAMEBUFFER, m_passFbo);
    glViewport(0, 0, m_width, m_height);
    glEnable(GL_DEPTH_TEST);
    return image;
}

size_t Evaluator::peakBytes() const {
    const size_t pixels = static_cast<size_t>(m_width) * static_cast<size_t>(m_height);
    const size_t floatTexture = pixels * 16;  // RGBA32F
    return floatTexture * (kGBufferTargets + 1 + m_peakValues) + pixels * 4 /* depth */ +
           static_cast<size_t>(m_thumbnailSize) * static_cast<size_t>(m_thumbnailSize) * 16;
}

void Evaluator::releaseTextures() {
    if (m_gbufferFbo) glDeleteFramebuffers(1, &m_gbufferFbo);
    if (m_passFbo) glDeleteFramebuffers(1, &m_passFbo);
    if (m_gbufferDepth) glDeleteRenderbuffers(1, &m_gbufferDepth);
    glDeleteTextures(kGBufferTargets, m_gbuffer);
    if (!m_freeValues.empty()) glDeleteTextures(static_cast<GLsizei>(m_freeValues.size()), m_freeValues.data());
    if (m_result) glDeleteTextures(1, &m_result);
    if (m_unlinked) glDeleteTextures(1, &m_unlinked);
    m_gbufferFbo = m_passFbo = m_gbufferDepth = m_result = m_unlinked = 0;
    for (GLuint& t : m_gbuffer) t = 0;
    m_freeValues.clear();
    m_gbufferKey.clear();
    m_width = m_height = 0;
}

// A texture for a pass to write. Passes write only the pixels the mesh covers; a new texture is
// cleared so that the background pixels a 2x2 quad at the silhouette reads are finite (a recycled
// one holds an earlier pass's values there).
GLuint Evaluator::takeValueTexture() {
    if (m_freeValues.empty()) {
        const GLuint t = makeFloatTexture(m_width, m_height);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        return t;
    }
    const GLuint t = m_freeValues.back();
    m_freeValues.pop_back();
    return t;
}

bool Evaluator::ensureGBuffer(const graph::Preview& preview, const RenderSettings& settings, std::string* error) {
    // The mesh first: a mesh file changed on disk is a new GpuMesh, so a new scene.
    const GpuMesh* mesh = m_renderer.mesh(preview.mesh, settings.detail, error);
    if (!mesh) return false;
    char address[32];
    std::snprintf(address, sizeof address, "|%p", static_cast<const void*>(mesh));
    const std::string key = sceneKey(preview, settings) + address;
    if (key == m_gbufferKey) return true;
    if (settings.width != m_width || settings.height != m_height) {
        releaseTextures();
        m_width = settings.width;
        m_height = settings.height;
        for (GLuint& t : m_gbuffer) t = makeFloatTexture(m_width, m_height);
        m_result = makeFloatTexture(m_width, m_height);
        // As small as can be with the value textures' power-of-two-ness (llvmpipe compiles a
        // program again for a sampler's other kind: linking a slot bound to a 1x1 texture cost
        // blinn_phong's generic pass 340 ms at 417x417), so that linking the slot costs no compile.
        auto powerOfTwo = [](int n) { return (n & (n - 1)) == 0; };
        m_unlinked = makeFloatTexture(powerOfTwo(m_width) ? 1 : 3, powerOfTwo(m_height) ? 1 : 3);
        glGenRenderbuffers(1, &m_gbufferDepth);
        glBindRenderbuffer(GL_RENDERBUFFER, m_gbufferDepth);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, m_width, m_height);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glGenFramebuffers(1, &m_gbufferFbo);
        glBindFramebuffer(GL_FRAMEBUFFER, m_gbufferFbo);
        GLenum buffers[kGBufferTargets];
        for (int k = 0; k < kGBufferTargets; ++k) {
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(k), GL_TEXTURE_2D,
                                   m_gbuffer[k], 0);
            buffers[k] = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(k);
        }
        glDrawBuffers(kGBufferTargets, buffers);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_gbufferDepth);
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        // Passes test against the mesh's depth (never writing it): background pixels are skipped.
        glGenFramebuffers(1, &m_passFbo);
        glBindFramebuffer(GL_FRAMEBUFFER, m_passFbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_gbufferDepth);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "the evaluator's G-buffer %dx%d is incomplete (status 0x%04x)", m_width,
                          m_height, status);
            releaseTextures();
            setError(error, buf);
            return false;
        }
    }
    ProgramError programError;
    const GLuint program =
        m_renderer.programs().get(fixedProgram(embedded("stages/standard.vert"), "stages/gbuffer.frag"), &programError);
    if (!program) {
        setError(error, "the evaluator's G-buffer program: " + programError.summary());
        return false;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, m_gbufferFbo);
    glViewport(0, 0, m_width, m_height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(program);
    setSceneUniforms(program, preview, static_cast<float>(m_width) / static_cast<float>(m_height), 0.0);
    mesh->draw();
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    m_gbufferKey = key;
    return true;
}

bool Evaluator::buildOwnProgram(const codegen::Pass& pass, const graph::Preview& preview, const RenderSettings& settings,
                                std::string* error) {
    // Two passes: the generic program writes a value (from constants), the own one reads it in
    // every slot it links, so that its draw binds textures as a real evaluation does.
    codegen::PassPlan plan;
    codegen::Pass zero = pass;
    std::fill(zero.inputs.begin(), zero.inputs.end(), -1);
    zero.texcoord = -1;
    zero.target = 0;
    codegen::Pass own = pass;
    own.generic = codegen::Program();
    for (int& v : own.inputs)
        if (v >= 0) v = 0;
    own.texcoord = -1;
    own.target = 1;
    plan.passes = {std::move(zero), std::move(own)};
    plan.valueCount = 2;
    plan.result = 1;
    plan.resultPasses = 2;
    plan.lastRead = {1, -1};
    // The zero pass's own program is not asked for: the list is put back as it was.
    std::vector<codegen::Pass> unbuilt = std::move(m_unbuilt);
    std::unordered_set<size_t> sources = std::move(m_unbuiltSources);
    const bool drawn = draw(plan, preview, settings, error);
    m_unbuilt = std::move(unbuilt);
    m_unbuiltSources = std::move(sources);
    return drawn;
}

bool Evaluator::draw(const codegen::PassPlan& plan, const graph::Preview& preview, const RenderSettings& settings,
                     std::string* error, EvaluatedThumbnails* thumbnails) {
    m_passesDrawn = 0;
    while (glGetError() != GL_NO_ERROR) {
    }
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (settings.width <= 0 || settings.height <= 0 || settings.width > maxSize || settings.height > maxSize) {
        setError(error, "render size " + std::to_string(settings.width) + "x" + std::to_string(settings.height) +
                            " is outside 1.." + std::to_string(maxSize));
        return false;
    }
    if (plan.result < 0) {
        setError(error, "the evaluator was given no passes");
        return false;
    }
    if (!ensureGBuffer(preview, settings, error)) return false;
    if (!m_emptyVao) glGenVertexArrays(1, &m_emptyVao);

    const float aspect = static_cast<float>(m_width) / static_cast<float>(m_height);
    std::vector<GLuint> values(static_cast<size_t>(plan.valueCount), 0);
    size_t live = 0;
    m_peakValues = 0;
    // Per pass, the values whose last reader it is: they go back to the pool after it.
    std::vector<std::vector<size_t>> lastReadBy(plan.passes.size());
    for (size_t v = 0; v < values.size() && v < plan.lastRead.size(); ++v) {
        const int p = plan.lastRead[v];
        if (p >= 0 && static_cast<size_t>(p) < lastReadBy.size() && static_cast<int>(v) != plan.result)
            lastReadBy[static_cast<size_t>(p)].push_back(v);
    }
    auto release = [&](size_t p) {
        for (size_t v : lastReadBy[p])
            if (values[v]) {
                m_freeValues.push_back(values[v]);
                values[v] = 0;
                --live;
            }
    };
    glBindFramebuffer(GL_FRAMEBUFFER, m_passFbo);
    glViewport(0, 0, m_width, m_height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);  // the pass triangle at depth 1 passes where the mesh is nearer
    glDepthMask(GL_FALSE);
    glDisable(GL_BLEND);
    glBindVertexArray(m_emptyVao);
    m_renderer.textures().beginDraw();
    // Per value: the thumbnails (indices into thumbnails->nodes) that show it.
    std::vector<std::vector<size_t>> thumbnailsOf(values.size());
    if (thumbnails) {
        thumbnails->images.assign(thumbnails->nodes.size(), std::nullopt);
        for (size_t k = 0; k < thumbnails->nodes.size(); ++k)
            for (const codegen::ShownValue& s : plan.shown)
                if (s.node == thumbnails->nodes[k]) thumbnailsOf[static_cast<size_t>(s.value)].push_back(k);
    }
    bool ok = true;
    // The passes that only show nodes are drawn for their thumbnails alone: a broken node that
    // feeds nothing must not keep the preview from its picture.
    const size_t passes = thumbnails ? plan.passes.size() : std::min(plan.resultPasses, plan.passes.size());
    for (size_t p = 0; p < passes && ok; ++p) {
        const codegen::Pass& pass = plan.passes[p];
        ProgramError programError;
        // The pass's own program if it is built, else its generic one (built once for every
        // graph, warmed at start-up) rather than a compile now; the own one is left to build later.
        const bool own = pass.generic.fragmentSource.empty() || m_renderer.programs().contains(pass.program);
        const codegen::Program* drawnProgram = own ? &pass.program : &pass.generic;
        GLuint program = m_renderer.programs().get(*drawnProgram, &programError);
        if (!program && !own) {  // a generic program that does not build: the pass's own, now
            drawnProgram = &pass.program;
            program = m_renderer.programs().get(pass.program, &programError);
        } else if (!own && m_unbuiltSources.insert(std::hash<std::string>()(pass.program.fragmentSource)).second) {
            m_unbuilt.push_back(pass);
        }
        const codegen::Program& drawn = *drawnProgram;
        if (!program) {
            setError(error, "node \"" + pass.node + "\": its evaluator pass does not build: " + programError.summary());
            ok = false;
            break;
        }
        // Targets first: binding a texture to attach it would unbind a sampler's.
        const GLuint target = takeValueTexture();
        values[static_cast<size_t>(pass.target)] = target;
        m_peakValues = std::max(m_peakValues, ++live);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target, 0);
        setUniforms(program, drawn);
        setSceneUniforms(program, preview, aspect, m_renderer.time());
        if (!m_renderer.bindSamplers(program, drawn, preview, error)) ok = false;
        bindUnit(program, "sg_gbuffer_position", kGBufferUnit, m_gbuffer[static_cast<int>(GBufferTarget::Position)]);
        bindUnit(program, "sg_gbuffer_normal", kGBufferUnit + 1, m_gbuffer[static_cast<int>(GBufferTarget::Normal)]);
        bindUnit(program, "sg_gbuffer_tangent", kGBufferUnit + 2, m_gbuffer[static_cast<int>(GBufferTarget::Tangent)]);
        bindUnit(program, "sg_gbuffer_bitangent", kGBufferUnit + 3,
                 m_gbuffer[static_cast<int>(GBufferTarget::Bitangent)]);
        bindUnit(program, "sg_pass_texcoord", kTexcoordUnit,
                 pass.texcoord < 0 ? m_gbuffer[static_cast<int>(GBufferTarget::Texcoord)]
                                   : values[static_cast<size_t>(pass.texcoord)]);
        GLint linked = 0;
        for (size_t k = 0; k < pass.inputs.size(); ++k) {
            const std::string name = "sg_pass_in" + std::to_string(k);
            // An unlinked slot is a sampler the program still names (and llvmpipe still reads, in
            // the branch not taken): a tiny texture, so that the read stays in the cache.
            const int value = pass.inputs[k];
            if (value >= 0) linked |= 1 << k;
            bindUnit(program, name.c_str(), kInputUnit + static_cast<GLint>(k),
                     value >= 0 ? values[static_cast<size_t>(value)] : m_unlinked);
        }
        if (const GLint at = glGetUniformLocation(program, "sg_pass_linked_inputs"); at >= 0) glUniform1i(at, linked);
        if (const GLint at = glGetUniformLocation(program, "sg_pass_scalar_inputs"); at >= 0)
            glUniform1i(at, static_cast<GLint>(pass.scalarInputs));
        if (const GLint at = glGetUniformLocation(program, "sg_pass_constant_inputs"); at >= 0)
            glUniform1i(at, static_cast<GLint>(pass.constantInputs));
        if (!ok) break;
        glDrawArrays(GL_TRIANGLES, 0, 3);
        ++m_passesDrawn;
        for (size_t k : thumbnailsOf[static_cast<size_t>(pass.target)]) {
            const codegen::ShownValue* shown = nullptr;
            for (const codegen::ShownValue& s : plan.shown)
                if (s.value == pass.target) shown = &s;
            thumbnails->images[k] = drawThumbnail(target, shown->type, preview, thumbnails->size, error);
            if (!thumbnails->images[k]) ok = false;
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target, 0);
        }
        release(p);
    }
    if (ok) {  // the output over the background, into the result texture
        ProgramError programError;
        const GLuint program =
            m_renderer.programs().get(fixedProgram(embedded("stages/pass.vert"), "stages/composite.frag"), &programError);
        if (!program) {
            setError(error, "the evaluator's composite program: " + programError.summary());
            ok = false;
        } else {
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_result, 0);
            glDisable(GL_DEPTH_TEST);  // every pixel: the background too
            glUseProgram(program);
            bindUnit(program, "sg_value", kInputUnit, values[static_cast<size_t>(plan.result)]);
            bindUnit(program, "sg_coverage", kGBufferUnit, m_gbuffer[static_cast<int>(GBufferTarget::Position)]);
            if (m_renderer.setBackground(program, preview, static_cast<float>(m_width) / static_cast<float>(m_height),
                                         kBackgroundUnit, error))
                glDrawArrays(GL_TRIANGLES, 0, 3);
            else
                ok = false;
        }
    }
    for (GLuint& v : values)
        if (v) m_freeValues.push_back(v);
    // A wide graph's peak stays in the pool only up to a few textures (4 MB each at 512^2).
    if (m_freeValues.size() > kKeptValues) {
        glDeleteTextures(static_cast<GLsizei>(m_freeValues.size() - kKeptValues), m_freeValues.data() + kKeptValues);
        m_freeValues.resize(kKeptValues);
    }
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glUseProgram(0);
    glBindVertexArray(0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glActiveTexture(GL_TEXTURE0);
    if (!ok) return false;
    if (const GLenum glError = glGetError(); glError != GL_NO_ERROR) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "OpenGL error 0x%04x while evaluating", glError);
        setError(error, buf);
        return false;
    }
    return true;
}

std::optional<Image> Evaluator::render(const codegen::PassPlan& plan, const graph::Preview& preview,
                                       const RenderSettings& settings, std::string* error) {
    if (!draw(plan, preview, settings, error)) return std::nullopt;
    return readTexture(m_passFbo, m_result, m_width, m_height);
}

Image Evaluator::readGBuffer(GBufferTarget target) const {
    return readTexture(m_passFbo, m_gbuffer[static_cast<int>(target)], m_width, m_height);
}

}  // namespace render
