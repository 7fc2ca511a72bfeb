// The live preview: the graph rendered on the preview mesh, orbit camera, mesh, shading and light
// controls, compile errors mapped to nodes, and image export. The renders happen on the
// RenderWorker's thread; the panel shows the newest finished image until the next one is ready.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "editor/display_texture.h"
#include "editor/document.h"
#include "editor/edit_tracker.h"
#include "editor/file_dialog.h"
#include "editor/live_program.h"
#include "editor/render_worker.h"
#include "editor/shader_check.h"
#include "graph/node_registry.h"

namespace editor {

class PreviewPanel {
public:
    // Needs the window's GL context to be current for its whole life; `worker` outlives it.
    explicit PreviewPanel(RenderWorker& worker) : m_worker(worker) {}

    // Regenerates the program when the document changed and takes the worker's finished
    // renders; call once per frame before drawing.
    void update(const Document& document, const graph::NodeRegistry& registry);
    // Draws the image (dragging orbits, the wheel zooms) and the scene controls.
    void draw(Document& document);

    // The program the preview draws: the graph's own, or the one with the thumbnails' roots.
    const LiveProgram& live() const { return m_usingShared ? m_shared : m_plain; }
    // Whether the program is generated with every node as a root too (thumbnail_plan.h), so that
    // thumbnails are drawn with it.
    void setThumbnailRoots(bool on) { m_thumbnailRoots = on; }
    // Shows this node output instead of the material (graph/view_output.h), or the material.
    void setViewed(const std::optional<graph::Link>& output) { m_viewed = output; }
    // Draws `graph` (the same material: the document with the entered group instances dissolved,
    // so that the group's nodes have thumbnails) in the document's place, or the document when
    // null; `key` changes whenever that graph does. It must live until the next call.
    void setScope(const graph::Graph* graph, unsigned long long key) {
        m_scope = graph;
        m_scopeKey = graph ? key : 0;
    }
    // The program the preview draws, when it has the thumbnails' roots; else null.
    const codegen::Program* thumbnailProgram() const {
        return m_usingShared && m_shared.ok() ? &m_shared.program() : nullptr;
    }
    // The graph as the live evaluator's passes, with the thumbnails' nodes shown; null when it
    // cannot be evaluated.
    const std::shared_ptr<const codegen::PassPlan>& evaluation() const { return m_evaluation; }
    // glslang's errors in the current program, each on its node (with the line in a custom node's
    // code), and in custom nodes that do not feed the output yet: known a few ms after the graph
    // changed (ShaderCheck's thread); the driver's compile and JIT of a new program take tens to
    // hundreds of ms.
    const std::vector<graph::Diagnostic>& shaderDiagnostics() const { return m_glslang; }
    // Warnings from the last picture's render (a texture's anisotropy clamped to the driver's).
    const std::vector<graph::Diagnostic>& renderNotes() const { return m_renderNotes; }
    // Driver compile errors of the program last rendered.
    const std::vector<render::ShaderMessage>& compileMessages() const { return m_compileMessages; }
    // Those of them that glslang has not already reported (what the Problems panel lists).
    const std::vector<render::ShaderMessage>& driverMessages() const { return m_driverMessages; }
    // Both per node id, glslang's first (the canvas's badges).
    const std::map<std::string, std::string>& nodeErrors() const { return m_nodeErrors; }
    // Why the last render failed ("" when it did not), e.g. a missing texture.
    const std::string& renderError() const { return m_renderError; }
    LiveProgram::Change lastChange() const { return m_lastChange; }
    // How many distinct programs the preview compiled so far: a parameter edit must not add one.
    size_t compiledPrograms() const { return m_worker.previewPrograms(); }
    bool warming() const { return m_worker.warming(); }  // RenderWorker::warming
    // Whether the image shown is older than the graph and scene, or a draft: a render is on its way.
    // An animation's next frame does not count.
    bool rendering() const { return m_changeTicket > m_shownTicket || m_postedDraft; }
    // glslang's verdict on the current program has not come yet (shaderDiagnostics() holds the
    // previous program's meanwhile).
    bool checking() const { return m_checkTicket != 0; }

    // A program that reads `time` animates while the window is shown (not iconified) and the
    // user has not paused it: the time runs from when it started to play, a frame is posted as
    // soon as the last one is on screen, at most kAnimationFps a second. Otherwise the editor
    // draws nothing new and sleeps.
    void setShown(bool shown);
    bool usesTime() const { return m_usesTime; }
    // A render posted is not on screen yet (an animation's frame included).
    bool frameInFlight() const { return m_postedTicket > m_shownTicket; }
    bool animating() const { return m_usesTime && m_playing && m_shown; }
    void setPlaying(bool playing);
    // The seconds the `time` node gives now.
    double time() const;
    // Whether the last render asked for is a draft (half size, during a drag).
    bool draft() const { return m_postedDraft; }
    // Worker seconds of the render shown (a new program's include its compile and JIT).
    double lastRenderSeconds() const { return m_shownSeconds; }

