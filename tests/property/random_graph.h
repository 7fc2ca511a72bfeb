// Random valid graphs from the node catalogue for property tests: type-correct links, settings
// among their values, constants of the right shape, one output node; reproducible from a seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "graph/graph.h"

namespace proptest {

// splitmix64: the same numbers on every platform and standard library.
class Rng {
public:
    explicit Rng(uint64_t seed) : m_state(seed) {}
    uint64_t next();
    size_t below(size_t n) { return static_cast<size_t>(next() % n); }
    bool chance(double p) { return unit() < p; }
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

private:
    uint64_t m_state;
};

struct GeneratorOptions {
    int maxNodes = 150;   // random nodes before the adds that gather unused outputs and the output node
    int maxTextures = 8;  // texture units are a driver limit (16 in a fragment shader on GL 3.3)
    // Loops in the shader (a light loop per shading node, fbm, voronoi; a bump's height subgraph
    // counts once per sample): llvmpipe's compile time grows steeply with them (2 s for 8 on
    // this machine, 30 s for 16; docs/robustness.md), so random graphs stay within this many.
    int maxLoops = 6;
    bool hostileIds = false;  // ids with newlines, comment markers, quotes, unicode, GLSL-reserved names
    bool customNodes = true;  // custom nodes (ports from their GLSL code)
    std::vector<std::string> excludedTypes;  // node types never drawn
    // Each node but the output muted with this chance, from numbers of its own: with 0 the graphs
    // are those of a generator without it.
    double muteChance = 0.0;
};

// A graph that must validate (with files: textures are examples/textures/*.png, relative to
// graph.baseDir = examples/), generate and compile. Every node reaches the output node.
graph::Graph randomGraph(uint64_t seed, const GeneratorOptions& options = {});

// An id no GLSL should ever see verbatim: see hostileIdPieces() in random_graph.cpp.
std::string hostileId(Rng& rng);

}  // namespace proptest
