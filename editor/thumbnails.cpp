// Thumbnail generation and budgeted rendering.
#include "editor/thumbnails.h"

#include "codegen/codegen.h"
#include "editor/live_program.h"
#include "editor/node_layout.h"
#include "graph/json_io.h"

namespace editor {

void Thumbnails::update(const Document& document, const graph::NodeRegistry& registry,
                        const std::function<bool(const std::string&)>& wanted, int budget) {
    const graph::Graph& graph = document.graph();
    if (document.revision() != m_revision) {
        m_revision = document.revision();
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
            codegen::Result result = codegen::generate(graph, registry, options);
            entry.ok = result.ok();
            if (entry.ok) {
                entry.key = result.program.vertexSource + result.program.fragmentSource + sceneKey;
                // Shape-only sources: a value edit re-renders with the same compiled program.
                entry.program = std::move(result.program);
                entry.program.vertexSource = withoutUniformInitializers(entry.program.vertexSource);
                entry.program.fragmentSource = withoutUniformInitializers(entry.program.fragmentSource);
            }
            next[node.id] = std::move(entry);
        }
        m_entries = std::move(next);
    }
    if (!m_renderer) m_renderer = std::make_unique<render::Renderer>();
    render::RenderSettings settings;
    settings.width = settings.height = static_cast<int>(kThumbnailSize);
    settings.samples = 1;
    for (auto& [id, entry] : m_entries) {
        if (budget <= 0) break;
        if (!entry.ok || entry.key == entry.drawnKey) continue;
        --budget;
        entry.drawnKey = entry.key;
        std::string error;
        if (!m_renderer->draw(entry.program, graph.preview, settings, &error)) {
            entry.ok = false;
            continue;
        }
        if (!entry.texture) entry.texture = std::make_unique<DisplayTexture>();
        entry.texture->encode(m_renderer->resolvedTexture(), settings.width, settings.height);
    }
}

ImTextureID Thumbnails::get(const std::string& node) const {
    auto found = m_entries.find(node);
    if (found == m_entries.end() || !found->second.ok || !found->second.texture) return nullptr;
    return found->second.texture->imguiId();
}

}  // namespace editor
