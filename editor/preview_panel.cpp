// Preview panel: asks the worker for a render only when the graph, the scene or the size changed.
#include "editor/preview_panel.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "codegen/glsl_check.h"
#include "editor/canvas_style.h"
#include "editor/imgui_values.h"
#include "editor/mesh_detail.h"
#include "editor/probe.h"
#include "editor/thumbnail_plan.h"
#include "editor/wake.h"
#include "graph/commands.h"
#include "graph/validate.h"
#include "graph/view_output.h"

namespace editor {

namespace {

render::RenderSettings settingsFor(const graph::Graph& graph, int size, int samples) {
    render::RenderSettings settings;
    settings.width = settings.height = size;
    settings.samples = samples;
    settings.detail = previewDetail(graph, size);
    return settings;
}

const char* kLightTypes[] = {"point", "directional", "spot"};

// `x` rounded to 1/steps: an orbit or zoom saves 2.7, not 2.7000000000000002.
double tidy(double x, double steps) { return std::round(x * steps) / steps; }

// glslang's trailer after the first error ("'' : compilation terminated") says nothing more.
void dropTrailers(std::vector<graph::Diagnostic>& diagnostics) {
    diagnostics.erase(std::remove_if(diagnostics.begin(), diagnostics.end(),
                                     [](const graph::Diagnostic& d) {
                                         return d.message.find("'' : compilation terminated") != std::string::npos;
                                     }),
                      diagnostics.end());
}

}  // namespace

void PreviewPanel::update(const Document& document, const graph::NodeRegistry& registry) {
    for (const RenderResult& result : m_worker.take(RenderKind::Preview)) receive(result);
    if (std::optional<ShaderCheck::Verdict> verdict = m_check.take(); verdict && verdict->ticket == m_checkTicket) {
        receive(std::move(*verdict));
    }
    if (document.revision() == m_programRevision && m_thumbnailRoots == m_programThumbnailRoots && m_viewed == m_programViewed &&
        m_scopeKey == m_programScopeKey)
        return;
    m_programRevision = document.revision();
    m_programThumbnailRoots = m_thumbnailRoots;
    m_programViewed = m_viewed;
    m_programScopeKey = m_scopeKey;
    const graph::Graph& source = m_scope ? *m_scope : document.graph();
    // A viewed node output (Ctrl+Shift+click) is the graph with its output node showing it: the
    // compiled program, the evaluator and the thumbnails' roots all draw that graph.
    std::optional<graph::Graph> viewing;
    std::string notViewable;
    if (m_viewed) viewing = graph::viewingOutput(source, registry, *m_viewed, &notViewable);
    if (viewing) m_viewedGraph = std::move(*viewing);
    else m_programViewed.reset();
    const graph::Graph& graph = m_programViewed ? m_viewedGraph : source;
    // Two programs, each compared with its own last version (so that a value edit stays a value
    // edit): the graph's own, and the one with every node as a root that the thumbnails share.
    const LiveProgram::Change plain = m_plain.update(graph, registry);
    LiveProgram::Change shared = LiveProgram::Change::None;
    codegen::Options options;
    if (m_thumbnailRoots) options.roots = thumbnailRoots(graph, registry);
    if (!options.roots.empty()) {
        shared = m_shared.update(graph, registry, options);
        if (shared == LiveProgram::Change::Shaders) m_sharedRejected = false;  // new code: worth a try
    }
    // Taken on trust until glslang's verdict comes (receive(Verdict)), which may refuse it.
    const bool useShared = !options.roots.empty() && m_shared.ok() && !m_sharedRejected;
    m_lastChange = useShared != m_usingShared ? LiveProgram::Change::Shaders : useShared ? shared : plain;
    m_usingShared = useShared;
    // Under a millisecond for the examples (docs/performance.md): while a new program compiles,
    // the preview's picture and the thumbnails' within a few passes' time. Planning costs some
    // 30 us a pass on the UI thread, so very large graphs wait for their compile.
    // A value edit re-plans only a small graph (its passes' uniforms change); a larger one's
    // compiled program is built already, or its preview waits for it.
    const bool valueEdit = m_lastChange != LiveProgram::Change::Shaders;
    codegen::PassPlanResult planned;
    if (graph.nodes.size() > kMaxEvaluatedNodes) {
        planned.fallback = "more than " + std::to_string(kMaxEvaluatedNodes) + " nodes";
    } else if (valueEdit && !(m_evaluation && m_evaluation->passes.size() <= kReplannedPasses)) {
        planned.fallback = m_evaluation ? "a value edit of a large graph" : m_evaluationFallback;
    } else {
        std::vector<std::string> shown;
        for (const graph::Link& root : options.roots) shown.push_back(root.node);
        planned = codegen::planPasses(graph, registry, shown);
    }
    m_evaluationFallback = planned.fallback;
    m_evaluation = planned.ok() ? std::make_shared<const codegen::PassPlan>(std::move(planned.plan)) : nullptr;
    if (m_lastChange == LiveProgram::Change::Shaders) {
        const bool usesTime = live().ok() && codegen::usesTime(live().program());
        if (usesTime != m_usesTime) holdTime();
        m_usesTime = usesTime;
        m_programChanged = true;
        // The previous verdict stays on the nodes until this one comes (no badge flickers off
        // and on while a broken node is edited).
        m_checkTicket = 0;
        if (live().ok()) {
            m_checkTicket = m_check.post(live().program(), graph);
        } else {
            m_programGlslang.clear();
        }
    }
    m_detachedGlslang = live().ok() ? checkDetachedCustomCode(source, registry) : std::vector<graph::Diagnostic>();
    joinShaderDiagnostics();
    if (!live().ok()) {
        // Nothing to render: the fallback shows at once, and renders still on their way are dropped.
        m_shownTicket = m_postedTicket;
        m_shownOk = false;
        m_renderError.clear();
        m_compileMessages.clear();
    }
    rebuildNodeErrors();
}

void PreviewPanel::receive(ShaderCheck::Verdict verdict) {
    m_checkTicket = 0;
    dropTrailers(verdict.diagnostics);
    // The verdict is on live()'s program: a change of program posts a new check.
    if (m_usingShared && !verdict.diagnostics.empty()) {
        // The roots bring in code that does not feed the output (a broken custom node on its own):
        // the preview goes on without them (update() regenerates now, and checks that program),
        // and the thumbnails make programs of their own.
        m_sharedRejected = true;
        m_programRevision = ~0ull;
        return;
    }
    m_programGlslang = std::move(verdict.diagnostics);
    joinShaderDiagnostics();
    rebuildNodeErrors();
}

void PreviewPanel::joinShaderDiagnostics() {
    m_glslang = m_programGlslang;
    m_glslang.insert(m_glslang.end(), m_detachedGlslang.begin(), m_detachedGlslang.end());
}

// A custom node that does not (yet) feed the output is not in the program, so glslang has not seen
// its code: it is checked in the graph cut at its first output, and its own errors are kept.
// Any edit can change those cut graphs; a cut graph's sources key glslang's verdict on it, so
// only new code is parsed again.
std::vector<graph::Diagnostic> PreviewPanel::checkDetachedCustomCode(const graph::Graph& graph,
                                                                     const graph::NodeRegistry& registry) {
    std::vector<graph::Diagnostic> out;
    std::map<std::string, std::vector<graph::Diagnostic>> verdicts;
    const std::vector<std::string>& inProgram = live().program().sourceMap.nodes;  // every node it contains
    for (const graph::Node& n : graph.nodes) {
        const graph::NodeDefinition* d = registry.resolve(n);
        if (!d || !d->portsFromCode || d->outputs.empty()) continue;
        if (std::find(inProgram.begin(), inProgram.end(), n.id) != inProgram.end()) continue;
        codegen::Options options;
        options.root = graph::Link{n.id, d->outputs.front().name};
        options.initializeUniforms = false;
        const codegen::Result cut = codegen::generate(graph, registry, options);
        if (!cut.ok()) {
            // Validation's findings are listed already; the generator's verdict on the code is not.
            for (const graph::Diagnostic& d : cut.diagnostics)
                if (d.node == n.id && d.field == "code") out.push_back(d);
            continue;
        }
        const std::string key = n.id + '\0' + cut.program.vertexSource + '\0' + cut.program.fragmentSource;
        auto known = m_detachedVerdicts.find(key);
        std::vector<graph::Diagnostic> verdict;
        if (known != m_detachedVerdicts.end()) {
            verdict = known->second;
        } else {
            for (graph::Diagnostic& diagnostic : codegen::checkWithGlslang(cut.program, graph))
                if (diagnostic.node == n.id) verdict.push_back(std::move(diagnostic));
            dropTrailers(verdict);
        }
        out.insert(out.end(), verdict.begin(), verdict.end());
        verdicts.emplace(key, std::move(verdict));
    }
    m_detachedVerdicts = std::move(verdicts);
    return out;
}

void PreviewPanel::rebuildNodeErrors() {
    m_nodeErrors.clear();
    auto add = [this](const std::string& node, const std::string& text) {
        std::string& all = m_nodeErrors[node];
        all += (all.empty() ? "" : "\n") + text;
    };
    for (const graph::Diagnostic& d : m_glslang)
        if (d.severity == graph::Severity::Error && !d.node.empty()) add(d.node, d.message);
    // The generator's refusals of a custom node's code (arrays the driver could not afford).
    for (const graph::Diagnostic& d : live().diagnostics())
        if (d.severity == graph::Severity::Error && d.field == "code" && !d.node.empty()) add(d.node, d.message);
    // The driver usually says again what glslang said, in other words: a node glslang has
    // flagged keeps glslang's message (it has the line in the node's code), and a message on no
    // node adds nothing when glslang already rejected the program.
    m_driverMessages.clear();
    for (const render::ShaderMessage& message : m_compileMessages) {
        const bool repeated = message.node.empty() ? graph::hasErrors(m_programGlslang) : m_nodeErrors.count(message.node) > 0;
        if (!repeated) m_driverMessages.push_back(message);
    }
    for (const render::ShaderMessage& message : m_driverMessages) add(message.node, message.text);
}

void PreviewPanel::receive(const RenderResult& result) {
    if (result.ticket <= m_shownTicket) return;
    if (result.evaluated) {  // shown until the compiled program's picture of the same ticket comes
        if (!result.ok || result.ticket <= m_evaluatedTicket) return;
        m_evaluatedTicket = result.ticket;
        m_display.upload(result.rgba.data(), result.width, result.height);
        return;
    }
    // A failed render of a program since replaced says nothing about the current one (the roots'
    // program glslang has refused since it was posted, say): the next picture is on its way.
    if (!result.ok && result.ticket < m_shaderTicket) return;
    if (!result.ok && !result.compileError.messages.empty() && m_usingShared) {
        // The driver rejects what glslang let through, in code the roots brought in: the preview
        // goes on with the graph's own program (update() regenerates now).
        m_sharedRejected = true;
        m_programRevision = ~0ull;
        return;
    }
    m_shownTicket = result.ticket;
    m_shownOk = result.ok;
    m_shownSeconds = result.seconds;
    m_renderNotes = result.notes;
    m_compileMessages.clear();
    for (const render::ShaderMessage& message : result.compileError.messages)
        if (message.error) m_compileMessages.push_back(message);
    rebuildNodeErrors();
    // A compile failure shows as its messages; anything else (a missing texture) as the error.
    m_renderError = result.ok || !m_compileMessages.empty() ? std::string() : result.error;
    if (result.ok) m_display.upload(result.rgba.data(), result.width, result.height);
}

void PreviewPanel::render(const Document& document, int size) {
    // Keyed on the revision live() was made from: an edit made later in this frame (the canvas
    // draws before the preview) is posted next frame, with its program.
    if (!live().ok()) return;
    const double now = ImGui::GetTime();
    if (animating() && m_playStart < 0.0) m_playStart = now;
    const bool changed = m_programChanged || m_programRevision != m_postedRevision || size != m_postedSize;
    bool draft = false;
    if (changed) {
        // A change soon after the previous one is a drag (a slider, the orbit): a draft keeps up.
        draft = !m_programChanged && now - m_lastChangeTime < kDraftWindow;
        m_lastChangeTime = now;
    } else if (m_postedDraft && now - m_lastChangeTime >= kDraftWindow) {
        // A draft whose drag has ended: its full picture is due.
    } else if (m_postedDraft) {
        requestFrameWithin(kDraftWindow - (now - m_lastChangeTime));  // the drag may still go on
        return;
    } else if (m_usesTime && time() != m_postedTime) {
        // The next frame once the last one is on screen (the worker is never handed a backlog),
        // and no sooner than the frame rate says; paused, the one frame of a restart.
        if (m_shownTicket < m_postedTicket) return;  // the worker wakes the loop when it is there
        const double wait = m_postedAt + 1.0 / kAnimationFps - now;
        if (wait > 0.0) {
            requestFrameWithin(wait);
            return;
        }
    } else {
        return;  // nothing new
    }
    m_postedRevision = m_programRevision;
    m_postedSize = size;
    m_postedDraft = draft;
    const graph::Graph& graph = document.graph();
    RenderJob job;
    job.kind = RenderKind::Preview;
    job.program = live().program();
    job.evaluation = m_evaluation;  // drawn only while the worker builds the program (RenderJob)
    job.preview = graph::scenePreview(graph);
    // Half the size in each direction: a quarter of the fragments. The multisampling stays, since
    // llvmpipe JIT-compiles a shader again for another sample count.
    job.settings = settingsFor(graph, draft ? std::max(64, size / 2) : size, kPreviewSamples);
    job.time = time();
    m_postedTime = job.time;
    m_postedAt = now;
    m_postedTicket = m_worker.post(std::move(job));
    if (changed) m_changeTicket = m_postedTicket;
    if (m_programChanged) m_shaderTicket = m_postedTicket;
    m_programChanged = false;
}

double PreviewPanel::time() const {
    if (!animating() || m_playStart < 0.0) return m_playedTime;
    return m_playedTime + (ImGui::GetTime() - m_playStart);
}

void PreviewPanel::holdTime() {
    m_playedTime = time();  // paused at the time shown, or playing on from it
    m_playStart = -1.0;
}

void PreviewPanel::setPlaying(bool playing) {
    if (playing == m_playing) return;
    holdTime();
    m_playing = playing;
}

void PreviewPanel::setShown(bool shown) {
    if (shown == m_shown) return;
    holdTime();
    m_shown = shown;
}

void PreviewPanel::draw(Document& document) {
    // The width as if the side panel's scrollbar were shown: sized to what is left beside it, the
    // preview would shrink when a tall inspector brings the scrollbar, which then goes, and so on,
    // a new size (and render) every frame while a texture node is selected.
    const bool scrolling = ImGui::GetScrollMaxY() > 0.0f;
    const float width = ImGui::GetContentRegionAvail().x - (scrolling ? 0.0f : ImGui::GetStyle().ScrollbarSize);
    const float size = std::max(64.0f, std::min(width, ImGui::GetContentRegionAvail().y - 150.0f));
    drawImage(document, size);
    drawControls(document);
}

void PreviewPanel::drawImage(Document& document, float size) {
    render(document, static_cast<int>(size));
    const ImVec2 min = ImGui::GetCursorScreenPos();
    const ImVec2 max(min.x + size, min.y + size);
    ImGui::InvisibleButton("preview_image", ImVec2(size, size));
    probe::recordItem("preview/image");
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImU32 white = IM_COL32(255, 255, 255, 255);
    const bool evaluatedOnScreen = m_evaluatedTicket > m_shownTicket;
    float noteTop = min.y + 8;  // below the reason, when there is no picture
    if (live().ok() && (m_shownOk || evaluatedOnScreen)) {
        draw->AddImage(m_display.imguiId(), min, max, flippedUvMin(), flippedUvMax());
    } else if (live().ok() && m_shownTicket == 0) {
        draw->AddRectFilled(min, max, IM_COL32(24, 24, 28, 255));  // the first render is on its way
    } else {
        if (!m_checker.valid()) m_checker.makeChecker();
        draw->AddImage(m_checker.imguiId(), min, max, ImVec2(0, 0), ImVec2(size / 64.0f, size / 64.0f));
        const char* why = !live().ok() ? "graph has errors (see Problems)"
                          : !m_compileMessages.empty() ? "shader does not compile (see Problems)"
                                                       : m_renderError.c_str();
        draw->AddText(ImVec2(min.x + 8, min.y + 8), white, why);
        noteTop += ImGui::GetTextLineHeightWithSpacing() + 6;
    }
    if (m_programViewed) {  // what is shown instead of the material, and how to go back
        const std::string note = "showing " + m_programViewed->node + "." + m_programViewed->output +
                                 "\nCtrl+Shift+click the output node\nfor the material";
        const ImVec2 at(min.x + 8, noteTop);
        const ImVec2 text = ImGui::CalcTextSize(note.c_str());
        draw->PushClipRect(min, max, true);
        draw->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + text.x + 4, at.y + text.y + 2), IM_COL32(0, 0, 0, 170), 3.0f);
        draw->AddRect(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + text.x + 4, at.y + text.y + 2), kViewedColour, 3.0f);
        draw->AddText(at, white, note.c_str());
        draw->PopClipRect();
        probe::record("preview/viewed", at, ImVec2(at.x + text.x, at.y + text.y));
    }
    // The previous picture stays until the new program is compiled and drawn on the worker.
    if (live().ok() && m_shownTicket < m_shaderTicket) {
        // The evaluator's picture is the new graph's already; the compiled one adds MSAA edges.
        // An older evaluated picture (a newer graph could not be evaluated) is not called current.
        const bool evaluatedCurrent = evaluatedOnScreen && m_evaluatedTicket >= m_shaderTicket;
        const std::string shown = evaluatedCurrent                ? "evaluated; compiling shader..."
                                  : m_evaluationFallback.empty() ? "compiling shader..."
                                                                 : "compiling shader... (not evaluated: " + m_evaluationFallback + ")";
        const char* note = shown.c_str();
        const ImVec2 at(min.x + 8, max.y - ImGui::GetTextLineHeight() - 8);
        const ImVec2 text = ImGui::CalcTextSize(note);
        draw->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + text.x + 4, at.y + text.y + 2),
                            IM_COL32(0, 0, 0, 160), 3.0f);
        draw->AddText(at, white, note);
    }

    graph::Preview preview = document.graph().preview;
    bool changed = false;
    if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
        const ImVec2 delta = ImGui::GetIO().MouseDelta;
        // A drag across the whole preview turns the camera kOrbitDegrees, whatever its size;
        // Shift for fine control.
        const double degreesPerPixel = kOrbitDegrees / size * (ImGui::GetIO().KeyShift ? 0.2 : 1.0);
        preview.camera.yaw = tidy(std::fmod(preview.camera.yaw - delta.x * degreesPerPixel, 360.0), 100.0);
        preview.camera.pitch = tidy(std::clamp(preview.camera.pitch + delta.y * degreesPerPixel, -89.0, 89.0), 100.0);
        changed = delta.x != 0.0f || delta.y != 0.0f;
    }
    if (ImGui::IsItemHovered() && ImGui::GetIO().MouseWheel != 0.0f) {
        preview.camera.distance = tidy(std::clamp(preview.camera.distance * std::pow(0.9, ImGui::GetIO().MouseWheel), 1.2, 50.0), 1e4);
        changed = true;
    }
    bool merge = false;
    if (m_edits.changed(changed, &merge)) document.execute(graph::setPreview(preview), merge);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("drag to orbit (Shift: finely), wheel to zoom");
}

