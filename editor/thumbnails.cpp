// Thumbnail generation, requests and results.
#include "editor/thumbnails.h"

#include "editor/mesh_detail.h"
#include "editor/node_layout.h"
#include "editor/thumbnail_plan.h"

namespace editor {

bool Thumbnails::orphaned(const Entry& entry) {
    return !entry.key.empty() && entry.shownKey != entry.key && entry.postedTicket <= entry.shownTicket;
}

void Thumbnails::update(const Document& document, const graph::NodeRegistry& registry,
                        const std::function<bool(const std::string&)>& wanted, const codegen::Program* preview) {
    // Thumbnails belong to a document, not to an id: a newly opened graph with a node of the same
    // id briefly showed the previous graph's picture.
    if (document.generation() != m_generation) {
        m_generation = document.generation();
        m_worker.cancel(RenderKind::Thumbnail);
        m_entries.clear();
        m_staleBefore = m_lastPosted + 1;
        m_revision = ~0ull;
    }
    for (const RenderResult& result : m_worker.take(RenderKind::Thumbnail)) {
        if (result.ticket < m_staleBefore) continue;  // asked for by the previous document
        auto found = m_entries.find(result.node);
        if (found == m_entries.end() || result.ticket < found->second.shownTicket) continue;
        Entry& entry = found->second;
        entry.shownTicket = result.ticket;
        entry.shownKey = result.key;
        entry.ok = result.ok;
        if (!result.ok) continue;
        if (!entry.texture) entry.texture = std::make_unique<DisplayTexture>();
        entry.texture->upload(result.rgba.data(), result.width, result.height);
    }
    // A picture of a dropped batch may have come after its node went back to an older key (an edit
    // and its undo): ask again for what no batch on its way has.
    for (const auto& [id, entry] : m_entries)
        if (orphaned(entry)) m_revision = ~0ull;

    const graph::Graph& graph = document.graph();
    // Nodes whose thumbnail was switched on (or off) count as a change too.
    std::vector<std::string> ids;
    std::string shown;
    for (const graph::Node& node : graph.nodes)
        if (wanted(node.id)) {
            ids.push_back(node.id);
            shown += node.id + '\n';
        }
    if (document.revision() == m_revision && shown == m_shown) return;
    m_revision = document.revision();
    m_shown = std::move(shown);
    ThumbnailPlan plan = planThumbnails(graph, registry, ids, preview);
    std::map<std::string, Entry> next;
    auto keep = [&](const std::string& id) -> Entry& {
        Entry& entry = next[id];
        if (auto old = m_entries.find(id); old != m_entries.end()) entry = std::move(old->second);
        return entry;
    };
    for (const std::string& id : plan.failed) {
        Entry& entry = keep(id);
        entry.ok = false;
        entry.key.clear();
        entry.postedKey.clear();
        entry.shownKey.clear();
        entry.postedTicket = entry.shownTicket;  // nothing on its way
    }
    // Something new to draw: a batch of every thumbnail not on show yet, the in-flight ones too (a
    // newer batch drops what is left of the one in hand).
    bool changed = false;
    for (const ThumbnailItem& item : plan.items) {
        Entry& entry = keep(item.node);
        entry.key = item.key;
        changed = changed || entry.key != entry.postedKey || orphaned(entry);
    }
    m_entries = std::move(next);
    if (!changed) return;

    RenderJob job;
    job.kind = RenderKind::Thumbnail;
    job.preview = graph.preview;
    job.settings.width = job.settings.height = static_cast<int>(kThumbnailSize);
    job.settings.detail = thumbnailDetail(graph);
    // The preview's program is drawn with the preview's sample count: llvmpipe JIT-compiles a
    // program again for another one.
    job.settings.samples = plan.shared ? kPreviewSamples : 1;
    job.sharedProgram = plan.shared;
    for (ThumbnailItem& item : plan.items)
        if (m_entries[item.node].shownKey != item.key) job.thumbnails.push_back(std::move(item));
    job.programs = std::move(plan.programs);
    // Even with nothing in it: it drops what is left of the batch in hand, stale now.
    const unsigned long long ticket = m_worker.post(std::move(job));
    m_lastPosted = ticket;
    for (auto& [id, entry] : m_entries) {
        entry.postedKey = entry.key;
        // On show already (an edit and its undo), or nothing to show: nothing is on its way.
        const bool inBatch = !entry.key.empty() && entry.shownKey != entry.key;
        entry.postedTicket = inBatch ? ticket : entry.shownTicket;
    }
}

ImTextureID Thumbnails::get(const std::string& node) const {
    auto found = m_entries.find(node);
    if (found == m_entries.end() || !found->second.ok || !found->second.texture) return nullptr;
    return found->second.texture->imguiId();
}

bool Thumbnails::rendering() const {
    for (const auto& [id, entry] : m_entries)
        if (entry.postedTicket > entry.shownTicket) return true;
    return false;
}

}  // namespace editor
