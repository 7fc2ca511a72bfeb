// Renders the live preview, its exports and the node thumbnails on a thread of its own, in a GL
// context of its own, so that a shader change never stalls the UI.
//
// Why a whole render and not only the compile: on llvmpipe a new program costs ~150-300 ms of JIT
// at its first draw, and that JIT is per GL context: a program compiled and warmed up in a second
// (even shared) context is JIT-compiled again at its first draw in the UI's. So the UI thread never
// draws a graph's shader. It posts jobs and shows the finished images (sRGB-encoded pixels, the
// only thing that crosses between the threads), keeping the previous image until the next arrives.
//
// Jobs coalesce: one pending job per (kind, node), a newer one replacing it, so a slider dragged
// for a second renders only as often as the worker keeps up. The preview goes first, then
// exports, then thumbnails. Thumbnails come as one batch, drawn item by item: a preview or export
// posted meanwhile waits for one small draw at most, and a newer batch drops what is left.
#pragma once

#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "codegen/pass_plan.h"
#include "codegen/program.h"
#include "editor/thumbnail_plan.h"
#include "graph/diagnostic.h"
#include "graph/preview.h"
#include "render/program_cache.h"
#include "render/renderer.h"

namespace editor {

// The preview's MSAA samples; thumbnails drawn with its program use them too, as llvmpipe
// JIT-compiles a program again for another sample count.
constexpr int kPreviewSamples = 4;

// In priority order. Preview and Export share one renderer (so an export reuses the preview's
// compiled program), thumbnails have their own (their size never changes).
enum class RenderKind { Preview, Export, Thumbnail };

struct RenderJob {
    RenderKind kind = RenderKind::Preview;
    std::string node;
    codegen::Program program;  // Preview and Export
    // Thumbnail: the batch, each item a result of its own (node and key as the item's); the
    // settings' previewRoot is the item's root.
    std::vector<codegen::Program> programs;
    std::vector<ThumbnailItem> thumbnails;
    // Thumbnail: programs[0] is the preview's (ThumbnailPlan::shared), drawn by the preview's
    // renderer, which has built it, as tiles of an atlas a few at a time.
    bool sharedProgram = false;
    graph::Preview preview;
    render::RenderSettings settings;
    // Preview: the graph as the live evaluator's passes (codegen/pass_plan.h). When `program` is
    // not built yet, or not drawn yet with its textures' sampler state (llvmpipe builds a variant
    // of it for each), these are drawn first (a few ms: their programs are built once for every
    // graph) and their picture posted, then the program compiled, unless a newer preview waits.
    std::shared_ptr<const codegen::PassPlan> evaluation;
    std::string exportPath;  // Export: written there (PNG, EXR or JPEG by extension)
    double time = 0.0;       // seconds for the `time` node (u_time)
};

constexpr const char* kEvaluatedNode = "(evaluated)";

struct RenderResult {
    RenderKind kind = RenderKind::Preview;
    std::string node;
    std::string key;  // Thumbnail: the item's
    // Preview: the live evaluator's picture, while the compiled program's is on its way; its node
    // is kEvaluatedNode, a slot of its own, so that the compiled picture never replaces it untaken.
    bool evaluated = false;
    std::string exportPath;
    unsigned long long ticket = 0;  // post()'s return value for the job
    bool ok = false;
    // Preview and Thumbnail: settings.width x settings.height sRGB-encoded RGBA8, rows bottom-up
    // (GL's order, as DisplayTexture shows them).
    int width = 0;
    int height = 0;
    std::vector<unsigned char> rgba;
    render::ProgramError compileError;  // messages and logs when the program does not build
    std::string error;                  // why the job failed; "" when ok
    std::vector<graph::Diagnostic> notes;  // warnings on how it was drawn (an anisotropy clamped)
    double seconds = 0.0;               // worker time, compile and JIT included
};

// Runs on the worker's thread: first with enter = true, to make a GL 3.3 core context current
// there (returning false with *error if it cannot; every job then fails with that error); last with
// enter = false, after the worker's GL objects are gone, to release it.
using ThreadContext = std::function<bool(bool enter, std::string* error)>;

class RenderWorker {
public:
    explicit RenderWorker(ThreadContext context);
    // Finishes the job in hand, drops the pending ones, frees its GL objects and joins.
    ~RenderWorker();
    RenderWorker(const RenderWorker&) = delete;
    RenderWorker& operator=(const RenderWorker&) = delete;

    // Queues `job` in place of any pending job of the same kind and node; returns its ticket
    // (increasing across all jobs).
    unsigned long long post(RenderJob job);
    // Drops the pending job of this kind and node, if there is one, and the rest of a batch in hand.
    void cancel(RenderKind kind, const std::string& node = "");
    // Finished results of `kind` not taken yet, oldest first; of each (kind, node) only the newest
    // is kept.
    std::vector<RenderResult> take(RenderKind kind);
    // Nothing pending and nothing in hand (results may still wait to be taken). Warming does not
    // count: it gives way to any job.
    bool idle() const;
    // Node types whose evaluator passes (editor/pass_warming.h) are built while nothing is
    // pending, one warming graph at a time, so that a job posted meanwhile waits for one at most
    // (up to some 400 ms on llvmpipe with an empty Mesa cache; a few ms once the cache holds it);
    // a type a job cut short is warmed again from its first graph, cached by then. Replaces an
    // earlier list, warmed or not, and starts again from its first type.
    void warm(std::vector<std::string> types);
    // Of the types warm() named, how many are done (drawn, or found not drawable alone).
    size_t warmed() const;
    // warm() has types left: a job meanwhile may build a pass's generic program itself.
    bool warming() const;
    // Passes drawn with their generic program whose own program was built (or failed to build)
    // afterwards, while nothing was pending (codegen::Pass::generic).
    size_t ownProgramsBuilt() const;
    // Programs the preview's renderer has built (compiled and linked, or failed) for jobs so far;
    // those built while nothing was pending (warming, own programs) are not counted.
    size_t previewPrograms() const;
    // Jobs rendered so far (coalesced ones are not).
    size_t rendered() const;

private:
    using Slot = std::pair<RenderKind, std::string>;
    struct Pending {
        unsigned long long ticket = 0;
        RenderJob job;
        size_t nextThumbnail = 0;  // a batch put back for a preview resumes here
    };

    void run();
    // Stores a result (replacing an untaken older one of its slot) and wakes the UI; needs m_mutex.
    void finish(RenderResult result);

    ThreadContext m_context;
    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::map<Slot, Pending> m_pending;
    std::vector<RenderResult> m_done;
    unsigned long long m_lastTicket = 0;
    size_t m_previewPrograms = 0;
    size_t m_rendered = 0;
    bool m_busy = false;
    std::vector<std::string> m_warmTypes;  // warm()'s; [0, m_warmed) done
    size_t m_warmed = 0;
    size_t m_warmPrograms = 0;  // the programs built in the preview's renderer while nothing was pending
    size_t m_ownProgramsBuilt = 0;
    Slot m_inHand;                   // the slot of the job in hand
    bool m_inHandCancelled = false;  // cancel() named it: a batch stops at its next draw
    bool m_stop = false;
    std::thread m_thread;  // last: it starts once everything above exists
};

}  // namespace editor
