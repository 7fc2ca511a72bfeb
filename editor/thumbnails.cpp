// Thumbnail generation, requests and results.
#include "editor/thumbnails.h"

#include <set>

#include "editor/mesh_detail.h"
#include "editor/node_layout.h"
#include "editor/thumbnail_plan.h"
#include "graph/validate.h"

namespace editor {

bool Thumbnails::orphaned(const Entry& entry) {
    return entry.wanted && entry.shownKey != entry.key && entry.postedTicket <= entry.shownTicket;
}

void Thumbnails::erase(std::map<std::string, Entry>::iterator entry) {
    if (entry->second.cell >= 0) m_atlas.release(entry->second.cell);
    m_entries.erase(entry);
}

void Thumbnails::update(const graph::Graph& graph, unsigned long long revision, unsigned long long generation,
                        const graph::NodeRegistry& registry, const std::function<bool(const std::string&)>& wanted,
                        const codegen::Program* preview, std::shared_ptr<const codegen::PassPlan> evaluation, double time) {
    // Thumbnails belong to a document, not to an id: a newly opened graph with a node of the same
    // id briefly showed the previous graph's picture.
    if (generation != m_generation) {
        m_generation = generation;
        m_worker.cancel(RenderKind::Thumbnail);
        while (!m_entries.empty()) erase(m_entries.begin());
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
        if (entry.cell < 0) entry.cell = m_atlas.allocate();
        m_atlas.upload(entry.cell, result.rgba.data(), result.width, result.height);
    }
    // A picture of a dropped batch may have come after its node went back to an older key (an edit
    // and its undo): ask again for what no batch on its way has.
    for (const auto& [id, entry] : m_entries)
        if (orphaned(entry)) m_revision = ~0ull;

    // Nodes whose thumbnail was switched on (or off) count as a change too.
    std::vector<std::string> ids;
    std::string shown;
    for (const graph::Node& node : graph.nodes)
        if (node.type != graph::kRerouteType && wanted(node.id)) {  // a reroute is drawn as a small box, no picture
            ids.push_back(node.id);
            shown += node.id + '\n';
        }
    // A new time alone waits for the batch on its way: posted as often as the time changes (an
    // animation), batches would each drop the last one's rest, and the last nodes never be drawn.
    const bool sameGraph = revision == m_revision && shown == m_shown;
    if (sameGraph && (time == m_time || inFlight())) return;
    m_revision = revision;
    m_shown = std::move(shown);
    m_time = time;
    // Entries stay while their node exists, on screen or not: a node scrolled back into view shows
    // its picture at once, and is redrawn only if its key changed meanwhile.
    std::set<std::string> existing;
    for (const graph::Node& node : graph.nodes) existing.insert(node.id);
    for (auto it = m_entries.begin(); it != m_entries.end();) {
        if (existing.count(it->first)) ++it;
        else erase(it++);
    }
    std::vector<ThumbnailItem> items = thumbnailKeys(graph, registry, ids, time);
    std::set<std::string> wantedNow;
    for (auto& [id, entry] : m_entries) entry.wanted = false;
    bool changed = false;
    for (const ThumbnailItem& item : items) {
        Entry& entry = m_entries[item.node];
        entry.key = item.key;
        entry.wanted = true;
        wantedNow.insert(item.node);
        changed = changed || entry.key != entry.postedKey || orphaned(entry);
    }
    if (!changed) return;

    // A batch of every thumbnail on screen not on show yet, the in-flight ones too (a newer batch
    // drops what is left of the one in hand), each generated only now.
    std::vector<ThumbnailItem> toDraw;
    for (ThumbnailItem& item : items)
        if (m_entries[item.node].shownKey != item.key) toDraw.push_back(std::move(item));
    ThumbnailPlan plan = planThumbnails(graph, registry, std::move(toDraw), preview);
    for (const std::string& id : plan.failed) {
        Entry& entry = m_entries[id];
        entry.ok = false;
        entry.shownKey = entry.key;  // nothing to try again until what it depends on changes
    }
    RenderJob job;
    job.kind = RenderKind::Thumbnail;
    job.preview = graph::scenePreview(graph);
    job.settings.width = job.settings.height = static_cast<int>(kThumbnailSize);
    job.settings.detail = thumbnailDetail(graph);
    // The preview's program is drawn with the preview's sample count: llvmpipe JIT-compiles a
    // program again for another one.
    job.settings.samples = plan.shared ? kPreviewSamples : 1;
    job.sharedProgram = plan.shared;
    job.time = time;
    if (plan.shared) job.evaluation = std::move(evaluation);
    std::set<std::string> inBatch;
    for (const ThumbnailItem& item : plan.items) inBatch.insert(item.node);
    job.thumbnails = std::move(plan.items);
    job.programs = std::move(plan.programs);
    // Even with nothing in it: it drops what is left of the batch in hand, stale now.
    const unsigned long long ticket = m_worker.post(std::move(job));
    m_lastPosted = ticket;
    if (sameGraph) m_clockTicket = ticket;
    for (auto& [id, entry] : m_entries) {
        // Off screen, nothing is on its way for it (the batch in hand goes): asked for again when back.
        entry.postedKey = wantedNow.count(id) ? entry.key : std::string();
        entry.postedTicket = inBatch.count(id) ? ticket : entry.shownTicket;
    }
}

AtlasImage Thumbnails::get(const std::string& node) const {
    auto found = m_entries.find(node);
    if (found == m_entries.end() || !found->second.ok || found->second.cell < 0) return {};
    return m_atlas.image(found->second.cell);
}

bool Thumbnails::inFlight() const {
    for (const auto& [id, entry] : m_entries)
        if (entry.postedTicket > entry.shownTicket) return true;
    return false;
}

// A clock's batch is only posted with nothing else on its way, and any later batch is newer.
bool Thumbnails::rendering() const { return m_lastPosted != m_clockTicket && inFlight(); }

}  // namespace editor
