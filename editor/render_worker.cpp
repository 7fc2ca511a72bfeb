// The render thread: a priority pick among the pending jobs, one render at a time, results kept
// until the UI takes them.
#include "editor/render_worker.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "editor/live_program.h"
#include "editor/pass_warming.h"
#include "editor/wake.h"
#include "render/evaluator.h"
#include "render/image_output.h"

namespace editor {

namespace {

// A program's sources in a few bytes, for remembering what was drawn without keeping them.
std::string sourcesHash(const codegen::Program& program) {
    const std::hash<std::string> hash;
    return std::to_string(hash(program.vertexSource)) + " " + std::to_string(hash(program.fragmentSource)) + "\n";
}

// Thumbnails drawn in one atlas at a time: 16 of 96x96 (kThumbnailSize) make a 384x384 draw, some
// 30-60 ms on llvmpipe, which is as long as a preview posted meanwhile waits.
constexpr size_t kTilesPerDraw = 16;

// Linear light -> the sRGB byte render/srgb.h gives (toByte(linearToSrgb(v)); checked on 150M
// floats, 35 right at a boundary differ by one), by counting the byte boundaries below v: eight
// comparisons instead of a pow() per channel.
class SrgbEncoder {
public:
    SrgbEncoder() {
        for (int k = 1; k < 256; ++k) {
            // The linear value whose encoding is exactly halfway between bytes k - 1 and k.
            const float e = (static_cast<float>(k) - 0.5f) / 255.0f;
            m_bounds[static_cast<size_t>(k - 1)] = e <= 0.04045f ? e / 12.92f : std::pow((e + 0.055f) / 1.055f, 2.4f);
        }
    }
    unsigned char operator()(float v) const {
        if (!(v > 0.0f)) return 0;  // NaN too, as toByte() gives
        return static_cast<unsigned char>(std::upper_bound(m_bounds.begin(), m_bounds.end(), v) - m_bounds.begin());
    }

private:
    std::array<float, 255> m_bounds{};
};

// Top-down linear floats -> bottom-up sRGB bytes, as the UI uploads them.
std::vector<unsigned char> encodeBottomUp(const render::Image& image) {
    static const SrgbEncoder encode;
    std::vector<unsigned char> out(image.pixels.size());
    const size_t row = static_cast<size_t>(image.width) * 4;
    for (int y = 0; y < image.height; ++y) {
        const float* from = image.pixels.data() + static_cast<size_t>(image.height - 1 - y) * row;
        unsigned char* to = out.data() + static_cast<size_t>(y) * row;
        for (size_t i = 0; i < row; i += 4) {
            for (size_t c = 0; c < 3; ++c) to[i + c] = encode(from[i + c]);
            to[i + 3] = 255;
        }
    }
    return out;
}

// Draws `program` for `job` (a preview, an export, or one thumbnail of a batch).
RenderResult renderJob(const RenderJob& job, const codegen::Program& program, const render::RenderSettings& settings,
                       render::Renderer& renderer) {
    const auto start = std::chrono::steady_clock::now();
    RenderResult result;
    result.kind = job.kind;
    result.node = job.node;
    result.exportPath = job.exportPath;
    // The program first, so that a failure comes with its messages (the draw then hits the cache).
    if (!renderer.programs().get(program, &result.compileError)) {
        result.error = result.compileError.summary();
    } else if (std::optional<render::Image> image = renderer.render(program, job.preview, settings, &result.error)) {
        if (job.kind == RenderKind::Export) {
            result.ok = render::writeImage(job.exportPath, *image, &result.error);
        } else {
            result.width = image->width;
            result.height = image->height;
            result.rgba = encodeBottomUp(*image);
            result.ok = true;
        }
        result.notes = renderer.textures().anisotropyNotes(program.samplers);
        for (const std::string& warning : renderer.meshWarnings(job.preview.mesh))
            result.notes.push_back({graph::Severity::Warning, warning, "", "mesh", "/preview/mesh", ""});
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

// The preview job's passes drawn by the live evaluator, as a preview result marked evaluated.
RenderResult evaluateJob(const RenderJob& job, render::Evaluator& evaluator) {
    const auto start = std::chrono::steady_clock::now();
    RenderResult result;
    result.kind = job.kind;
    result.node = kEvaluatedNode;  // a slot of its own: the compiled picture never replaces it untaken
    result.evaluated = true;
    if (std::optional<render::Image> image = evaluator.render(*job.evaluation, job.preview, job.settings, &result.error)) {
        result.width = image->width;
        result.height = image->height;
        result.rgba = encodeBottomUp(*image);
        result.ok = true;
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

// The thumbnails of a batch from `first` on that the live evaluator's plan shows, drawn on the way
// through its passes at kEvaluatedThumbnailScale times their size (then box-filtered down); the
// items it does not show are left in `leftover`.
constexpr int kEvaluatedThumbnailScale = 4;
std::vector<RenderResult> evaluateThumbnails(const RenderJob& batch, size_t first, render::Evaluator& evaluator,
                                             std::vector<ThumbnailItem>& leftover) {
    const auto start = std::chrono::steady_clock::now();
    render::EvaluatedThumbnails thumbnails;
    thumbnails.size = batch.settings.width;
    for (size_t k = first; k < batch.thumbnails.size(); ++k) thumbnails.nodes.push_back(batch.thumbnails[k].node);
    render::RenderSettings settings = batch.settings;
    settings.width = settings.height = batch.settings.width * kEvaluatedThumbnailScale;
    std::string error;
    const bool drawn = evaluator.draw(*batch.evaluation, batch.preview, settings, &error, &thumbnails);
    std::vector<RenderResult> results;
    for (size_t k = first; k < batch.thumbnails.size(); ++k) {
        const std::optional<render::Image>& image = thumbnails.images.empty() ? std::nullopt : thumbnails.images[k - first];
        if (!drawn || !image) {
            leftover.push_back(batch.thumbnails[k]);
            continue;
        }
        RenderResult result;
        result.kind = RenderKind::Thumbnail;
        result.node = batch.thumbnails[k].node;
        result.key = batch.thumbnails[k].key;
        result.width = image->width;
        result.height = image->height;
        result.rgba = encodeBottomUp(*image);
        result.ok = true;
        results.push_back(std::move(result));
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (RenderResult& r : results) r.seconds = seconds / static_cast<double>(results.size());
    return results;
}

// Thumbnails [first, first + count) of a batch: tiles of one atlas drawn by the preview's renderer
// (the preview's program, built already), or one program of the batch's own on the thumbnails'.
std::vector<RenderResult> renderThumbnails(const RenderJob& batch, size_t first, size_t count,
                                           render::Renderer& preview, render::Renderer& thumbnails) {
    std::vector<RenderResult> results(count);
    for (RenderResult& result : results) result.kind = RenderKind::Thumbnail;
    if (!batch.sharedProgram) {
        const ThumbnailItem& item = batch.thumbnails[first];
        if (item.program >= batch.programs.size()) {
            results[0].error = "no program for this thumbnail";
            return results;
        }
        render::RenderSettings settings = batch.settings;
        settings.previewRoot = item.root;
        results[0] = renderJob(batch, batch.programs[item.program], settings, thumbnails);
        return results;
    }
    const auto start = std::chrono::steady_clock::now();
    std::vector<int> roots;
    for (size_t i = first; i < first + count; ++i) roots.push_back(batch.thumbnails[i].root);
    const codegen::Program& program = batch.programs.front();
    std::string error;
    std::optional<std::vector<render::Image>> images = preview.renderTiles(program, batch.preview, batch.settings, roots, &error);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (size_t i = 0; i < count; ++i) {
        RenderResult& result = results[i];
        result.seconds = seconds / static_cast<double>(count);
        if (!images) {
            result.error = error;
            continue;
        }
        result.width = (*images)[i].width;
        result.height = (*images)[i].height;
        result.rgba = encodeBottomUp((*images)[i]);
        result.ok = true;
    }
    return results;
}

}  // namespace

RenderWorker::RenderWorker(ThreadContext context) : m_context(std::move(context)), m_thread([this] { run(); }) {}

RenderWorker::~RenderWorker() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stop = true;
        m_pending.clear();
    }
    m_wake.notify_all();
    m_thread.join();
}

unsigned long long RenderWorker::post(RenderJob job) {
    unsigned long long ticket = 0;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        ticket = ++m_lastTicket;
        Slot slot(job.kind, job.node);
        m_pending[std::move(slot)] = Pending{ticket, std::move(job)};
    }
    m_wake.notify_one();
    return ticket;
}

void RenderWorker::cancel(RenderKind kind, const std::string& node) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_pending.erase(Slot(kind, node));
    if (m_inHand == Slot(kind, node)) m_inHandCancelled = true;  // a batch stops at its next draw
}

std::vector<RenderResult> RenderWorker::take(RenderKind kind) {
    std::lock_guard<std::mutex> lock(m_mutex);
    std::vector<RenderResult> taken;
    auto keep =
        std::stable_partition(m_done.begin(), m_done.end(), [&](const RenderResult& r) { return r.kind != kind; });
    std::move(keep, m_done.end(), std::back_inserter(taken));
    m_done.erase(keep, m_done.end());
    return taken;
}

bool RenderWorker::idle() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return !m_busy && m_pending.empty();
}

void RenderWorker::warm(std::vector<std::string> types) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_warmTypes = std::move(types);
        m_warmed = 0;
    }
    m_wake.notify_one();
}