void PreviewPanel::drawControls(Document& document) {
    const graph::Graph& graph = document.graph();
    graph::Preview preview = graph.preview;
    bool changed = false, merge = false;
    auto edited = [&](bool widgetChanged) {
        bool m = false;
        if (m_edits.changed(widgetChanged, &m)) {
            changed = true;
            merge = m;
        }
    };

    if (m_usesTime) {
        bool playing = m_playing;
        if (ImGui::Checkbox("animate", &playing)) setPlaying(playing);
        probe::recordItem("preview/animate");
        ImGui::SameLine();
        ImGui::Text("time %.2f s", time());
        probe::recordItem("preview/time");
        ImGui::SameLine();
        if (ImGui::SmallButton("restart")) {
            m_playedTime = 0.0;
            m_playStart = -1.0;
        }
        probe::recordItem("preview/restart");
    }
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
    // The built-in meshes, the mesh file in use (by its name), and a way to choose another.
    const std::string shownMesh = graph::isMeshFile(preview.mesh) ? std::filesystem::path(preview.mesh).filename().string()
                                                                  : preview.mesh;
    if (ImGui::BeginCombo("mesh", shownMesh.c_str())) {
        for (const std::string& name : graph::meshNames()) {
            if (ImGui::Selectable(name.c_str(), name == preview.mesh)) {
                preview.mesh = name;
                edited(true);
            }
        }
        if (graph::isMeshFile(preview.mesh)) ImGui::Selectable(shownMesh.c_str(), true);
        if (ImGui::Selectable("mesh file...")) {
            const std::filesystem::path current = graph::isMeshFile(preview.mesh) ? graph::resolvePath(graph, preview.mesh)
                                                                                  : graph.baseDir / "x";
            m_meshDialog.open("Choose mesh file", current.parent_path().empty() ? std::filesystem::current_path() : current.parent_path(),
                              graph::meshFileExtensions(), false);
        }
        ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered() && graph::isMeshFile(preview.mesh)) ImGui::SetTooltip("%s", preview.mesh.c_str());
    if (std::optional<std::string> chosen = m_meshDialog.draw()) {
        preview.mesh = graph::storedPath(graph, *chosen);
        edited(true);
    }
    bool perVertex = graph.shading == graph::Shading::Vertex;
    ImGui::SameLine();
    if (ImGui::Checkbox("per vertex", &perVertex)) {
        document.execute(graph::setShading(perVertex ? graph::Shading::Vertex : graph::Shading::Fragment));
        ImGui::PopItemWidth();
        return;
    }
    bool coarse = preview.detail == "coarse";
    if (ImGui::Checkbox("coarse mesh", &coarse)) {
        preview.detail = coarse ? "coarse" : "fine";
        edited(true);
    }
    float background[3] = {float(preview.background[0]), float(preview.background[1]), float(preview.background[2])};
    ImGui::SameLine();
    edited(ImGui::ColorEdit3("background", background, ImGuiColorEditFlags_NoInputs));
    for (int i = 0; i < 3; ++i) preview.background[i] = fromWidget(background[i]);

    // The environment: light for the environment node and the shading nodes' diffuse term, the
    // procedural sky or an HDR/EXR file, and optionally the backdrop.
    graph::Environment& environment = preview.environment;
    if (ImGui::Checkbox("environment", &environment.enabled)) edited(true);
    if (environment.enabled) {
        ImGui::SameLine();
        const std::string shown = environment.file.empty() ? "procedural sky" : std::filesystem::path(environment.file).filename().string();
        if (ImGui::Button((shown + "...").c_str())) {
            const std::filesystem::path current = environment.file.empty() ? graph.baseDir / "x" : graph::resolvePath(graph, environment.file);
            m_environmentDialog.open("Choose environment image", current.parent_path().empty() ? std::filesystem::current_path() : current.parent_path(),
                                     {".exr", ".hdr"}, false);
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("an equirectangular HDR or EXR image; top row straight up");
        if (!environment.file.empty()) {
            ImGui::SameLine();
            if (ImGui::SmallButton("sky")) {
                environment.file.clear();
                edited(true);
            }
        }
        float rotation = float(environment.rotation), intensity = float(environment.intensity);
        ImGui::SetNextItemWidth(120);
        edited(ImGui::DragFloat("rotation", &rotation, 1.0f, -180.0f, 180.0f, "%.0f deg"));
        environment.rotation = fromWidget(rotation);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(90);
        edited(ImGui::DragFloat("intensity##environment", &intensity, 0.01f, 0.0f, 10.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp));
        environment.intensity = fromWidget(intensity);
        if (ImGui::Checkbox("as background", &environment.background)) edited(true);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("show the environment behind the mesh instead of the background colour");
    }
    if (std::optional<std::string> chosen = m_environmentDialog.draw()) {
        environment.file = graph::storedPath(graph, *chosen);
        edited(true);
    }

    for (size_t i = 0; i < preview.lights.size(); ++i) {
        graph::Light& light = preview.lights[i];
        ImGui::PushID(static_cast<int>(i));
        int type = static_cast<int>(light.type);
        ImGui::SetNextItemWidth(90);
        if (ImGui::Combo("##type", &type, kLightTypes, IM_ARRAYSIZE(kLightTypes))) {
            light.type = static_cast<graph::LightType>(type);
            edited(true);
        }
        float colour[3] = {float(light.color[0]), float(light.color[1]), float(light.color[2])};
        ImGui::SameLine();
        edited(ImGui::ColorEdit3("##colour", colour, ImGuiColorEditFlags_NoInputs));
        for (int c = 0; c < 3; ++c) light.color[c] = fromWidget(colour[c]);
        float intensity = float(light.intensity);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(60);
        edited(ImGui::DragFloat("##intensity", &intensity, 0.01f, 0.0f, 10.0f, "%.2f"));
        light.intensity = fromWidget(intensity);
        ImGui::SameLine();
        const bool remove = ImGui::SmallButton("x");
        graph::Vec3d& vector = light.type == graph::LightType::Directional ? light.direction : light.position;
        float v[3] = {float(vector[0]), float(vector[1]), float(vector[2])};
        edited(ImGui::DragFloat3(light.type == graph::LightType::Directional ? "direction" : "position", v, 0.05f));
        for (int c = 0; c < 3; ++c) vector[c] = fromWidget(v[c]);
        ImGui::PopID();
        if (remove) {
            preview.lights.erase(preview.lights.begin() + static_cast<long>(i));
            edited(true);
            break;
        }
    }
    if (preview.lights.size() < 4 && ImGui::SmallButton("add light")) {
        preview.lights.push_back(graph::Light{});
        edited(true);
    }
    ImGui::PopItemWidth();
    if (changed) document.execute(graph::setPreview(preview), merge);
}

bool PreviewPanel::exportImage(const Document& document, const std::string& path, int size, std::string* error) {
    if (!live().ok()) {
        if (error) *error = "the graph has errors; see the Problems panel";
        return false;
    }
    const graph::Graph& graph = document.graph();
    RenderJob job;
    job.kind = RenderKind::Export;
    job.program = live().program();
    job.preview = graph::scenePreview(graph);
    job.settings = settingsFor(graph, size, 4);
    job.settings.detail = namedDetail(graph);  // a file to keep: the mesh `shadegraph render` draws
    job.exportPath = path;
    job.time = time();  // the frame on screen
    m_worker.post(std::move(job));
    return true;
}

std::vector<std::pair<std::string, std::string>> PreviewPanel::takeExported() {
    std::vector<std::pair<std::string, std::string>> done;
    for (const RenderResult& result : m_worker.take(RenderKind::Export))
        done.emplace_back(result.exportPath, result.ok ? "" : result.error);
    return done;
}

}  // namespace editor
