// The starter graph, written as JSON so that it reads like the files users will write.
#include "editor/starter_graph.h"

#include <cassert>

#include "graph/json_io.h"

namespace editor {

namespace {

constexpr const char* kStarter = R"({
  "format": "shadegraph",
  "version": 1,
  "name": "Untitled",
  "shading": "fragment",
  "preview": {
    "mesh": "sphere",
    "camera": {"yaw": 20, "pitch": 15, "distance": 3, "fov": 45},
    "lights": [{"type": "point", "position": [2, 3, 4], "color": [1, 1, 1], "intensity": 1}],
    "background": [0.1, 0.1, 0.12]
  },
  "nodes": [
    {"id": "base", "type": "color", "pos": [0, 0], "inputs": {"value": [0.8, 0.3, 0.1]}},
    {"id": "shade", "type": "blinn_phong", "pos": [240, 0],
     "inputs": {"kd": {"link": "base.color"}, "ks": [0.5, 0.5, 0.5], "shininess": 40}},
    {"id": "out", "type": "output", "pos": [480, 0], "inputs": {"color": {"link": "shade.color"}}}
  ]
})";

}  // namespace

graph::Graph starterGraph() {
    graph::LoadResult loaded = graph::parseGraph(kStarter, "starter graph");
    assert(loaded.ok() && "the built-in starter graph must load; update it with the node catalogue");
    return std::move(loaded.graph);
}

}  // namespace editor
