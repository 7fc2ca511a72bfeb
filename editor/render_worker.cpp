// The render thread: a priority pick among the pending jobs, one render at a time, results kept
// until the UI takes them.
#include "editor/render_worker.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "editor/wake.h"
#include "render/image_output.h"

namespace editor {

namespace {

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

RenderResult renderJob(const RenderJob& job, render::Renderer& renderer) {
    const auto start = std::chrono::steady_clock::now();
    RenderResult result;
    result.kind = job.kind;
    result.node = job.node;
    result.exportPath = job.exportPath;
    // The program first, so that a failure comes with its messages (the draw then hits the cache).
    if (!renderer.programs().get(job.program, &result.compileError)) {
        result.error = result.compileError.summary();
    } else if (std::optional<render::Image> image =
                   renderer.render(job.program, job.preview, job.settings, &result.error)) {
        if (job.kind == RenderKind::Export) {
            result.ok = render::writeImage(job.exportPath, *image, &result.error);
        } else {
            result.width = image->width;
            result.height = image->height;
            result.rgba = encodeBottomUp(*image);
            result.ok = true;
        }
        result.notes = renderer.textures().anisotropyNotes(job.program.samplers);
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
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

size_t RenderWorker::previewPrograms() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_previewPrograms;
}

size_t RenderWorker::rendered() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_rendered;
}

void RenderWorker::run() {
    std::string contextError;
    const bool haveContext = m_context(true, &contextError);
    {
        // Both hold GL objects: they are made and destroyed while the context is current.
        std::unique_ptr<render::Renderer> preview, thumbnails;
        if (haveContext) {
            preview = std::make_unique<render::Renderer>();
            thumbnails = std::make_unique<render::Renderer>();
        }
        std::unique_lock<std::mutex> lock(m_mutex);
        for (;;) {
            m_wake.wait(lock, [this] { return m_stop || !m_pending.empty(); });
            if (m_stop) break;
            auto next = std::min_element(m_pending.begin(), m_pending.end(), [](const auto& a, const auto& b) {
                return std::make_pair(a.first.first, a.second.ticket) < std::make_pair(b.first.first, b.second.ticket);
            });
            Pending job = std::move(next->second);
            m_pending.erase(next);
            m_busy = true;
            lock.unlock();

            RenderResult result;
            if (haveContext) {
                result = renderJob(job.job, job.job.kind == RenderKind::Thumbnail ? *thumbnails : *preview);
            } else {
                result.kind = job.job.kind;
                result.node = job.job.node;
                result.exportPath = job.job.exportPath;
                result.error = "no GL context for rendering: " + contextError;
            }
            result.ticket = job.ticket;

            lock.lock();
            if (haveContext) m_previewPrograms = preview->programs().size();
            // Only the newest result of a slot matters; an untaken older one goes.
            m_done.erase(
                std::remove_if(m_done.begin(), m_done.end(),
                               [&](const RenderResult& r) { return r.kind == result.kind && r.node == result.node; }),
                m_done.end());
            m_done.push_back(std::move(result));
            ++m_rendered;
            m_busy = false;
            wakeMainLoop();  // the UI sleeps until something changes: this did
        }
    }
    if (haveContext) m_context(false, nullptr);
}

}  // namespace editor