size_t RenderWorker::warmed() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_warmed;
}

bool RenderWorker::warming() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_warmed < m_warmTypes.size();
}

size_t RenderWorker::ownProgramsBuilt() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_ownProgramsBuilt;
}

size_t RenderWorker::previewPrograms() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_previewPrograms;
}

size_t RenderWorker::rendered() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_rendered;
}

void RenderWorker::finish(RenderResult result) {
    // Only the newest result of a slot matters; an untaken older one goes.
    m_done.erase(std::remove_if(m_done.begin(), m_done.end(),
                                [&](const RenderResult& r) { return r.kind == result.kind && r.node == result.node; }),
                 m_done.end());
    m_done.push_back(std::move(result));
    ++m_rendered;
    wakeMainLoop();  // the UI sleeps until something changes: this did
}

void RenderWorker::run() {
    std::string contextError;
    const bool haveContext = m_context(true, &contextError);
    {
        // Both hold GL objects: they are made and destroyed while the context is current.
        std::unique_ptr<render::Renderer> preview, thumbnails;
        // On the preview's renderer (its program cache): one at the preview's size, one at the
        // thumbnails' (each keeps a G-buffer and value textures of its size).
        std::unique_ptr<render::Evaluator> evaluator, thumbnailEvaluator;
        std::unique_ptr<render::Evaluator> warmer;  // tiny: warming, and own programs built while idle
        // Passes the evaluators drew with their generic program: their own ones are built while
        // nothing is pending (they draw faster; the next evaluation of these links uses them).
        // A new preview's replace those of earlier graphs, which an edit since may have undone.
        std::vector<codegen::Pass> unbuilt;
        auto collectUnbuilt = [&](render::Evaluator& from, bool newGraph) {
            if (newGraph) unbuilt.clear();
            for (codegen::Pass& pass : from.takeUnbuilt()) unbuilt.push_back(std::move(pass));
        };
        if (haveContext) {
            preview = std::make_unique<render::Renderer>();
            thumbnails = std::make_unique<render::Renderer>();
            evaluator = std::make_unique<render::Evaluator>(*preview);
            thumbnailEvaluator = std::make_unique<render::Evaluator>(*preview);
        }
        // A batch drawn with the preview's program before that program is built: the thumbnails
        // the evaluator shows come from it at once (no compile), the rest stay in the batch. Needs
        // the lock held; releases it while drawing, with the batch in hand (cancel() names it).
        // False if the batch was cancelled or a newer one came meanwhile: nothing of it is left.
        const Slot batchSlot(RenderKind::Thumbnail, "");
        auto evaluateBatch = [&](Pending& batch, std::unique_lock<std::mutex>& held) {
            const Slot hand = m_inHand;
            const bool handCancelled = m_inHandCancelled;
            m_inHand = batchSlot;
            m_inHandCancelled = false;
            std::vector<ThumbnailItem> leftover;
            held.unlock();
            // Drawn in the middle of a preview job: at the batch's time, not the preview's.
            const double previewTime = preview->time();
            preview->setTime(batch.job.time);
            std::vector<RenderResult> results =
                evaluateThumbnails(batch.job, batch.nextThumbnail, *thumbnailEvaluator, leftover);
            collectUnbuilt(*thumbnailEvaluator, false);
            preview->setTime(previewTime);
            held.lock();
            const bool cancelled = m_inHandCancelled;
            m_inHand = hand;
            m_inHandCancelled = handCancelled;
            if (cancelled) return false;  // asked for by what the UI has left (another document)
            for (RenderResult& result : results) {
                result.ticket = batch.ticket;
                finish(std::move(result));
            }
            batch.job.thumbnails = std::move(leftover);
            batch.nextThumbnail = 0;
            return !m_stop && !m_pending.count(batchSlot);
        };
        auto unbuiltSharedBatch = [&](const Pending& batch) {
            return batch.job.evaluation && batch.job.sharedProgram && !batch.job.programs.empty() &&
                   !preview->programs().contains(batch.job.programs.front());
        };
        auto failed = [&](const RenderJob& job) {
            RenderResult result;
            result.kind = job.kind;
            result.node = job.node;
            result.exportPath = job.exportPath;
            result.error = "no GL context for rendering: " + contextError;
            return result;
        };
        // Draws `type`'s warming graph on the preview's renderer: its passes' programs built and
        // JIT-compiled as the preview's evaluator will draw them. Tiny, but with the preview's
        // textures' power-of-two-ness, which llvmpipe compiles a program again for (a pass warmed
        // at 16x16 still cost 170 ms at 417x417, one warmed at 15x15 nothing; evaluator_bench
        // LinkNewNode).
        int previewWidth = 0, previewHeight = 0;  // the last preview's, which warming matches
        auto warmSettings = [&] {
            auto powerOfTwo = [](int n) { return n > 0 && (n & (n - 1)) == 0; };
            render::RenderSettings settings;
            settings.width = powerOfTwo(previewWidth) ? 16 : 15;
            settings.height = powerOfTwo(previewHeight) ? 16 : 15;
            settings.samples = 1;
            settings.detail = render::MeshDetail::Thumbnail;
            return settings;
        };
        // False if a job came before every graph was drawn: the type is warmed again later (what
        // is drawn is cached by then), so that a job waits for one graph at most.
        auto warmKind = [&](const std::string& type) {
            bool first = true;
            for (const WarmingGraph& w : warmingGraphs(type, graph::NodeRegistry::builtin())) {
                if (!std::exchange(first, false)) {
                    std::lock_guard<std::mutex> pending(m_mutex);
                    if (!m_pending.empty() || m_stop) return false;
                }
                if (!warmer) warmer = std::make_unique<render::Evaluator>(*preview);
                render::EvaluatedThumbnails thumbnail;
                thumbnail.size = 4;
                thumbnail.nodes = {kWarmedNode};
                std::string error;
                warmer->draw(w.plan, w.graph.preview, warmSettings(), &error, &thumbnail);
                warmer->takeUnbuilt();  // the warming graph's own programs are not the user's
            }
            return true;
        };
        auto buildOwn = [&](const codegen::Pass& pass) {
            if (preview->programs().contains(pass.program)) return;
            if (!warmer) warmer = std::make_unique<render::Evaluator>(*preview);
            std::string error;
            warmer->buildOwnProgram(pass, graph::Preview(), warmSettings(), &error);
        };
        std::set<std::string> drawnSamplerStates;  // sourcesHash + samplersKey of preview draws
        std::unique_lock<std::mutex> lock(m_mutex);
        for (;;) {
            m_wake.wait(lock, [&] {
                return m_stop || !m_pending.empty() || !unbuilt.empty() || m_warmed < m_warmTypes.size();
            });
            if (m_stop) break;
            if (m_pending.empty()) {  // nothing asked for: one pass's own program, or one type warmed
                const bool own = !unbuilt.empty();
                const codegen::Pass pass = own ? std::move(unbuilt.back()) : codegen::Pass();
                if (own) unbuilt.pop_back();
                const std::string type = own ? "" : m_warmTypes[m_warmed];
                lock.unlock();
                const size_t programs = haveContext ? preview->programs().size() : 0;
                if (haveContext && own) buildOwn(pass);
                const bool warmedAll = !own && (!haveContext || warmKind(type));
                lock.lock();
                if (haveContext) m_warmPrograms += preview->programs().size() - programs;
                if (haveContext && own && preview->programs().size() > programs) ++m_ownProgramsBuilt;
                if (warmedAll && m_warmed < m_warmTypes.size() && m_warmTypes[m_warmed] == type) ++m_warmed;
                if (unbuilt.empty() && m_warmed == m_warmTypes.size()) warmer.reset();
                continue;
            }
            auto next = std::min_element(m_pending.begin(), m_pending.end(), [](const auto& a, const auto& b) {
                return std::make_pair(a.first.first, a.second.ticket) < std::make_pair(b.first.first, b.second.ticket);
            });
            const Slot slot = next->first;
            Pending job = std::move(next->second);
            m_pending.erase(next);
            m_busy = true;
            m_inHand = slot;
            m_inHandCancelled = false;
            lock.unlock();
            if (haveContext) {
                preview->setTime(job.job.time);
                thumbnails->setTime(job.job.time);
            }

            if (job.job.kind == RenderKind::Preview) {
                previewWidth = job.job.settings.width;
                previewHeight = job.job.settings.height;
            }
            // A built program with textures sampled in a way it has not drawn them yet (a filter
            // or wrap edit, another file) waits for llvmpipe's variant of the whole program for
            // that state, some 200-300 ms for textured_material: the evaluator, whose texture pass
            // alone needs one, goes first then too.
            const std::string samplerState = job.job.kind == RenderKind::Preview && !job.job.program.samplers.empty()
                                                 ? sourcesHash(job.job.program) + samplersKey(job.job.program)
                                                 : std::string();
            if (haveContext && job.job.kind == RenderKind::Preview && job.job.evaluation &&
                (!preview->programs().contains(job.job.program) ||
                 (!samplerState.empty() && !drawnSamplerStates.count(samplerState)))) {
                // A new shader or sampler state: the evaluator's picture now, the compiled one after
                // its compile and JIT, unless a newer preview has come meanwhile (this one is stale then).
                RenderResult evaluated = evaluateJob(job.job, *evaluator);
                collectUnbuilt(*evaluator, true);
                evaluated.ticket = job.ticket;
                lock.lock();
                finish(std::move(evaluated));
                // Then the thumbnails waiting for the program being built, before its compile.
                if (auto batch = m_pending.find(batchSlot); batch != m_pending.end() && unbuiltSharedBatch(batch->second)) {
                    Pending taken = std::move(batch->second);
                    m_pending.erase(batch);
                    // What the evaluator did not show waits for the program.
                    if (evaluateBatch(taken, lock) && !taken.job.thumbnails.empty())
                        m_pending.emplace(batchSlot, std::move(taken));
                }
                // A newer preview of another program or sampler state makes this compile stale; one
                // of the same (a slider dragged meanwhile) draws with it once it is built.
                const auto newer = m_pending.find(slot);
                const codegen::Program& next = newer != m_pending.end() ? newer->second.job.program : job.job.program;
                const bool stale = next.vertexSource != job.job.program.vertexSource ||
                                   next.fragmentSource != job.job.program.fragmentSource ||
                                   (!samplerState.empty() && samplersKey(next) != samplersKey(job.job.program));
                if (m_stop || stale) {
                    m_busy = false;
                    continue;
                }
                lock.unlock();
            }
            if (job.job.kind != RenderKind::Thumbnail) {
                RenderResult result = haveContext ? renderJob(job.job, job.job.program, job.job.settings, *preview)
                                                  : failed(job.job);
                // Failed too (a missing file, a driver error): the next job of this state fails the same way.
                if (haveContext && !samplerState.empty()) drawnSamplerStates.insert(samplerState);
                result.ticket = job.ticket;
                lock.lock();
                if (haveContext) m_previewPrograms = preview->programs().size() - m_warmPrograms;
                finish(std::move(result));
                m_busy = false;
                continue;
            }
            if (haveContext && unbuiltSharedBatch(job)) {
                lock.lock();
                if (m_inHandCancelled) {
                    m_busy = false;
                    continue;
                }
                if (m_pending.count(Slot(RenderKind::Preview, ""))) {
                    // The preview first: its evaluation takes this batch's thumbnails along.
                    if (!m_pending.count(slot)) m_pending.emplace(slot, std::move(job));
                    m_busy = false;
                    continue;
                }
                if (!evaluateBatch(job, lock)) {
                    m_busy = false;
                    continue;
                }
                lock.unlock();
            }
            // A batch, a draw at a time (a few tiles of one atlas when the program is the preview's).
            // Between draws: a newer batch replaces the rest of this one, and a preview or export
            // goes first, this batch resuming after it.
            const RenderJob& batch = job.job;
            for (size_t k = job.nextThumbnail; k < batch.thumbnails.size();) {
                const size_t count = batch.sharedProgram ? std::min(kTilesPerDraw, batch.thumbnails.size() - k) : 1;
                std::vector<RenderResult> results = haveContext ? renderThumbnails(batch, k, count, *preview, *thumbnails)
                                                                : std::vector<RenderResult>(count, failed(batch));
                for (size_t i = 0; i < count; ++i) {
                    results[i].node = batch.thumbnails[k + i].node;
                    results[i].key = batch.thumbnails[k + i].key;
                    results[i].ticket = job.ticket;
                }
                k += count;
                lock.lock();
                for (RenderResult& result : results) finish(std::move(result));
                if (haveContext) m_previewPrograms = preview->programs().size() - m_warmPrograms;
                // Done, cancelled, or a newer batch waits.
                if (m_stop || k == batch.thumbnails.size() || m_inHandCancelled || m_pending.count(slot)) break;
                const bool urgent = std::any_of(m_pending.begin(), m_pending.end(),
                                                [](const auto& p) { return p.first.first != RenderKind::Thumbnail; });
                if (urgent) {
                    job.nextThumbnail = k;
                    m_pending.emplace(slot, std::move(job));
                    break;
                }
                lock.unlock();
            }
            if (!lock.owns_lock()) lock.lock();
            m_busy = false;
        }
    }
    if (haveContext) m_context(false, nullptr);
}

}  // namespace editor
