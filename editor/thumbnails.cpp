// Thumbnail generation, requests and results.
#include "editor/thumbnails.h"

#include "codegen/codegen.h"
#include "editor/live_program.h"
#include "editor/node_layout.h"
#include "graph/json_io.h"

namespace editor {

void Thumbnails::update(const Document& document, const graph::NodeRegistry& registry,
                        const std::function<bool(const std::string&)>& wanted) {
    // Thumbnails belong to a document, not to an id: a newly opened graph with a node of the same
    // id briefly showed the previous graph's picture.
    if (document.generation() != m_generation) {
        m_generation = document.generation();
        for (const auto& [id, entry] : m_entries) m_worker.cancel(RenderKind::Thumbnail, id);
        m_entries.clear();
        m_staleBefore = m_lastPosted + 1;
        m_revision = ~0ull;
    }
    for (const RenderResult& result : m_worker.take(RenderKind::Thumbnail)) {
        if (result.ticket < m_staleBefore) continue;  // asked for by the previous document
        auto found = m_entries.find(result.node);
        if (found == m_entries.end() || result.ticket <= found->second.shownTicket) continue;
        Entry& entry = found->second;
        entry.shownTicket = result.ticket;
        entry.ok = result.ok;
        if (!result.ok) continue;
        if (!entry.texture) entry.texture = std::make_unique<DisplayTexture>();
        entry.texture->upload(result.rgba.data(), result.width, result.height);
    }

    const graph::Graph& graph = document.graph();
    // Nodes whose thumbnail was switched on (or off) count as a change too.
    std::string shown;
    for (const graph::Node& node : graph.nodes)
        if (wanted(node.id)) shown += node.id + '\n';
    if (document.revision() == m_revision && shown == m_shown) return;
    m_revision = document.revision();
    m_shown = std::move(shown);
    // The scene in text form: a light or mesh change redraws every thumbnail.
    graph::Graph scene;
    scene.preview = graph.preview;
    scene.shading = graph.shading;
    const std::string sceneKey = graph::serializeGraph(scene);
    std::map<std::string, Entry> next;
    for (const graph::Node& node : graph.nodes) {
        const graph::NodeDefinition* def = registry.resolve(node);
        if (!def || def->outputs.empty() || !wanted(node.id)) continue;
        Entry entry;
        if (auto old = m_entries.find(node.id); old != m_entries.end()) entry = std::move(old->second);
        codegen::Options options;
        options.root = graph::Link{node.id, def->outputs.front().name};
        // Shape-only sources: a value edit re-renders with the same compiled program.
        options.initializeUniforms = false;
        codegen::Result result = codegen::generate(graph, registry, options);
        if (!result.ok()) {
            entry.ok = false;
            entry.key.clear();
            entry.postedKey.clear();
            next[node.id] = std::move(entry);
            continue;
        }
        entry.key =
            result.program.vertexSource + result.program.fragmentSource + bindingsKey(result.program) + sceneKey;
        entry.program = std::move(result.program);
        next[node.id] = std::move(entry);
    }
    for (const auto& [id, entry] : m_entries)
        if (!next.count(id)) m_worker.cancel(RenderKind::Thumbnail, id);
    m_entries = std::move(next);

    render::RenderSettings settings;
    settings.width = settings.height = static_cast<int>(kThumbnailSize);
    settings.samples = 1;
    for (auto& [id, entry] : m_entries) {
        if (entry.key.empty() || entry.key == entry.postedKey) continue;
        entry.postedKey = entry.key;
        RenderJob job;
        job.kind = RenderKind::Thumbnail;
        job.node = id;
        job.program = entry.program;
        job.preview = graph.preview;
        job.settings = settings;
        entry.postedTicket = m_worker.post(std::move(job));
        m_lastPosted = entry.postedTicket;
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
