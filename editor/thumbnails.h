// Per-node preview thumbnails: the graph cut at each node's first output (codegen's Options.root),
// rendered small on the preview mesh, cached by generated source so an unchanged node is not
// redrawn, and at most a few renders per frame so that the UI stays responsive.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

#include <imgui.h>

#include "editor/display_texture.h"
#include "editor/document.h"
#include "graph/node_registry.h"
#include "render/renderer.h"

namespace editor {

class Thumbnails {
public:
    // Brings thumbnails of the nodes `wanted` says yes to up to date, rendering at most
    // `budget` of them now (the rest on later frames). Needs the GL context.
    void update(const Document& document, const graph::NodeRegistry& registry,
                const std::function<bool(const std::string&)>& wanted, int budget = 2);
    // The node's thumbnail, or null if it has none yet (or its cut graph does not compile).
    ImTextureID get(const std::string& node) const;

private:
    struct Entry {
        std::string key;       // generated sources with values: changes when the picture would
        std::string drawnKey;  // the key of what the texture shows
        codegen::Program program;
        std::unique_ptr<DisplayTexture> texture;
        bool ok = false;
    };
    std::unique_ptr<render::Renderer> m_renderer;  // its own: the thumbnail size never changes
    std::map<std::string, Entry> m_entries;
    unsigned long long m_revision = ~0ull;
};

}  // namespace editor
