// Rendering graph files and JSON snippets through the whole pipeline (load, codegen, GL) in tests.
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "codegen/program.h"
#include "graph/graph.h"
#include "render/image.h"
#include "render/renderer.h"

namespace rendertest {

// The process's renderer (needs the GL context of gl_fixture.h).
render::Renderer& renderer();

// Loads and renders a graph file as `shadegraph render` does; fails the test on any error.
std::optional<render::Image> renderGraphFile(const std::string& path, int size, int samples = 4);

// Renders a graph; `graph.preview` decides the scene. Fails the test on any error.
std::optional<render::Image> renderGraph(const graph::Graph& graph, int size, int samples = 1);

// The unit sphere's point seen through the centre of pixel (x, y) (row 0 at the top) of a
// size x size render, ray-traced in eye space (world = eye shifted by the distance at yaw 0,
// pitch 0); nothing for rays that miss or graze it (too near the silhouette to trust a facet).
std::optional<glm::dvec3> spherePoint(const graph::Camera& camera, int x, int y, int size);

// Parses `{"format": ..., "nodes": [<nodes>]}` with the given preview JSON (may be "").
graph::Graph graphFrom(const std::string& nodes, const std::string& preview = "");

}  // namespace rendertest