    // Renders the current program at size x size on the worker, which writes `path` (PNG, EXR,
    // JPEG by extension); false and *error if there is nothing to render. takeExported() reports.
    bool exportImage(const Document& document, const std::string& path, int size, std::string* error);
    // Finished exports: the path, and "" or why it failed.
    std::vector<std::pair<std::string, std::string>> takeExported();

private:
    void drawImage(Document& document, float size);
    void drawControls(Document& document);
    // Posts a render when the program, the scene or the size changed since the last post.
    void render(const Document& document, int size);
    void receive(const RenderResult& result);
    void receive(ShaderCheck::Verdict verdict);
    // m_glslang from the program's verdict and the detached custom nodes'.
    void joinShaderDiagnostics();
    // Keeps the time where it is while whether it runs changes (the three conditions of animating()).
    void holdTime();
    void rebuildNodeErrors();
    std::vector<graph::Diagnostic> checkDetachedCustomCode(const graph::Graph& graph, const graph::NodeRegistry& registry);

    RenderWorker& m_worker;
    LiveProgram m_plain;   // the graph's own program
    LiveProgram m_shared;  // with every node a root too (thumbnail_plan.h)
    bool m_thumbnailRoots = false;
    std::optional<graph::Link> m_viewed;
    const graph::Graph* m_scope = nullptr;
    unsigned long long m_scopeKey = 0, m_programScopeKey = 0;
    std::optional<graph::Link> m_programViewed;  // m_viewed when the programs were made
    graph::Graph m_viewedGraph;                  // the document's graph showing it
    bool m_programThumbnailRoots = false;  // m_thumbnailRoots when the programs were made
    bool m_usingShared = false;            // live() is m_shared
    bool m_sharedRejected = false;         // glslang or the driver refused m_shared's current code
    LiveProgram::Change m_lastChange = LiveProgram::Change::None;
    DisplayTexture m_display;
    DisplayTexture m_checker;
    EditTracker m_edits;
    FileDialog m_meshDialog;
    FileDialog m_environmentDialog;
    unsigned long long m_programRevision = ~0ull;
    unsigned long long m_postedRevision = ~0ull;
    int m_postedSize = 0;
    // While the graph or scene keeps changing (a drag), the preview renders drafts at half size
    // and the full picture once nothing changed for kDraftWindow seconds.
    std::vector<graph::Diagnostic> m_renderNotes;
    static constexpr double kDraftWindow = 0.25;
    static constexpr size_t kMaxEvaluatedNodes = 400;
    static constexpr size_t kReplannedPasses = 64;  // re-planned on a value edit up to this many passes
    static constexpr double kOrbitDegrees = 120.0;  // a drag across the whole preview
    bool m_postedDraft = false;
    double m_lastChangeTime = -1.0;
    static constexpr double kAnimationFps = 30.0;
    bool m_usesTime = false;
    bool m_playing = true;
    bool m_shown = true;
    double m_playedTime = 0.0;          // the time at m_playStart (or while paused)
    double m_playStart = -1.0;          // ImGui::GetTime() when it last started playing; < 0: not yet
    double m_postedTime = -1.0;         // the time of the last render posted
    double m_postedAt = -1.0;           // ImGui::GetTime() of that post
    unsigned long long m_changeTicket = 0;  // the newest render posted for a change, not a new frame
    unsigned long long m_postedTicket = 0;  // the newest render asked for
    unsigned long long m_shownTicket = 0;   // the render on screen (results older than it are dropped)
    unsigned long long m_shaderTicket = 0;  // the newest render asked for with a new program
    bool m_programChanged = false;          // since the last post
    // The graph as the live evaluator's passes, made with each new program; null when the graph
    // cannot be evaluated (per-vertex shading: then the preview waits for the compile).
    std::shared_ptr<const codegen::PassPlan> m_evaluation;
    std::string m_evaluationFallback;         // why not, if it cannot
    unsigned long long m_evaluatedTicket = 0;  // the evaluator's picture on screen, if newer than m_shownTicket
    bool m_shownOk = false;                 // the render on screen succeeded
    double m_shownSeconds = 0.0;
    std::string m_renderError;
    std::vector<graph::Diagnostic> m_glslang;
    std::vector<graph::Diagnostic> m_programGlslang;  // glslang's errors in the program itself
    std::vector<graph::Diagnostic> m_detachedGlslang;  // and in custom nodes outside it
    ShaderCheck m_check;
    unsigned long long m_checkTicket = 0;  // the check of live()'s current program; 0: none on its way
    // glslang's errors per cut graph of an unconnected custom node (see checkDetachedCustomCode)
    std::map<std::string, std::vector<graph::Diagnostic>> m_detachedVerdicts;
    std::vector<render::ShaderMessage> m_compileMessages;
    std::vector<render::ShaderMessage> m_driverMessages;
    std::map<std::string, std::string> m_nodeErrors;
};

}  // namespace editor
