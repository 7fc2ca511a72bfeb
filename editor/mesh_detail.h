// Which tessellation of the preview mesh the editor draws with: as light as the picture's size
// allows, since on llvmpipe a small MSAA draw's cost is mostly triangle setup. A graph shaded per
// vertex keeps the mesh its preview names, because there the mesh is part of the look.
#pragma once

#include "graph/graph.h"
#include "render/renderer.h"

namespace editor {

inline render::MeshDetail namedDetail(const graph::Graph& graph) {
    return graph.preview.detail == "coarse" ? render::MeshDetail::Coarse : render::MeshDetail::Fine;
}

// The preview at `size` pixels square: the medium mesh up to 600 px (its silhouette within 0.4 px
// of the fine one's there), which saves 15-35 ms of a 512 px draw.
inline render::MeshDetail previewDetail(const graph::Graph& graph, int size) {
    if (graph.shading == graph::Shading::Vertex || graph.preview.detail == "coarse") return namedDetail(graph);
    return size <= 600 ? render::MeshDetail::Medium : render::MeshDetail::Fine;
}

// Thumbnails, about 64 px.
inline render::MeshDetail thumbnailDetail(const graph::Graph& graph) {
    return graph.shading == graph::Shading::Vertex ? namedDetail(graph) : render::MeshDetail::Thumbnail;
}

}  // namespace editor
